#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "../test_assets.hpp"
#include "meko/world.hpp"

// Sensors (a sensor obstacle's zone or line, a sensor body) report the bodies that enter and leave
// them and push nothing; sleep events report bodies falling asleep and waking.

namespace meko {
namespace {

using test::grid_square;
using test::world_def;

constexpr double dt = 1.0 / 120.0;

struct Counts {
    int enters = 0, exits = 0;
    std::vector<SensorEvent> events;
};

void count(const World& world, Counts& c)
{
    for (const SensorEvent& e : world.sensor_enters()) {
        ++c.enters;
        c.events.push_back(e);
    }
    c.exits += static_cast<int>(world.sensor_exits().size());
}

// A square falling from y = 6 through whatever `add` puts in its way, onto nothing: its path.
std::vector<Vec2> fall(const std::function<void(World&)>& add, Counts* counts)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, dt, auto_substeps));
    add(world);
    BodyDef def;
    def.position = {0.0, 6.0};
    def.user_data = 5;
    const BodyId body = world.add_body(grid_square(0.5, 4, 0.05), def);
    std::vector<Vec2> path;
    for (int frame = 0; frame < 150; ++frame) {
        world.step();
        if (counts != nullptr) count(world, *counts);
        path.push_back(world.center_of_mass(body));
    }
    return path;
}

TEST(SensorObstacle, AClosedZoneReportsEnterAndExitAndPushesNothing)
{
    const std::vector<Vec2> zone{{-1.0, 2.0}, {1.0, 2.0}, {1.0, 3.0}, {-1.0, 3.0}, {-1.0, 2.0}};
    ObstacleId sensor;
    Counts counts;
    const auto with = fall(
        [&](World& world) {
            ObstacleDef def;
            def.points = zone;
            def.sensor = true;
            def.user_data = 9;
            sensor = world.add_obstacle(def);
        },
        &counts);
    const auto without = fall([](World&) {}, nullptr);
    EXPECT_EQ(counts.enters, 1);
    EXPECT_EQ(counts.exits, 1);
    ASSERT_EQ(counts.events.size(), 1u);
    EXPECT_EQ(counts.events[0].sensor_obstacle, sensor);
    EXPECT_EQ(counts.events[0].sensor_body, BodyId{});
    EXPECT_EQ(counts.events[0].sensor_user_data, 9u);
    EXPECT_EQ(counts.events[0].visitor_user_data, 5u);
    ASSERT_EQ(with.size(), without.size());
    for (std::size_t k = 0; k < with.size(); ++k) { // not a bit of difference: it pushes nothing
        EXPECT_EQ(with[k].x, without[k].x);
        EXPECT_EQ(with[k].y, without[k].y);
    }
}

TEST(SensorObstacle, AnOpenLineReportsTheBodyWhileItCrossesIt)
{
    const std::vector<Vec2> line{{-1.0, 2.5}, {1.0, 2.5}};
    Counts counts;
    fall(
        [&](World& world) {
            ObstacleDef def;
            def.points = line;
            def.sensor = true;
            world.add_obstacle(def);
        },
        &counts);
    EXPECT_EQ(counts.enters, 1);
    EXPECT_EQ(counts.exits, 1);
}

TEST(SensorObstacle, ItsMaskChoosesWhatItSees)
{
    const std::vector<Vec2> zone{{-1.0, 2.0}, {1.0, 2.0}, {1.0, 3.0}, {-1.0, 3.0}, {-1.0, 2.0}};
    Counts counts;
    fall(
        [&](World& world) {
            ObstacleDef def;
            def.points = zone;
            def.sensor = true;
            def.mask = 2u; // the square's category is 1
            world.add_obstacle(def);
        },
        &counts);
    EXPECT_EQ(counts.enters, 0);
    EXPECT_EQ(counts.exits, 0);
}

TEST(SensorBody, ReportsABodyPassingThroughItAndPushesNeither)
{
    World world(world_def({0.0, 0.0}, Integrator::symplectic_euler, dt, auto_substeps));
    const Asset square = grid_square(0.5, 4, 0.05);
    BodyDef zone;
    zone.sensor = true;
    zone.user_data = 3;
    const BodyId sensor = world.add_body(square, zone);
    BodyDef visitor_def;
    visitor_def.position = {-2.0, 0.1};
    visitor_def.velocity = {4.0, 0.0};
    visitor_def.user_data = 4;
    const BodyId visitor = world.add_body(square, visitor_def);
    Counts counts;
    for (int frame = 0; frame < 150; ++frame) {
        world.step();
        count(world, counts);
    }
    EXPECT_EQ(counts.enters, 1);
    EXPECT_EQ(counts.exits, 1);
    ASSERT_EQ(counts.events.size(), 1u);
    EXPECT_EQ(counts.events[0].sensor_body, sensor);
    EXPECT_EQ(counts.events[0].visitor, visitor);
    EXPECT_EQ(counts.events[0].sensor_user_data, 3u);
    EXPECT_EQ(counts.events[0].visitor_user_data, 4u);
    const Body& moving = world.body(visitor);
    for (std::uint32_t p = moving.first_particle; p < moving.first_particle + moving.particle_count; ++p)
        EXPECT_NEAR(world.velocity(p).x, 4.0, 1e-9); // spring forces at rest: rounding only
    EXPECT_NEAR(world.center_of_mass(sensor).x, 0.0, 1e-12);
    EXPECT_EQ(world.last_body_contacts(), 0u);
}

TEST(SensorBody, StillRestsOnObstacles)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, dt, auto_substeps));
    const Vec2 floor[] = {{-5.0, 0.0}, {5.0, 0.0}};
    world.add_obstacle(floor);
    BodyDef def;
    def.position = {0.0, 1.0};
    def.sensor = true;
    const BodyId body = world.add_body(grid_square(0.5, 4, 0.05), def);
    for (int frame = 0; frame < 240; ++frame) world.step();
    EXPECT_NEAR(world.center_of_mass(body).y, 0.25, 0.05);
}

TEST(SleepEvents, ABodyFallingAsleepAndWokenIsReportedOnce)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, dt, auto_substeps));
    const Vec2 floor[] = {{-5.0, 0.0}, {5.0, 0.0}};
    world.add_obstacle(floor);
    BodyDef def;
    def.position = {0.0, 0.3};
    def.user_data = 11;
    const BodyId body = world.add_body(grid_square(0.5, 4, 0.05), def);
    std::vector<SleepEvent> events;
    for (int frame = 0; frame < 1200 && events.empty(); ++frame) {
        world.step();
        events.assign(world.sleep_events().begin(), world.sleep_events().end());
    }
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].body, body);
    EXPECT_TRUE(events[0].asleep);
    EXPECT_EQ(events[0].user_data, 11u);
    EXPECT_TRUE(world.is_asleep(body));
    world.step();
    EXPECT_TRUE(world.sleep_events().empty());
    world.wake(body); // between calls: the next call reports it
    world.step();
    ASSERT_EQ(world.sleep_events().size(), 1u);
    EXPECT_FALSE(world.sleep_events()[0].asleep);
    world.step();
    EXPECT_TRUE(world.sleep_events().empty());
}

} // namespace
} // namespace meko
