// Material presets against the runtime: a body baked with a preset, set on a floor in a World with
// default settings, sags by the preset's fraction of its height once it has settled (measured in
// the simulation, not by the bake-time solve), for every sample hull at three sizes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "meko/meshgen/meshgen.hpp"
#include "meko/world.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

HullSource scaled(HullSource source, double scale)
{
    for (Vec2& v : source.hull) v = v * scale;
    source.options.refine_max_edge *= scale;
    source.options.resample_spacing *= scale;
    return source;
}

// The hull's longer side is `size` metres.
HullSource sized(const HullSource& source, double size)
{
    double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
    for (Vec2 v : source.hull) {
        lo_x = std::min(lo_x, v.x);
        hi_x = std::max(hi_x, v.x);
        lo_y = std::min(lo_y, v.y);
        hi_y = std::max(hi_y, v.y);
    }
    return scaled(source, size / std::max(hi_x - lo_x, hi_y - lo_y));
}

// Height lost against the rest shape turned by the body's best-fit rotation, as in the preset's
// definition: 1 - (top - floor) / (rest height in the body's present orientation).
double measured_sag(const World& world, const Asset& asset, double floor)
{
    const std::span<const double> x = world.positions_x(), y = world.positions_y();
    Vec2 centre;
    for (std::size_t i = 0; i < x.size(); ++i) centre += Vec2{x[i], y[i]} * asset.masses[i];
    double mass = 0.0;
    for (double m : asset.masses) mass += m;
    centre = centre / mass;
    double c = 0.0, s = 0.0; // asset positions are centred on the centre of mass
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec2 r = asset.positions[i], q = Vec2{x[i], y[i]} - centre;
        c += asset.masses[i] * (r.x * q.x + r.y * q.y);
        s += asset.masses[i] * (r.x * q.y - r.y * q.x);
    }
    const double angle = std::atan2(s, c);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, top = -lo;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec2 r = asset.positions[i];
        const double turned = std::sin(angle) * r.x + std::cos(angle) * r.y;
        lo = std::min(lo, turned);
        hi = std::max(hi, turned);
        top = std::max(top, y[i]);
    }
    return 1.0 - (top - floor) / (hi - lo);
}

// The height of the centre of mass above a floor under the asset turned by `angle`.
double centre_height(const Asset& asset, double angle)
{
    double lowest = std::numeric_limits<double>::infinity();
    for (Vec2 p : asset.positions) lowest = std::min(lowest, std::sin(angle) * p.x + std::cos(angle) * p.y);
    return -lowest;
}

// The pose a rigid copy rolls to from the drawn one: downhill on the centre's height, in steps of a
// thousandth of a degree, to the first local minimum.
double resting_angle(const Asset& asset)
{
    const double step = 1e-3 * std::acos(-1.0) / 180.0;
    const double h0 = centre_height(asset, 0.0);
    const double direction = centre_height(asset, step) < h0    ? 1.0
                             : centre_height(asset, -step) < h0 ? -1.0
                                                                : 0.0;
    double angle = 0.0;
    while (direction != 0.0 && centre_height(asset, angle + direction * step) < centre_height(asset, angle))
        angle += direction * step;
    return angle;
}

// The body set down in its resting pose touching a floor, and loaded slowly: gravity is on, and an
// upward force that cancels all of it at first and none of it after 2 s (smoothstep) lets the
// weight come on quasi-statically, so the body settles into its rest instead of bouncing past it.
// The sag is averaged over the last 2 s of 10; times go as the square root of the body's size, as
// its own periods do. Returns nothing when the world warns it cannot keep the body stable.
std::optional<double> simulated_sag(const Asset& asset, double size)
{
    const double time_scale = std::sqrt(size);
    World world;
    const double angle = resting_angle(asset);
    double lowest = std::numeric_limits<double>::infinity(), widest = 0.0, mass = 0.0;
    for (std::size_t i = 0; i < asset.positions.size(); ++i) {
        const Vec2 p = asset.positions[i];
        lowest = std::min(lowest, std::sin(angle) * p.x + std::cos(angle) * p.y);
        widest = std::max(widest, length(p));
        mass += asset.masses[i];
    }
    const double floor = 0.0;
    const std::vector<Vec2> ground{{-10.0 * widest, floor}, {10.0 * widest, floor}};
    world.add_obstacle(ground);
    BodyDef def = default_body_def();
    def.position = {0.0, floor - lowest + 1e-6}; // a hair above: a particle on the line may round below it
    def.rotation = angle;
    const BodyId body = world.add_body(asset, def);
    if (world.stability_warning()) return std::nullopt;
    double sum = 0.0;
    int samples = 0;
    while (world.time() < 10.0 * time_scale) {
        const double t = std::min(world.time() / (2.0 * time_scale), 1.0);
        const double load = t * t * (3.0 - 2.0 * t);
        world.apply_body_force(body, -world.def().gravity * (mass * (1.0 - load)));
        world.step();
        if (world.time() >= 8.0 * time_scale) {
            sum += measured_sag(world, asset, floor);
            ++samples;
        }
    }
    return sum / samples;
}

struct Case {
    MaterialPreset preset;
    double size;
};

class PresetSag : public testing::TestWithParam<Case> {};

Asset baked(HullSource hull, MaterialPreset preset, double size, Algorithm algorithm)
{
    hull = sized(hull, size);
    hull.material = Material{};
    hull.material.preset = preset;
    return bake(hull, algorithm);
}

// A mesh carries its preset when its predicted sag is the preset's; one too weak for it within
// preset_substep_budget substeps sags more (and meko bake warns).
bool carries(const Asset& asset, double target)
{
    const Sag predicted = predicted_sag(asset);
    return predicted.rests && std::abs(predicted.fraction - target) <= 0.2 * target;
}

// The default algorithm for every sample hull. Greedy's mesh of the 200-gon is a fan of slivers
// (angles under 1 degree) that would need a stiffness so high for the preset's sag that its stable
// step would be microseconds: it cannot carry its preset, and that hull is measured with the
// refined mesh instead (the one docs/meshgen.md recommends for such hulls).
TEST_P(PresetSag, EverySampleHullSagsByItsPresetWithinAFifthOnceAtRestOnAFloor)
{
    const Case c = GetParam();
    const double target = preset_sag(c.preset);
    for (const HullSource& hull : test::sample_hulls()) {
        Asset asset = baked(hull, c.preset, c.size, Algorithm::greedy);
        if (!carries(asset, target)) {
            EXPECT_EQ(hull.name, "circle200") << "greedy cannot carry the preset on this hull";
            asset = baked(hull, c.preset, c.size, Algorithm::refined);
        }
        EXPECT_TRUE(carries(asset, target)) << hull.name;
        const std::optional<double> sag = simulated_sag(asset, c.size);
        ASSERT_TRUE(sag) << hull.name << ": the world cannot keep it stable";
        EXPECT_NEAR(*sag, target, 0.2 * target) << hull.name << " at " << c.size << " m";
    }
}

std::vector<Case> cases()
{
    std::vector<Case> all;
    for (MaterialPreset preset : all_material_presets())
        for (double size : {0.25, 1.0, 4.0}) all.push_back({preset, size});
    return all;
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetSag, testing::ValuesIn(cases()), [](const auto& param_info) {
    return std::string(to_string(param_info.param.preset)) + "_" +
           std::to_string(static_cast<int>(param_info.param.size * 100)) + "cm";
});

} // namespace
} // namespace meko::meshgen
