// Fuzz target: a decoded asset driven through World::add_body and a few hundred steps, beside an
// obstacle polyline and a second body, with every integrator and shape keeping.
//
// Input: byte 0 chooses the world (integrator, body contact, self contact, shape keeping), the
// rest is an asset (.meko, its checksum fixed up, or .meko.json when it starts with '{'). An
// input the decoder or add_body refuses is fine; an accepted one must step without a crash or a
// sanitizer report, and, when the world is predicted stable (no stability_warning) and the asset's
// numbers are of everyday size, every position must stay finite.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_support.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/render_geometry.hpp"
#include "meko/world.hpp"

namespace {

constexpr std::uint32_t max_particles = 2000; // keeps one input under a second or so
constexpr int steps = 300;

std::optional<meko::Asset> decode(std::span<const std::byte> bytes)
{
    try {
        if (!bytes.empty() && bytes.front() == std::byte{'{'})
            return meko::decode_asset_json(
                meko::fuzz::as_text(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                "fuzz.meko.json");
        return meko::decode_asset_binary(meko::fuzz::with_valid_crc(bytes), "fuzz.meko");
    } catch (const meko::Error&) {
        return std::nullopt;
    }
}

// Numbers a game's asset has: positions within a kilometre, masses and coefficients within a
// range where their products stay far from overflow. Outside it the NaN check does not apply
// (the step must still not crash).
bool everyday(const meko::Asset& asset)
{
    const auto within = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
    for (const meko::Vec2& p : asset.positions)
        if (std::abs(p.x) > 1e3 || std::abs(p.y) > 1e3) return false;
    for (double m : asset.masses)
        if (!within(m, 1e-6, 1e6)) return false;
    for (const meko::AssetSpring& s : asset.springs) {
        if (!within(s.rest_length, 1e-6, 1e4) || s.stiffness > 1e9 || s.damping > 1e6) return false;
        if (s.stretch_stiffness > 1e9 || s.stretch_damping > 1e6) return false;
    }
    return true;
}

meko::WorldDef world_def(std::uint8_t choice)
{
    meko::WorldDef def;
    def.integrator = static_cast<meko::Integrator>(choice % 8);
    def.contact.bodies = (choice & 0x08u) != 0;
    def.contact.self = (choice & 0x10u) != 0;
    return def;
}

bool positions_finite(const meko::World& world)
{
    const auto finite = [](double v) { return std::isfinite(v); };
    return std::all_of(world.positions_x().begin(), world.positions_x().end(), finite) &&
           std::all_of(world.positions_y().begin(), world.positions_y().end(), finite);
}

void simulate(const meko::Asset& asset, std::uint8_t choice)
{
    meko::World world(world_def(choice));
    const std::array<meko::Vec2, 4> floor{{{-20.0, 5.0}, {-5.0, -10.0}, {5.0, -10.0}, {20.0, 5.0}}};
    world.add_obstacle(floor);
    meko::BodyDef first;
    first.shape_keeping = static_cast<meko::ShapeKeeping>((choice >> 5) % 3);
    meko::BodyDef second = first;
    second.position = {0.5, 3.0};
    second.rotation = 0.7;
    try {
        world.add_body(asset, first);
        world.add_body(asset, second);
    } catch (const meko::Error&) {
        return;
    }
    meko::BodyOutline outline(asset, 1.0, first.shape_keeping);
    std::vector<meko::Vec2> particles(world.particle_count());
    std::vector<meko::Vec2> drawn(outline.point_count());
    const bool check_finite = everyday(asset) && !world.stability_warning();
    for (int s = 0; s < steps; ++s) {
        world.step();
        if (check_finite && !positions_finite(world)) meko::fuzz::fail("a position became NaN or infinite");
    }
    for (std::size_t p = 0; p < particles.size(); ++p)
        particles[p] = world.position(static_cast<std::uint32_t>(p));
    outline.build(particles, drawn);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1) return 0;
    const std::optional<meko::Asset> asset = decode(meko::fuzz::as_bytes(data + 1, size - 1));
    if (!asset || asset->positions.size() > max_particles) return 0;
    simulate(*asset, data[0]);
    return 0;
}
