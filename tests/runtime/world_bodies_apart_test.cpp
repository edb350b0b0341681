#include <gtest/gtest.h>

#include <vector>

#include "meko/world.hpp"
#include "test_assets.hpp"

// Bodies apart: while every body stays inside the room it got when the pair sweep last found
// nothing, body contact skips the sweep. It must change nothing, and never let a body through.

namespace meko {
namespace {

using test::body_at;
using test::grid_square;
using test::world_def;

constexpr double dt = 1.0 / 240.0;

// Three squares over a floor with a corner: one dropped onto it, one thrown at the first from the
// side, one falling from high onto the pile later. They start far apart and meet after a while.
World pile_world(Integrator integrator)
{
    World world(world_def({0.0, -9.81}, integrator, dt));
    const std::vector<Vec2> floor{{-50.0, 0.0}, {0.0, -0.3}, {50.0, 0.0}};
    world.add_obstacle(floor);
    const Asset square = grid_square(0.5, 4, 0.05);
    world.add_body(square, body_at({0.0, 1.0}));
    world.add_body(square, body_at({-4.0, 1.5}, {4.0, 1.0}));
    world.add_body(square, body_at({0.3, 8.0}));
    return world;
}

// A square far from the pile and from the others added so (the k-th): adding a body ends every
// room, so a world that gets one every step runs the pair sweep every step.
BodyDef far_body(int k)
{
    return body_at({2000.0 + 2.0 * k, 2000.0});
}

class BodiesApart : public testing::TestWithParam<Integrator> {};

TEST_P(BodiesApart, SkippingThePairSweepChangesNoBit)
{
    constexpr int steps = 480;
    World skipping = pile_world(GetParam());
    World checking = pile_world(GetParam());
    const std::size_t pile_particles = skipping.particle_count();
    const Asset square = grid_square(0.5, 4, 0.05);
    int quiet_steps = 0;   // steps with no body contact, when the rooms can hold
    int contact_steps = 0; // steps with some
    for (int step = 0; step < steps; ++step) {
        checking.add_body(square, far_body(step));
        skipping.advance(dt);
        checking.advance(dt);
        (skipping.last_body_contacts() == 0 ? quiet_steps : contact_steps) += 1;
    }
    for (std::uint32_t p = 0; p < pile_particles; ++p) {
        EXPECT_EQ(skipping.position(p).x, checking.position(p).x) << p;
        EXPECT_EQ(skipping.position(p).y, checking.position(p).y) << p;
        EXPECT_EQ(skipping.velocity(p).x, checking.velocity(p).x) << p;
        EXPECT_EQ(skipping.velocity(p).y, checking.velocity(p).y) << p;
    }
    // Both kinds of step happened, and the squares, having met, are side by side, not inside
    // each other (0.5 m wide: centres at least about that far apart, less some squeeze).
    EXPECT_GT(quiet_steps, 100);
    EXPECT_GT(contact_steps, 10);
    for (std::uint32_t a = 0; a < 3; ++a) {
        for (std::uint32_t b = a + 1; b < 3; ++b) {
            const Vec2 d = skipping.center_of_mass(skipping.bodies()[a].id) -
                           skipping.center_of_mass(skipping.bodies()[b].id);
            EXPECT_GT(length(d), 0.4) << a << " " << b;
        }
    }
}

// The drift bound (paper-euler, symplectic Euler) and the box test of every body (verlet, rk4).
INSTANTIATE_TEST_SUITE_P(EveryBound, BodiesApart,
                         testing::Values(Integrator::paper_euler, Integrator::symplectic_euler,
                                         Integrator::verlet, Integrator::rk4),
                         [](const testing::TestParamInfo<Integrator>& param) {
                             return test::integrator_test_name(param.param);
                         });

// Two squares stacked on a floor fall asleep (rooms then leave out the sleeping pair, as the sweep
// does), then are woken by hand: waking must end the rooms, or the squares, whose rooms overlap,
// would sink into each other unseen.
World stack_world()
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, dt));
    const std::vector<Vec2> floor{{-5.0, 0.0}, {5.0, 0.0}};
    world.add_obstacle(floor);
    const Asset square = grid_square(0.5, 4, 0.5, {2000.0, 20.0}); // damped: it comes to rest
    for (int k = 0; k < 2; ++k) world.add_body(square, body_at({0.0, 0.26 + 0.51 * k}));
    return world;
}

TEST(BodiesApartSleeping, WakingAStackEndsTheRoomsAndChangesNoBit)
{
    World skipping = stack_world();
    World checking = stack_world();
    const std::size_t stack_particles = skipping.particle_count();
    const Asset square = grid_square(0.5, 4, 0.05);
    int step = 0;
    const auto run = [&](int steps) {
        for (int k = 0; k < steps; ++k, ++step) {
            checking.add_body(square, far_body(step));
            skipping.advance(dt);
            checking.advance(dt);
        }
    };
    run(960); // asleep after about 3 s
    ASSERT_EQ(skipping.sleeping_bodies(), 2u);
    skipping.wake(skipping.bodies()[1].id);
    checking.wake(checking.bodies()[1].id);
    EXPECT_EQ(skipping.sleeping_bodies(), 0u);
    run(240);
    for (std::uint32_t p = 0; p < stack_particles; ++p) {
        EXPECT_EQ(skipping.position(p).x, checking.position(p).x) << p;
        EXPECT_EQ(skipping.position(p).y, checking.position(p).y) << p;
    }
    // Still stacked: the top square on the bottom one, not in it.
    EXPECT_GT(skipping.center_of_mass(skipping.bodies()[1].id).y -
                  skipping.center_of_mass(skipping.bodies()[0].id).y,
              0.45);
}

TEST(BodiesApartSpeed, ABodyThrownFastAfterALongQuietStillHits)
{
    World world(world_def({0.0, 0.0}, Integrator::symplectic_euler, dt));
    const Asset square = grid_square(0.5, 4, 0.05);
    const BodyId still = world.add_body(square, body_at({0.0, 0.0}));
    const BodyId thrown = world.add_body(square, body_at({-3.0, 0.0}));
    for (int step = 0; step < 240; ++step) world.advance(dt); // apart, by a wide margin
    world.set_body_velocity(thrown, {40.0, 0.0});             // 0.17 m a step: crosses the gap in 14
    for (int step = 0; step < 120; ++step) world.advance(dt);
    EXPECT_LT(world.bounding_box(thrown).max.x, world.bounding_box(still).min.x + 0.05);
}

} // namespace
} // namespace meko
