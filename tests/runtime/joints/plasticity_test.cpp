// Plasticity: a body dropped on a corner keeps its dent. At rest its springs' rest lengths have
// moved to where their current lengths put them (strain at the yield at most), and thrown off the
// corner into free fall (no load) it keeps the dented shape for 5 s, with shape matching on and off;
// the same body without plasticity springs back.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../test_assets.hpp"
#include "meko/world.hpp"

namespace meko::test {
namespace {

constexpr double yield = 0.01;

struct Drop {
    double max_rest_change = 0.0;    // largest |rest - original rest| / original rest at rest
    double max_strain_at_rest = 0.0; // largest |length - rest| / rest at rest
    double dent_at_rest = 0.0;       // mean |length - original rest| / original rest, on the corner
    double dent_flying_1s = 0.0;     // the same one and five seconds into free fall
    double dent_flying_5s = 0.0;
    bool hull_rest_follows = true;
};

double mean_change(const World& world, const std::vector<double>& original)
{
    double sum = 0.0;
    for (std::size_t s = 0; s < original.size(); ++s)
        sum += std::abs(world.spring_length(static_cast<std::uint32_t>(s)) - original[s]) / original[s];
    return sum / static_cast<double>(original.size());
}

Drop drop_on_corner(bool plastic, bool shape_matching)
{
    WorldDef def = world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 120.0, auto_substeps);
    def.sleeping = false;
    World world(def);
    const std::vector<Vec2> wedge{{-0.6, -0.4}, {0.0, 0.0}, {0.6, -0.4}};
    world.add_obstacle(wedge);
    SpringCoefficients c;
    c.stiffness = 3000.0;
    c.damping = 3.0;
    const BodyId body = world.add_body(grid_square(0.5, 6, 0.05, c), body_with([&](BodyDef& d) {
                                           d.position = {0.02, 0.6};
                                           if (plastic) d.plasticity = {yield, 20.0, 0.4};
                                           if (shape_matching) d.shape_stiffness = 0.2;
                                       }));
    const std::vector<double> original(world.spring_rest_lengths().begin(),
                                       world.spring_rest_lengths().end());
    while (world.time() < 3.0) world.step();
    Drop d;
    for (std::size_t s = 0; s < original.size(); ++s) {
        const double rest = world.spring_rest_lengths()[s];
        d.max_rest_change = std::max(d.max_rest_change, std::abs(rest - original[s]) / original[s]);
        d.max_strain_at_rest = std::max(
            d.max_strain_at_rest, std::abs(world.spring_length(static_cast<std::uint32_t>(s)) - rest) / rest);
    }
    const std::span<const std::uint32_t> hull_springs = world.hull_springs(body);
    for (std::size_t h = 0; h < hull_springs.size(); ++h) {
        if (hull_springs[h] == World::no_spring) continue;
        d.hull_rest_follows = d.hull_rest_follows && world.hull_rest_lengths(body)[h] ==
                                                         world.spring_rest_lengths()[hull_springs[h]];
    }
    d.dent_at_rest = mean_change(world, original);
    world.set_body_velocity(body, {4.0, 3.0}); // off the wedge, into a fall with nothing below
    const double launched = world.time();
    while (world.time() < launched + 1.0) world.step();
    d.dent_flying_1s = mean_change(world, original);
    while (world.time() < launched + 5.0) world.step();
    d.dent_flying_5s = mean_change(world, original);
    return d;
}

class PlasticDrop : public ::testing::TestWithParam<bool> {};

TEST_P(PlasticDrop, KeepsItsDent)
{
    const bool matched = GetParam();
    const Drop plastic = drop_on_corner(true, matched);
    const Drop elastic = drop_on_corner(false, matched);
    EXPECT_GT(plastic.max_rest_change, 0.05) << "no dent";
    // Rest lengths moved by what the lengths say: no spring is strained past the yield at rest
    // (up to what the body's weight on the corner still strains).
    EXPECT_LT(plastic.max_strain_at_rest, yield + 0.01);
    EXPECT_TRUE(plastic.hull_rest_follows);
    EXPECT_EQ(elastic.max_rest_change, 0.0);
    // Unloaded, the plastic body keeps its dented shape; the elastic one springs back.
    EXPECT_GT(plastic.dent_flying_1s, 0.7 * plastic.dent_at_rest);
    EXPECT_GT(plastic.dent_flying_5s, 0.7 * plastic.dent_at_rest);
    EXPECT_NEAR(plastic.dent_flying_5s, plastic.dent_flying_1s, 0.1 * plastic.dent_flying_1s);
    EXPECT_LT(elastic.dent_flying_5s, 0.3 * plastic.dent_flying_5s);
}

INSTANTIATE_TEST_SUITE_P(ShapeMatching, PlasticDrop, ::testing::Bool(),
                         [](const auto& param) { return param.param ? "matched" : "springs_only"; });

} // namespace
} // namespace meko::test
