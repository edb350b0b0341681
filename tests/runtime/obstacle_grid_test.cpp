#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "meko/internal/collision.hpp"
#include "meko/obstacle.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

// The broad phase: Obstacles::visit_near must report exactly the segments whose boxes meet the
// query box, each once, for any layout (long segments over many cells, tiny ones, collinear
// floors, boxes outside the grid, NaN boxes), and contact results must not depend on it.

namespace meko {
namespace {

std::vector<std::uint32_t> brute_force(const Obstacles& obstacles, Vec2 lo, Vec2 hi)
{
    std::vector<std::uint32_t> found;
    const auto boxes = obstacles.boxes();
    for (std::uint32_t k = 0; k < obstacles.size(); ++k) {
        const double* b = &boxes[4 * k];
        if (b[0] <= hi.x && b[2] >= lo.x && b[1] <= hi.y && b[3] >= lo.y) found.push_back(k);
    }
    return found;
}

std::vector<std::uint32_t> visited(const Obstacles& obstacles, Vec2 lo, Vec2 hi)
{
    std::vector<std::uint32_t> found;
    obstacles.visit_near(lo, hi, [&](std::uint32_t k) {
        found.push_back(k);
        return true;
    });
    std::sort(found.begin(), found.end());
    return found;
}

Obstacles mixed_layout(std::mt19937_64& rng)
{
    std::uniform_real_distribution<double> real(-20.0, 20.0);
    std::uniform_real_distribution<double> small(-0.5, 0.5);
    Obstacles obstacles;
    std::vector<Vec2> terrain;
    for (int k = 0; k <= 200; ++k) terrain.push_back({-20.0 + 0.2 * k, std::sin(0.3 * k)});
    obstacles.add_polyline(terrain);
    for (int k = 0; k < 50; ++k) {
        const Vec2 a{real(rng), real(rng)};
        const Vec2 line[] = {a, a + Vec2{small(rng), small(rng)}};
        obstacles.add_polyline(line);
    }
    const Vec2 diagonal[] = {{-20.0, -20.0}, {20.0, 20.0}}; // over many cells
    obstacles.add_polyline(diagonal);
    const Vec2 tiny[] = {{1.0, 1.0}, {1.0 + 1e-9, 1.0}};
    obstacles.add_polyline(tiny);
    return obstacles;
}

TEST(ObstacleGrid, VisitsExactlyTheSegmentsWhoseBoxesMeetTheQueryOnce)
{
    std::mt19937_64 rng(3);
    const Obstacles obstacles = mixed_layout(rng);
    EXPECT_GT(obstacles.grid_columns() * obstacles.grid_rows(), 100u);
    EXPECT_LE(obstacles.grid_columns() * obstacles.grid_rows(), 4 * obstacles.size() + 16);
    std::uniform_real_distribution<double> real(-25.0, 25.0);
    std::uniform_real_distribution<double> size(0.0, 3.0);
    for (int q = 0; q < 20000; ++q) {
        Vec2 lo{real(rng), real(rng)};
        const double scale = q % 10 == 0 ? 30.0 : 1.0;
        Vec2 hi = lo + Vec2{size(rng), size(rng)} * scale;
        if (q % 7 == 0) hi = lo; // a point
        const std::vector<std::uint32_t> got = visited(obstacles, lo, hi);
        ASSERT_TRUE(std::adjacent_find(got.begin(), got.end()) == got.end()) << q; // no duplicates
        ASSERT_EQ(got, brute_force(obstacles, lo, hi)) << q;
    }
    // Outside the grid, enormous and NaN boxes.
    EXPECT_TRUE(visited(obstacles, {100.0, 100.0}, {101.0, 101.0}).empty());
    EXPECT_EQ(visited(obstacles, {-1e300, -1e300}, {1e300, 1e300}).size(), obstacles.size());
    EXPECT_TRUE(visited(obstacles, {NAN, 0.0}, {1.0, 1.0}).empty());
    EXPECT_TRUE(obstacles.touches_box({0.9, 0.9}, {1.1, 1.1}));
    EXPECT_FALSE(obstacles.touches_box({100.0, 100.0}, {101.0, 101.0}));
}

TEST(ObstacleGrid, FlatFloorsAndSingleSegmentsBuildSmallGrids)
{
    Obstacles floor;
    std::vector<Vec2> points;
    for (int k = 0; k <= 2000; ++k) points.push_back({-10.0 + 0.01 * k, 0.0});
    floor.add_polyline(points);
    EXPECT_EQ(floor.grid_rows(), 1u);
    EXPECT_GE(floor.grid_columns(), 1000u);
    EXPECT_EQ(visited(floor, {0.004, -1.0}, {0.006, 1.0}).size(), 1u);
    Obstacles one;
    const Vec2 line[] = {{0.0, 0.0}, {1.0, 1.0}};
    one.add_polyline(line);
    EXPECT_EQ(one.grid_columns() * one.grid_rows(), 1u);
    EXPECT_EQ(visited(one, {0.5, 0.5}, {0.5, 0.5}).size(), 1u);
    const Obstacles empty;
    EXPECT_TRUE(visited(empty, {0.0, 0.0}, {1.0, 1.0}).empty());
}

// The same moves against the same segments, added as one polyline or as many (so the grid and
// the visiting order differ), give bit-identical results.
TEST(ObstacleGrid, ContactResultsDoNotDependOnTheGrid)
{
    std::vector<Vec2> points;
    for (int k = 0; k <= 64; ++k) points.push_back({-4.0 + 0.125 * k, (k % 4 == 0) ? 0.0 : 0.0625 * (k % 3)});
    Obstacles whole;
    whole.add_polyline(points);
    Obstacles pieces;
    const Vec2 big[] = {{-100.0, -50.0}, {-99.0, -50.0}}; // a far segment changes the cell size
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        const Vec2 line[] = {points[k], points[k + 1]};
        pieces.add_polyline(line);
    }
    pieces.add_polyline(big);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> x(-4.0, 4.0);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    ContactModel model;
    model.restitution = 0.4;
    model.friction = 0.3;
    for (int k = 0; k < 20000; ++k) {
        const Vec2 from{x(rng), 0.3 + 0.3 * unit(rng)};
        const Vec2 v{5.0 * unit(rng), -10.0 + 5.0 * unit(rng)};
        const Vec2 to = from + v / 60.0;
        const ParticleMove a = resolve_particle_move(whole, model, from, to, v, from);
        const ParticleMove b = resolve_particle_move(pieces, model, from, to, v, from);
        ASSERT_EQ(a.position, b.position) << k;
        ASSERT_EQ(a.velocity, b.velocity) << k;
        ASSERT_EQ(a.bounces, b.bounces) << k;
    }
}

// A body far from every obstacle is skipped by World; one resting on the floor is resolved.
TEST(ObstacleGrid, WorldSkipsOnlyBodiesAwayFromObstacles)
{
    World world(test::world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 120.0));
    const Vec2 floor[] = {{-2.0, 0.0}, {2.0, 0.0}};
    world.add_obstacle(floor);
    const Asset square = test::grid_square(1.0, 3, 0.25);
    const BodyId low = world.add_body(square, test::body_at({0.0, 0.52}, {0.0, -3.0}));
    const BodyId far = world.add_body(square, test::body_at({10.0, 0.52}, {0.0, -3.0}));
    for (int s = 0; s < 120; ++s) world.step();
    EXPECT_GT(world.bounding_box(low).min.y, 0.0);
    EXPECT_LT(world.bounding_box(far).min.y, -1.0); // beyond the floor's end: it just falls
}

} // namespace
} // namespace meko
