#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "meko/world.hpp"
#include "test_assets.hpp"
#include "tunneling_oracle.hpp"

// Bodies spawned with particles exactly on obstacle segments (a level layout: a square's bottom on
// the floor, an edge along a slope, a corner in a valley or on a peak) and launched in every
// direction: no particle may ever end below the terrain or cross a segment, judged exactly.

namespace meko {
namespace {

// A grid square whose rest positions are all multiples of 1/4 (n = 3 or 5, masses 1/4), so its
// centre of mass and every placed particle are exact; mapped by (x, y) -> x u + y v (integer u, v
// with u x v > 0 keep the coordinates exact and the hull counter-clockwise).
Asset exact_square(Vec2 u, Vec2 v, int n = 5)
{
    Asset asset = test::grid_square(1.0, n, 0.25);
    for (Vec2& p : asset.positions) p = u * p.x + v * p.y;
    for (AssetSpring& s : asset.springs) s.rest_length = length(asset.positions[s.i] - asset.positions[s.j]);
    return asset;
}

struct Layout {
    std::string name;
    std::vector<std::vector<Vec2>> polylines; // graphs over x: the solid is below them
    Asset asset;
    Vec2 position; // where the body's centre of mass is placed
};

std::vector<Layout> layouts()
{
    const Asset square = exact_square({1.0, 0.0}, {0.0, 1.0});
    return {
        // Bottom row on the floor at y = 0, the square's centre at y = 0.5.
        {"floor", {{{-10.0, 0.0}, {10.0, 0.0}}}, square, {0.0, 0.5}},
        // The same floor cut at x = -0.25 and 0.25: particles on the shared end points.
        {"floor-pieces", {{{-10.0, 0.0}, {-0.25, 0.0}, {0.25, 0.0}, {10.0, 0.0}}}, square, {0.0, 0.5}},
        // An edge lying along the slope y = x / 2 (through grid points), a side of length sqrt(5).
        {"slope-edge", {{{-6.0, -3.0}, {6.0, 3.0}}}, exact_square({2.0, 1.0}, {-1.0, 2.0}), {0.5, 1.5}},
        // An axis-aligned square standing on its bottom-right corner on the slope.
        {"slope-corner", {{{-6.0, -3.0}, {6.0, 3.0}}}, square, {-0.5, 0.5}},
        // A diamond in a V: its two lower edges along the walls, its corner at the bottom.
        {"valley",
         {{{-4.0, 4.0}, {0.0, 0.0}, {4.0, 4.0}}},
         exact_square({1.0, 1.0}, {-1.0, 1.0}),
         {0.0, 1.0}},
        // A square balanced on a peak by the middle of its bottom edge.
        {"peak", {{{-4.0, -4.0}, {0.0, 0.0}, {4.0, -4.0}}}, square, {0.0, 0.5}},
        // A diamond balanced on a peak by its corner.
        {"peak-diamond",
         {{{-4.0, -4.0}, {0.0, 0.0}, {4.0, -4.0}}},
         exact_square({1.0, 1.0}, {-1.0, 1.0}),
         {0.0, 1.0}},
    };
}

// Exactly whether p is strictly below the terrain (polylines that are graphs over x).
bool below_terrain(const Obstacles& obstacles, Vec2 p)
{
    for (const Segment& s : obstacles.segments()) {
        const Segment up = s.a.x < s.b.x ? s : Segment{s.b, s.a};
        if (p.x < up.a.x || p.x > up.b.x) continue;
        if (CGAL::orientation(test::point(up.a), test::point(up.b), test::point(p)) == CGAL::RIGHT_TURN)
            return true;
    }
    return false;
}

int particles_on_obstacles(const World& world)
{
    int on = 0;
    for (std::size_t p = 0; p < world.particle_count(); ++p) {
        for (const Segment& s : world.obstacles().segments()) {
            if (test::on_segment(world.position(static_cast<std::uint32_t>(p)), s)) {
                ++on;
                break;
            }
        }
    }
    return on;
}

TEST(ObstacleSpawn, BodiesSpawnedOnTheTerrainNeverEndBelowItInAnyDirection)
{
    constexpr int directions = 24;
    for (const Layout& layout : layouts()) {
        for (const Integrator integrator : {Integrator::symplectic_euler, Integrator::rk4}) {
            for (const double speed : {0.0, 0.5, 3.0}) {
                for (int d = 0; d < (speed == 0.0 ? 1 : directions); ++d) {
                    const double angle = 2.0 * std::numbers::pi * d / directions;
                    const Vec2 velocity = Vec2{std::cos(angle), std::sin(angle)} * speed;
                    World world(test::world_def({0.0, -9.81}, integrator, 1.0 / 120.0));
                    for (const auto& line : layout.polylines) world.add_obstacle(line);
                    const BodyId id = world.add_body(layout.asset, test::body_at(layout.position, velocity));
                    const std::string what = layout.name + " " + to_string(integrator) + " speed " +
                                             std::to_string(speed) + " direction " + std::to_string(d);
                    ASSERT_GE(particles_on_obstacles(world),
                              layout.name.starts_with("slope-corner") || layout.name.starts_with("peak") ? 1
                                                                                                         : 3)
                        << what; // the layout really starts on the segments
                    for (int step = 0; step < 40; ++step) {
                        const Vec2 reference = world.center_of_mass(id);
                        std::vector<Vec2> start(world.particle_count());
                        for (std::size_t p = 0; p < start.size(); ++p)
                            start[p] = world.position(static_cast<std::uint32_t>(p));
                        world.step();
                        for (std::size_t p = 0; p < start.size(); ++p) {
                            const Vec2 end = world.position(static_cast<std::uint32_t>(p));
                            ASSERT_FALSE(below_terrain(world.obstacles(), end))
                                << what << " step " << step << " particle " << p;
                            for (const Segment& s : world.obstacles().segments())
                                ASSERT_FALSE(test::path_violates(start[p], end, s, reference))
                                    << what << " step " << step << " particle " << p;
                        }
                    }
                }
            }
        }
    }
}

// The case as it was reported: a square resting exactly on the floor pushed upward in its
// first step must leave the floor, not hook under it.
TEST(ObstacleSpawn, SquareOnTheFloorMovingUpLeavesIt)
{
    World world(test::world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 120.0));
    const Vec2 floor[] = {{-10.0, 0.0}, {10.0, 0.0}};
    world.add_obstacle(floor);
    const BodyId id =
        world.add_body(exact_square({1.0, 0.0}, {0.0, 1.0}), test::body_at({0.0, 0.5}, {0.0, 2.0}));
    world.step();
    EXPECT_GT(world.bounding_box(id).min.y, 0.0);
    EXPECT_EQ(world.last_contacts(), 0u);
}

} // namespace
} // namespace meko
