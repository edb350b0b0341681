#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "../test_assets.hpp"
#include "meko/world.hpp"

// Contact begin and end events between a body and an obstacle, and between bodies: when they are
// reported, what they carry, and that a world without events reports none.

namespace meko {
namespace {

using test::grid_square;
using test::world_def;

constexpr double dt = 1.0 / 120.0;
constexpr double g = 9.81;

struct Drop {
    World world{world_def({0.0, -g}, Integrator::symplectic_euler, dt, auto_substeps)};
    ObstacleId floor;
    BodyId body;
};

// A square (0.5 m) dropped so that its lowest particle falls `height` onto a floor at y = 0.
Drop drop(double height, bool events)
{
    Drop d;
    const Vec2 floor_points[] = {{-5.0, 0.0}, {5.0, 0.0}};
    ObstacleDef floor;
    floor.points = floor_points;
    floor.user_data = 77;
    d.floor = d.world.add_obstacle(floor);
    BodyDef def;
    def.position = {0.0, 0.25 + height};
    def.contact_events = events;
    def.user_data = 42;
    d.body = d.world.add_body(grid_square(0.5, 4, 0.05), def);
    return d;
}

TEST(ContactEvents, LandingBeginsWithTheImpactSpeedAndUserData)
{
    constexpr double height = 1.0;
    Drop d = drop(height, true);
    std::vector<ContactEvent> begins;
    int ends = 0;
    for (int frame = 0; frame < 240; ++frame) {
        d.world.step();
        for (const ContactEvent& e : d.world.contact_begins()) begins.push_back(e);
        ends += static_cast<int>(d.world.contact_ends().size());
    }
    // The soft square bounces off the floor on its springs, then settles touching it.
    ASSERT_GE(begins.size(), 1u);
    EXPECT_EQ(ends + 1, static_cast<int>(begins.size()));
    const ContactEvent& e = begins[0];
    EXPECT_EQ(e.body, d.body);
    EXPECT_EQ(e.other, BodyId{});
    EXPECT_EQ(e.obstacle, d.floor);
    EXPECT_EQ(e.user_data, 42u);
    EXPECT_EQ(e.other_user_data, 77u);
    // The speed at the start of the frame it landed in: the free fall's, less at most a frame of g.
    EXPECT_NEAR(e.approach_speed, std::sqrt(2.0 * g * height), g * dt + 0.05);
    EXPECT_NEAR(e.normal.y, 1.0, 1e-6);
    EXPECT_NEAR(e.point.y, 0.0, 1e-3);
    EXPECT_LE(std::abs(e.point.x), 0.25 + 1e-3);
}

TEST(ContactEvents, AContactHeldWhileAsleepStaysBegunAndEndsWhenLifted)
{
    Drop d = drop(0.2, true);
    int begins = 0, ends = 0, frames = 0;
    while (!d.world.is_asleep(d.body) && frames++ < 2000) {
        d.world.step();
        begins += static_cast<int>(d.world.contact_begins().size());
        ends += static_cast<int>(d.world.contact_ends().size());
    }
    ASSERT_TRUE(d.world.is_asleep(d.body));
    ASSERT_GE(begins, 1);
    EXPECT_EQ(ends + 1, begins);
    ends = 0;
    for (int k = 0; k < 60; ++k) { // asleep: nothing new
        d.world.step();
        EXPECT_TRUE(d.world.contact_begins().empty());
        EXPECT_TRUE(d.world.contact_ends().empty());
    }
    d.world.set_body_velocity(d.body, {0.0, 3.0});
    d.world.wake(d.body);
    for (int k = 0; k < 10 && ends == 0; ++k) {
        d.world.step();
        ends += static_cast<int>(d.world.contact_ends().size());
        ASSERT_TRUE(d.world.contact_begins().empty());
    }
    ASSERT_EQ(ends, 1);
}

TEST(ContactEvents, OnlyBodiesThatAskReportContacts)
{
    Drop d = drop(0.3, false);
    for (int frame = 0; frame < 120; ++frame) {
        d.world.step();
        EXPECT_TRUE(d.world.contact_begins().empty());
        EXPECT_TRUE(d.world.contact_ends().empty());
    }
}

TEST(ContactEvents, TwoBodiesMeetWithTheirClosingSpeed)
{
    World world(world_def({0.0, 0.0}, Integrator::symplectic_euler, dt, auto_substeps));
    const Asset square = grid_square(0.5, 4, 0.05);
    BodyDef left;
    left.position = {-1.0, 0.0};
    left.velocity = {1.0, 0.0};
    left.user_data = 1;
    BodyDef right = left;
    right.position = {1.0, 0.0};
    right.velocity = {-1.0, 0.0};
    right.user_data = 2;
    right.contact_events = true; // one of the pair asking is enough
    const BodyId a = world.add_body(square, left);
    const BodyId b = world.add_body(square, right);
    std::vector<ContactEvent> begins;
    for (int frame = 0; frame < 120 && begins.empty(); ++frame) {
        world.step();
        begins.assign(world.contact_begins().begin(), world.contact_begins().end());
    }
    ASSERT_EQ(begins.size(), 1u);
    EXPECT_EQ(begins[0].body, a); // the lower position in bodies()
    EXPECT_EQ(begins[0].other, b);
    EXPECT_EQ(begins[0].obstacle, ObstacleId{});
    EXPECT_EQ(begins[0].user_data, 1u);
    EXPECT_EQ(begins[0].other_user_data, 2u);
    EXPECT_NEAR(begins[0].approach_speed, 2.0, 1e-6);
    EXPECT_NEAR(begins[0].normal.x, -1.0, 1e-6); // from b toward a
    EXPECT_NEAR(begins[0].point.x, 0.0, 0.02);
}

TEST(ContactEvents, ADestroyedObstacleEndsItsContactsWithoutAnEvent)
{
    Drop d = drop(0.2, true);
    for (int frame = 0; frame < 60; ++frame) d.world.step();
    d.world.destroy_obstacle(d.floor);
    EXPECT_FALSE(d.world.is_valid(d.floor));
    EXPECT_FALSE(d.world.is_asleep(d.body));
    for (int frame = 0; frame < 60; ++frame) {
        d.world.step();
        EXPECT_TRUE(d.world.contact_ends().empty());
    }
    EXPECT_LT(d.world.center_of_mass(d.body).y, -0.5); // it fell through where the floor was
}

TEST(ContactEvents, AKinematicPlatformReportsItsContactsAndRaysHitIt)
{
    World world(world_def({0.0, -9.81}, Integrator::symplectic_euler, dt, auto_substeps));
    const Vec2 plank[] = {{-1.5, 0.0}, {1.5, 0.0}};
    ObstacleDef platform;
    platform.points = plank;
    platform.kinematic = true;
    platform.position = {0.0, 1.0};
    platform.user_data = 8;
    const ObstacleId id = world.add_obstacle(platform);
    BodyDef def;
    def.position = {0.0, 1.6};
    def.contact_events = true;
    const BodyId body = world.add_body(grid_square(0.5, 4, 0.05), def);
    world.set_obstacle_velocity(id, {0.5, 0.0}, 0.0);
    std::vector<ContactEvent> begins;
    for (int frame = 0; frame < 120; ++frame) {
        world.step();
        for (const ContactEvent& e : world.contact_begins()) begins.push_back(e);
    }
    ASSERT_GE(begins.size(), 1u);
    EXPECT_EQ(begins[0].body, body);
    EXPECT_EQ(begins[0].obstacle, id);
    EXPECT_EQ(begins[0].other_user_data, 8u);
    // The platform moved 0.5 m: a ray beside the body finds it where it is now.
    const double x = world.obstacle_placement(id).position.x + 1.2;
    const std::optional<RayHit> hit = world.ray_cast({x, 3.0}, {x, -1.0});
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->obstacle, id);
    EXPECT_EQ(hit->user_data, 8u);
    EXPECT_NEAR(hit->point.y, 1.0, 1e-12);
}

} // namespace
} // namespace meko
