#include <gtest/gtest.h>

#include <vector>

#include "meko/world.hpp"
#include "test_assets.hpp"

// Far-field skipping in the obstacle pass: a body found clear of every obstacle is not looked at
// again until the integrator's drift bound says it may have come near one. It must change nothing.

namespace meko {
namespace {

using test::body_at;
using test::grid_square;
using test::world_def;

constexpr double dt = 1.0 / 240.0;

// A short segment far from everything; adding one resets every body's clearance.
std::vector<Vec2> far_segment(int k)
{
    return {{1000.0 + k, 500.0}, {1000.5 + k, 500.0}};
}

// Two squares dropped side by side onto a floor, the second into the first's path, with
// `far_segments` far segments added before the first step.
World drop_world(Integrator integrator, int far_segments)
{
    World world(world_def({0.0, -9.81}, integrator, dt));
    const std::vector<Vec2> floor{{-50.0, 0.0}, {0.0, -0.3}, {50.0, 0.0}};
    world.add_obstacle(floor);
    const Asset square = grid_square(0.5, 4, 0.05);
    world.add_body(square, body_at({-1.0, 3.0}, {2.0, -4.0}));
    world.add_body(square, body_at({0.5, 1.0}, {-1.0, 0.0}));
    for (int k = 0; k < far_segments; ++k) world.add_obstacle(far_segment(k));
    return world;
}

class FarField : public testing::TestWithParam<Integrator> {};

TEST_P(FarField, SkippingBodiesFarFromObstaclesChangesNoBit)
{
    constexpr int steps = 600;
    World skipping = drop_world(GetParam(), steps);
    World checking = drop_world(GetParam(), 0); // a new segment every step: nothing is ever skipped
    for (int step = 0; step < steps; ++step) {
        checking.add_obstacle(far_segment(step));
        skipping.advance(dt);
        checking.advance(dt);
    }
    ASSERT_EQ(skipping.particle_count(), checking.particle_count());
    for (std::uint32_t p = 0; p < skipping.particle_count(); ++p) {
        EXPECT_EQ(skipping.position(p).x, checking.position(p).x) << p;
        EXPECT_EQ(skipping.position(p).y, checking.position(p).y) << p;
        EXPECT_EQ(skipping.velocity(p).x, checking.velocity(p).x) << p;
        EXPECT_EQ(skipping.velocity(p).y, checking.velocity(p).y) << p;
    }
    // Both fell onto the floor and stayed there (forward Euler, left out, blows up at this step).
    for (std::uint32_t b = 0; b < 2; ++b) {
        EXPECT_LT(skipping.center_of_mass(skipping.bodies()[b].id).y, 1.0);
        EXPECT_GT(skipping.bounding_box(skipping.bodies()[b].id).min.y, -0.31);
    }
}

INSTANTIATE_TEST_SUITE_P(DriftBound, FarField,
                         testing::Values(Integrator::paper_euler, Integrator::symplectic_euler),
                         [](const testing::TestParamInfo<Integrator>& param) {
                             return test::integrator_test_name(param.param);
                         });

TEST(FarField, AnObstacleAddedLaterStopsABodyThatWasFarFromEverything)
{
    World world(world_def({0.0, 0.0}, Integrator::symplectic_euler, dt));
    const std::vector<Vec2> far_floor{{-10.0, -1000.0}, {10.0, -1000.0}};
    world.add_obstacle(far_floor);
    const BodyId body = world.add_body(grid_square(0.5, 4, 0.05), body_at({0.0, 0.0}, {0.0, -3.0}));
    for (int step = 0; step < 10; ++step) world.advance(dt); // found clear by a wide margin
    const std::vector<Vec2> near_floor{{-2.0, -0.6}, {2.0, -0.6}};
    world.add_obstacle(near_floor);
    for (int step = 0; step < 240; ++step) world.advance(dt);
    const Box box = world.bounding_box(body);
    EXPECT_GE(box.min.y, -0.6);
}

} // namespace
} // namespace meko
