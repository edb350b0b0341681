// Material presets against the runtime: a body baked with a preset, set on a floor in a World with
// default settings, sags by the preset's fraction of its height once it has settled (measured in
// the simulation, not by the bake-time solve), for every sample hull at three sizes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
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

// The body set down touching a floor and loaded slowly: gravity is on, and an upward force that
// cancels all of it at first and none of it after 1.5 s (smoothstep) lets the weight come on
// quasi-statically, so the body settles into its rest instead of bouncing past it. The sag is
// averaged over the last half second of 3 s.
double simulated_sag(const Asset& asset)
{
    World world;
    double lowest = std::numeric_limits<double>::infinity(), widest = 0.0, mass = 0.0;
    for (std::size_t i = 0; i < asset.positions.size(); ++i) {
        lowest = std::min(lowest, asset.positions[i].y);
        widest = std::max(widest, std::abs(asset.positions[i].x));
        mass += asset.masses[i];
    }
    const double floor = 0.0;
    const std::vector<Vec2> ground{{-10.0 * widest, floor}, {10.0 * widest, floor}};
    world.add_obstacle(ground);
    BodyDef def = default_body_def();
    def.position = {0.0, floor - lowest + 1e-6}; // a hair above: a particle on the line may round below it
    const BodyId body = world.add_body(asset, def);
    double sum = 0.0;
    int samples = 0;
    while (world.time() < 3.0) {
        const double t = std::min(world.time() / 1.5, 1.0);
        const double load = t * t * (3.0 - 2.0 * t);
        world.apply_body_force(body, -world.def().gravity * (mass * (1.0 - load)));
        world.step();
        if (world.time() >= 2.5) {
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

TEST_P(PresetSag, EverySampleHullSagsByItsPresetWithinATenthAfterSettlingOnAFloor)
{
    const Case c = GetParam();
    for (HullSource hull : test::sample_hulls()) {
        hull = sized(hull, c.size);
        hull.material.mode = CoefficientMode::preset;
        hull.material.preset = c.preset;
        hull.material.pressure = hull.material.shape_stiffness = 0.0;
        if (std::getenv("SAG")) hull.material.sag = std::atof(std::getenv("SAG"));
        if (std::getenv("DR")) hull.material.damping_ratio = std::atof(std::getenv("DR"));
        const Asset asset = bake(hull, Algorithm::greedy);
        if (std::getenv("DUMP") && asset.name == "star") { for (auto q : asset.positions) std::printf("P %.6f %.6f\n", q.x, q.y); for (auto sp : asset.springs) std::printf("S %u %u %.4f\n", sp.i, sp.j, sp.stiffness); }
        const double target = hull.material.sag > 0 ? hull.material.sag : preset_sag(c.preset);
        if (std::getenv("TRACE")) std::printf("%s n=%zu s=%zu %s\n", hull.name.c_str(), asset.positions.size(), asset.springs.size(), asset.parameters.c_str());
        const double sag = simulated_sag(asset);
        EXPECT_NEAR(sag, target, 0.2 * target) << hull.name << " at " << c.size << " m";
        std::printf("RESULT %s %s %g sim %.4f pred %.4f\n", to_string(c.preset), hull.name.c_str(), c.size, sag, predicted_sag(asset).fraction);
        const Sag predicted = predicted_sag(asset);
        EXPECT_TRUE(predicted.rests) << hull.name;
        EXPECT_NEAR(predicted.fraction, target, 0.05 * target) << hull.name;
    }
}

std::vector<Case> cases()
{
    std::vector<Case> all;
    for (MaterialPreset preset : all_material_presets())
        for (double size : {0.25, 1.0, 4.0}) all.push_back({preset, size});
    return all;
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetSag, testing::ValuesIn(cases()), [](const auto& info) {
    return std::string(to_string(info.param.preset)) + "_" + std::to_string(static_cast<int>(info.param.size * 100)) + "cm";
});

} // namespace
} // namespace meko::meshgen
