// Sleeping: bodies at rest stop being integrated, a contact, a force or a velocity wakes them, and
// nothing jumps when they fall asleep or wake.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "meko/error.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

const std::vector<Vec2> floor_line{{-20.0, 0.0}, {20.0, 0.0}};

Asset box()
{
    return test::grid_square(0.5, 4, 0.5, {2000.0, 20.0});
}

World floor_world(bool sleeping = true)
{
    WorldDef def = test::world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 240.0);
    def.sleeping = sleeping;
    World world(def);
    world.add_obstacle(floor_line);
    return world;
}

// Steps until the body falls asleep; returns the steps taken, or -1 after `limit`.
int steps_until_asleep(World& world, BodyId body, int limit)
{
    for (int s = 1; s <= limit; ++s) {
        world.step();
        if (world.is_asleep(body)) return s;
    }
    return -1;
}

std::vector<double> positions(const World& world)
{
    std::vector<double> p(world.positions_x().begin(), world.positions_x().end());
    p.insert(p.end(), world.positions_y().begin(), world.positions_y().end());
    return p;
}

double largest_move(const std::vector<double>& a, const std::vector<double>& b)
{
    double largest = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) largest = std::max(largest, std::abs(a[k] - b[k]));
    return largest;
}

TEST(Sleeping, ABodyAtRestFallsAsleepAndStaysPut)
{
    World world = floor_world();
    const BodyId body = world.add_body(box(), test::body_at({0.0, 0.5}));
    const int steps = steps_until_asleep(world, body, 240 * 5);
    ASSERT_GT(steps, 0) << "never fell asleep in 5 s";
    // Not before it has been slow for sleep_time: it first falls for about 0.2 s.
    EXPECT_GE(steps * world.def().dt, world.def().sleep_time);
    EXPECT_EQ(world.sleeping_bodies(), 1u);
    const std::vector<double> before = positions(world);
    for (int s = 0; s < 240; ++s) world.step();
    EXPECT_EQ(positions(world), before); // not integrated: exactly still
    for (const double v : world.velocities_y()) EXPECT_EQ(v, 0.0);
}

TEST(Sleeping, TurnedOffNoBodySleeps)
{
    World world = floor_world(false);
    const BodyId body = world.add_body(box(), test::body_at({0.0, 0.5}));
    EXPECT_EQ(steps_until_asleep(world, body, 240 * 5), -1);
}

TEST(Sleeping, ForcesAndVelocitiesWakeABodyWithoutAJump)
{
    World world = floor_world();
    const BodyId body = world.add_body(box(), test::body_at({0.0, 0.5}));
    ASSERT_GT(steps_until_asleep(world, body, 240 * 5), 0);
    const std::vector<double> asleep = positions(world);
    world.apply_body_force(body, {8.0, 0.0}); // 1 m/s^2 on 8 kg
    EXPECT_FALSE(world.is_asleep(body));
    world.step(); // symplectic Euler: the first step from rest changes velocities only
    world.step();
    // Two steps from rest under 1 m/s^2 (and gravity, held by the floor): a few h^2 a, far below a
    // millimetre, and not zero.
    EXPECT_LT(largest_move(positions(world), asleep), 1e-3);
    EXPECT_GT(largest_move(positions(world), asleep), 0.0);

    ASSERT_GT(steps_until_asleep(world, body, 240 * 5), 0);
    world.set_body_velocity(body, {0.5, 0.0});
    EXPECT_FALSE(world.is_asleep(body));
    for (int s = 0; s < 24; ++s) world.step();
    EXPECT_GT(world.center_of_mass(body).x, 0.01);
}

TEST(Sleeping, ABodyHeldStillByAForceStaysAwake)
{
    // Pressed into the floor by a force every step, the body is slow but not at rest: as in Box2D,
    // each force restarts its sleep timer, so it does not sleep squashed once the force stops.
    World world = floor_world();
    const BodyId body = world.add_body(box(), test::body_at({0.0, 0.5}));
    for (int s = 0; s < 240 * 3; ++s) {
        world.apply_body_force(body, {0.0, -400.0});
        world.step();
        ASSERT_FALSE(world.is_asleep(body)) << "asleep under a force after " << s + 1 << " steps";
    }
    EXPECT_GT(steps_until_asleep(world, body, 240 * 5), 0); // left alone, it does sleep
}

TEST(Sleeping, ABodyDroppedOnASleeperWakesIt)
{
    World world = floor_world();
    const BodyId below = world.add_body(box(), test::body_at({0.0, 0.26}));
    ASSERT_GT(steps_until_asleep(world, below, 240 * 5), 0);
    const BodyId above = world.add_body(box(), test::body_at({0.0, 0.9}));
    bool woke = false;
    for (int s = 0; s < 240 && !woke; ++s) {
        world.step();
        woke = !world.is_asleep(below);
    }
    ASSERT_TRUE(woke);
    // Stacked, the two rest as one island: they fall asleep at the same step.
    for (int s = 0; s < 240 * 6 && !world.is_asleep(above); ++s) {
        world.step();
        if (world.is_asleep(above) || world.is_asleep(below)) {
            EXPECT_EQ(world.is_asleep(above), world.is_asleep(below)) << "step " << s;
        }
    }
    EXPECT_TRUE(world.is_asleep(above) && world.is_asleep(below));
    // The top body rests on the bottom one, not in it.
    EXPECT_GT(world.center_of_mass(above).y, world.center_of_mass(below).y + 0.4);
}

TEST(Sleeping, BadSettingsAreRefused)
{
    EXPECT_THROW(World(test::world_with([](WorldDef& d) { d.sleep_speed = -1.0; })), Error);
    EXPECT_THROW(World(test::world_with([](WorldDef& d) { d.sleep_time = 0.0; })), Error);
}

} // namespace
} // namespace meko
