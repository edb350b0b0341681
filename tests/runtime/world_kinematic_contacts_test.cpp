#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

// Kinematic obstacles in a world (runtime/src/contact/world_kinematic_contacts.cpp): placement,
// motion within steps, bodies riding them, waking, removal and the errors.

namespace meko {
namespace {

using test::body_at;
using test::world_def;

Asset sample(const std::string& name)
{
    return read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/" + name);
}

ObstacleId add_kinematic(World& world, std::span<const Vec2> points, Vec2 position = {}, double angle = 0.0)
{
    ObstacleDef def;
    def.points = points;
    def.kinematic = true;
    def.position = position;
    def.angle = angle;
    return world.add_obstacle(def);
}

Vec2 centre_of(const World& world, BodyId id)
{
    const Body& body = world.body(id);
    Vec2 sum;
    double mass = 0.0;
    for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count; ++p) {
        const double m = 1.0 / world.inverse_masses()[p];
        sum += Vec2{world.positions_x()[p], world.positions_y()[p]} * m;
        mass += m;
    }
    return sum / mass;
}

double lowest_y(const World& world, BodyId id)
{
    const Body& body = world.body(id);
    double y = INFINITY;
    for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count; ++p)
        y = std::min(y, world.positions_y()[p]);
    return y;
}

const std::vector<Vec2> plank{{-3.0, 0.0}, {3.0, 0.0}};

TEST(KinematicObstacles, SegmentsFollowTheTransformWithinAStep)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0, 4));
    const ObstacleId id = add_kinematic(world, plank, {0.0, 1.0});
    ASSERT_EQ(world.obstacles().size(), 1u);
    EXPECT_EQ(world.obstacles().segments()[0].a, (Vec2{-3.0, 1.0}));
    world.set_obstacle_transform(id, {2.0, 1.0}, std::numbers::pi / 2.0);
    world.step();
    const ObstaclePlacement at = world.obstacle_placement(id);
    EXPECT_EQ(at.position, (Vec2{2.0, 1.0}));
    EXPECT_EQ(at.angle, std::numbers::pi / 2.0);
    const Segment s = world.obstacles().segments()[0];
    EXPECT_NEAR(s.a.x, 2.0, 1e-12);
    EXPECT_NEAR(s.a.y, -2.0, 1e-12);
    EXPECT_NEAR(s.b.y, 4.0, 1e-12);
    world.step(); // reached: it stays
    EXPECT_EQ(world.obstacle_placement(id).position, (Vec2{2.0, 1.0}));
    world.set_obstacle_velocity(id, {1.0, 0.0}, 0.5);
    world.step();
    world.step();
    EXPECT_NEAR(world.obstacle_placement(id).position.x, 2.0 + 2.0 / 60.0, 1e-12);
    EXPECT_NEAR(world.obstacle_placement(id).angle, std::numbers::pi / 2.0 + 1.0 / 60.0, 1e-12);
    // Its segments are not in the static grid: the broad phase does not report them.
    EXPECT_FALSE(world.obstacles().touches_box({-10.0, -10.0}, {10.0, 10.0}));
}

TEST(KinematicObstacles, BadCallsThrow)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0));
    ObstacleDef def;
    def.points = plank;
    const ObstacleId fixed = world.add_obstacle(def);
    def.sensor = true;
    const ObstacleId sensor = world.add_obstacle(def);
    def.kinematic = true;
    EXPECT_THROW(world.add_obstacle(def), Error); // a kinematic sensor
    def.sensor = false;
    def.angle = NAN;
    EXPECT_THROW(world.add_obstacle(def), Error);
    EXPECT_THROW(world.set_obstacle_transform(fixed, {}, 0.0), Error);
    EXPECT_THROW(world.set_obstacle_velocity(sensor, {}, 0.0), Error);
    EXPECT_THROW(world.obstacle_placement(ObstacleId{}), Error);
    const ObstacleId moving = add_kinematic(world, plank);
    EXPECT_THROW(world.set_obstacle_velocity(moving, {NAN, 0.0}, 0.0), Error);
    world.destroy_obstacle(moving);
    EXPECT_THROW(world.set_obstacle_transform(moving, {}, 0.0), Error); // stale
    EXPECT_EQ(world.obstacles().size(), 1u);
}

// The test: a soft body resting on a platform moving at 1 m/s, friction 0.5, slips less
// than 1 cm per second relative to it once it has been carried up to speed. Slip is measured at
// the contact (the particles resting on the platform); the body above them sways back and forth
// from the jolt, its centre within a few centimetres.
TEST(KinematicObstacles, BodyRidesAPlatformMovingAtOneMetrePerSecond)
{
    WorldDef def = world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0);
    def.substeps = auto_substeps;
    def.contact.friction = 0.5;
    World world(def);
    const std::vector<Vec2> platform{{-1.5, 0.0}, {1.5, 0.0}};
    const ObstacleId id = add_kinematic(world, platform);
    const BodyId body = world.add_body(sample("square.greedy.meko"), body_at({0.0, 0.6}));
    for (int k = 0; k < 120; ++k) world.step(); // settles on the still platform
    EXPECT_GT(lowest_y(world, body), 0.0);
    EXPECT_LT(lowest_y(world, body), 0.2);
    world.set_obstacle_velocity(id, {1.0, 0.0}, 0.0);
    for (int k = 0; k < 60; ++k) world.step(); // carried up to speed
    const Body& b = world.body(body);
    std::vector<std::uint32_t> resting;
    for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p)
        if (world.positions_y()[p] < 1e-3) resting.push_back(p);
    ASSERT_GE(resting.size(), 2u);
    const auto contact_x = [&] {
        double x = 0.0;
        for (const std::uint32_t p : resting) x += world.positions_x()[p];
        return x / static_cast<double>(resting.size()) - world.obstacle_placement(id).position.x;
    };
    const double start = contact_x();
    const double centre_start = centre_of(world, body).x - world.obstacle_placement(id).position.x;
    for (int k = 0; k < 120; ++k) {
        world.step();
        ASSERT_GT(lowest_y(world, body), 0.0) << k; // never through the platform
    }
    const double slip = contact_x() - start;
    EXPECT_LT(std::abs(slip), 0.02) << "slip over 2 s: " << slip;
    const double sway = centre_of(world, body).x - world.obstacle_placement(id).position.x - centre_start;
    EXPECT_LT(std::abs(sway), 0.05) << sway;
    EXPECT_NEAR(world.obstacle_placement(id).position.x, 3.0, 1e-9);
}

// An elevator moved by set_obstacle_transform each frame lifts a body, which never falls through.
TEST(KinematicObstacles, ElevatorLiftsABody)
{
    WorldDef def = world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0);
    def.substeps = auto_substeps;
    World world(def);
    const std::vector<Vec2> cup{{-2.0, 1.5}, {-2.0, 0.0}, {2.0, 0.0}, {2.0, 1.5}};
    const ObstacleId id = add_kinematic(world, cup);
    const BodyId body = world.add_body(sample("blob.greedy.meko"), body_at({0.0, 1.3})); // 2.3 m wide
    for (int k = 0; k < 60; ++k) world.step();
    for (int k = 1; k <= 120; ++k) {
        world.set_obstacle_transform(id, {0.0, 2.0 * k / 60.0}, 0.0); // 2 m/s up
        world.step();
        ASSERT_GT(lowest_y(world, body), 2.0 * k / 60.0) << k;
    }
    EXPECT_GT(centre_of(world, body).y, 4.0 + 0.5);
}

// A body on a spinning paddle is flung or carried, never through it.
TEST(KinematicObstacles, SpinningPaddleNeverLetsABodyThrough)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0, 2));
    const ObstacleId id = add_kinematic(world, plank);
    world.set_obstacle_velocity(id, {}, 2.0);
    const BodyId body = world.add_body(sample("square.greedy.meko"), body_at({1.5, 1.0}));
    const Body& b = world.body(body);
    std::uint32_t contacts = 0;
    for (int k = 0; k < 240; ++k) {
        // Which side of the paddle's line each particle is on, before and after the step.
        const auto sides = [&] {
            std::vector<int> out;
            const Segment s = world.obstacles().segments()[0];
            for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p) {
                const Vec2 q{world.positions_x()[p], world.positions_y()[p]};
                const double along = dot(q - s.a, s.b - s.a) / length_squared(s.b - s.a);
                out.push_back(along > 0.0 && along < 1.0 ? (cross(s.b - s.a, q - s.a) > 0.0 ? 1 : -1) : 0);
            }
            return out;
        };
        const std::vector<int> before = sides();
        world.step();
        contacts += world.last_contacts();
        const std::vector<int> after = sides();
        for (std::size_t i = 0; i < before.size(); ++i)
            ASSERT_FALSE(before[i] != 0 && after[i] != 0 && before[i] != after[i])
                << "step " << k << " particle " << i;
    }
    EXPECT_GT(contacts, 10u); // it did meet the paddle (and was flung off it)
}

TEST(KinematicObstacles, SleepingBodyWakesWhenItsPlatformMoves)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0));
    const ObstacleId id = add_kinematic(world, plank);
    const BodyId body = world.add_body(sample("square.greedy.meko"), body_at({0.0, 0.6}));
    for (int k = 0; k < 600 && !world.is_asleep(body); ++k) world.step();
    ASSERT_TRUE(world.is_asleep(body));
    world.set_obstacle_velocity(id, {0.0, 1.0}, 0.0);
    world.step();
    EXPECT_FALSE(world.is_asleep(body));
    for (int k = 0; k < 30; ++k) world.step();
    EXPECT_GT(lowest_y(world, body), world.obstacle_placement(id).position.y);
}

TEST(KinematicObstacles, DestroyingThePlatformDropsTheBody)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0));
    const std::vector<Vec2> floor{{-5.0, -2.0}, {5.0, -2.0}};
    world.add_obstacle(floor);
    const ObstacleId id = add_kinematic(world, plank);
    const ObstacleId other = add_kinematic(world, plank, {20.0, 0.0});
    const BodyId body = world.add_body(sample("square.greedy.meko"), body_at({0.0, 0.6}));
    for (int k = 0; k < 60; ++k) world.step();
    EXPECT_GT(lowest_y(world, body), 0.0);
    world.destroy_obstacle(id);
    EXPECT_FALSE(world.is_valid(id));
    EXPECT_EQ(world.obstacles().size(), 2u);
    for (int k = 0; k < 120; ++k) world.step();
    EXPECT_LT(lowest_y(world, body), -1.5);
    EXPECT_GT(lowest_y(world, body), -2.0);
    // The other one still moves, its segment where it is.
    world.set_obstacle_transform(other, {21.0, 0.0}, 0.0);
    world.step();
    EXPECT_EQ(world.obstacles().segments()[1].a, (Vec2{18.0, 0.0}));
}

// A platform slower than the sleep speed still carries what rests on it: the body never sleeps.
TEST(KinematicObstacles, SlowPlatformKeepsItsLoadAwake)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0));
    const ObstacleId id = add_kinematic(world, plank);
    const BodyId body = world.add_body(sample("square.greedy.meko"), body_at({0.0, 0.6}));
    world.set_obstacle_velocity(id, {0.02, 0.0}, 0.0); // below sleep_speed (0.05 m/s)
    for (int k = 0; k < 240; ++k) world.step();
    const double before = centre_of(world, body).x - world.obstacle_placement(id).position.x;
    for (int k = 0; k < 180; ++k) {
        world.step();
        ASSERT_FALSE(world.is_asleep(body)) << k;
    }
    const double after = centre_of(world, body).x - world.obstacle_placement(id).position.x;
    EXPECT_LT(std::abs(after - before), 0.01); // carried along, 6 cm in those 3 s
}

// Whether p is strictly inside the body's hull polygon (crossing count; the tips tested here are
// never within rounding of an edge).
bool inside_hull(const World& world, BodyId id, Vec2 p)
{
    const auto hull = world.hull(id);
    bool inside = false;
    for (std::size_t i = 0, j = hull.size() - 1; i < hull.size(); j = i++) {
        const Vec2 a{world.positions_x()[hull[i]], world.positions_y()[hull[i]]};
        const Vec2 b{world.positions_x()[hull[j]], world.positions_y()[hull[j]]};
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
            inside = !inside;
    }
    return inside;
}

// A kinematic spike's tip is a corner for body contact, as a static one's: it does not pierce a
// body between two hull particles, still or moving under it.
TEST(KinematicObstacles, SpikeTipDoesNotPierceABodyBetweenParticles)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 120.0, 2));
    const std::vector<Vec2> spike{{-3.0, 0.0}, {-0.02, 0.0}, {0.0, 0.6}, {0.02, 0.0}, {3.0, 0.0}};
    const ObstacleId id = add_kinematic(world, spike);
    // Particles 0.5 m apart: the spike tip falls between two bottom particles.
    const BodyId body = world.add_body(test::grid_square(1.0, 3, 0.5, {4000.0, 2.0}), body_at({0.0, 1.5}));
    for (int step = 0; step < 360; ++step) {
        if (step == 240) world.set_obstacle_velocity(id, {0.1, 0.05}, 0.0);
        world.step();
        const Vec2 tip = world.obstacle_placement(id).position + Vec2{0.0, 0.6};
        ASSERT_FALSE(inside_hull(world, body, tip)) << "the spike tip is inside the body at step " << step;
    }
    EXPECT_GT(world.last_body_contacts(), 0u); // resting on the tip
}

// Bit-identical for any worker count, as the static pass.
TEST(KinematicObstacles, SameResultForAnyWorkerCount)
{
    const auto run = [](int workers) {
        WorldDef def = world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0, 2);
        def.workers = workers;
        World world(def);
        const std::vector<Vec2> cup{{-4.0, 3.0}, {-4.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}};
        const ObstacleId id = add_kinematic(world, cup);
        world.set_obstacle_velocity(id, {0.5, 0.2}, 0.3);
        const Asset square = sample("square.greedy.meko");
        for (int k = 0; k < 40; ++k)
            world.add_body(square, body_at({-3.0 + 0.7 * (k % 8), 0.6 + 1.1 * (k / 8)}));
        for (int k = 0; k < 90; ++k) world.step();
        return std::vector<double>(world.positions_x().begin(), world.positions_x().end());
    };
    const std::vector<double> one = run(1);
    EXPECT_EQ(one, run(3));
}

} // namespace
} // namespace meko
