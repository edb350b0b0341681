// meko_step_cost: steps one fixed world a given number of times and prints nothing else, so that
// an instruction counter (valgrind --tool=callgrind, or perf stat where the machine has counters)
// measures what a step costs exactly, whatever else the machine is doing. Two builds of the
// runtime compared this way show what a change costs a scene that does not use it:
//
//   valgrind --tool=callgrind --callgrind-out-file=/dev/null build/release/bin/meko_step_cost 2000
//
// A second argument, pressure, shape or both, gives every body that body model (runtimes that have
// them): the instructions over the plain world's are the model's cost.
//
// The world is BM_UnusedFeature's baseline (runtime_bench.cpp): 64 grids of 8 x 8 particles, 0.1 m
// apart, springs 2000 N/m, weightless, symplectic Euler at 1/240 s, sleeping off, body contact off.
// It uses only API every runtime version has, so the same file builds against an older one.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "meko/asset.hpp"
#include "meko/world.hpp"

namespace {

meko::Asset grid(std::uint32_t n)
{
    meko::Asset asset;
    asset.name = "grid";
    asset.generator = "step-cost";
    const double spacing = 0.1, centre = 0.5 * spacing * (n - 1);
    const auto id = [n](std::uint32_t x, std::uint32_t y) { return y * n + x; };
    for (std::uint32_t y = 0; y < n; ++y)
        for (std::uint32_t x = 0; x < n; ++x) {
            asset.positions.push_back({spacing * x - centre, spacing * y - centre});
            asset.masses.push_back(1.0);
        }
    const auto spring = [&](std::uint32_t i, std::uint32_t j, meko::SpringKind kind) {
        const double rest = meko::length(asset.positions[i] - asset.positions[j]);
        asset.springs.push_back({i, j, rest, 2000.0, 10.0, 20000.0, 100.0, kind});
    };
    for (std::uint32_t y = 0; y < n; ++y)
        for (std::uint32_t x = 0; x < n; ++x) {
            const bool edge_row = y == 0 || y == n - 1, edge_column = x == 0 || x == n - 1;
            if (x + 1 < n)
                spring(id(x, y), id(x + 1, y),
                       edge_row ? meko::SpringKind::hull : meko::SpringKind::internal);
            if (y + 1 < n)
                spring(id(x, y), id(x, y + 1),
                       edge_column ? meko::SpringKind::hull : meko::SpringKind::internal);
            if (x + 1 < n && y + 1 < n) {
                spring(id(x, y), id(x + 1, y + 1), meko::SpringKind::internal);
                asset.triangles.push_back({id(x, y), id(x + 1, y), id(x + 1, y + 1)});
                asset.triangles.push_back({id(x, y), id(x + 1, y + 1), id(x, y + 1)});
            }
        }
    for (std::uint32_t x = 0; x + 1 < n; ++x) asset.hull.push_back(id(x, 0));
    for (std::uint32_t y = 0; y + 1 < n; ++y) asset.hull.push_back(id(n - 1, y));
    for (std::uint32_t x = n - 1; x > 0; --x) asset.hull.push_back(id(x, n - 1));
    for (std::uint32_t y = n - 1; y > 0; --y) asset.hull.push_back(id(0, y));
    return asset;
}

// Sets the body model on runtimes whose BodyDef has one; false on older ones.
template <class Def>
bool set_model(Def& def, bool pressure, bool shape)
{
    if constexpr (requires { def.pressure = 1.0; }) {
        if (pressure) def.pressure = 500.0;
        if (shape) def.shape_stiffness = 0.5;
        return true;
    } else {
        return !pressure && !shape;
    }
}

} // namespace

int main(int argc, char** argv)
{
    const long steps = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 2000;
    const std::string model = argc > 2 ? argv[2] : "plain";
    if (steps < 0 || (model != "plain" && model != "pressure" && model != "shape" && model != "both")) {
        std::fprintf(stderr, "usage: meko_step_cost [STEPS >= 0] [plain|pressure|shape|both]\n");
        return 2;
    }
    const bool pressure = model == "pressure" || model == "both", shape = model == "shape" || model == "both";
    meko::WorldDef def;
    def.sleeping = false;
    def.gravity = {0.0, 0.0};
    def.dt = 1.0 / 240.0;
    def.contact.settings.bodies = false;
    meko::World world(def);
    const meko::Asset asset = grid(8);
    for (int b = 0; b < 64; ++b) {
        meko::BodyDef body;
        body.position = {2.0 * b, 0.0};
        body.rotation = 0.01 * b;
        if (!set_model(body, pressure, shape)) {
            std::fprintf(stderr, "meko_step_cost: this runtime has no body models\n");
            return 2;
        }
        world.add_body(asset, body);
    }
    for (long s = 0; s < steps; ++s) world.advance(1.0 / 240.0);
    // The final state, so that the steps cannot be optimised away and two builds can be compared.
    double sum = 0.0;
    for (const double x : world.positions_x()) sum += x;
    std::printf("%ld steps, %zu particles, sum of x %.17g\n", steps, world.particle_count(), sum);
    return 0;
}
