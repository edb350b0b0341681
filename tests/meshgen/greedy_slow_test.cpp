// Longer runs of the greedy spring mesh oracles: more and larger random polygons, 1,000-particle hulls.

#include <gtest/gtest.h>

#include "greedy_test_oracles.hpp"

namespace greedy_test {
namespace {

using meko::meshgen::greedy_mesh;

std::vector<Vec2> random_polygon(std::mt19937& rng, std::size_t n, int kind)
{
    if (kind == 0) return random_star_polygon(rng, n);
    return random_simple_polygon(rng, n, kind == 1);
}

TEST(GreedySlow, MatchesTheNaiveReferenceOnManyRandomPolygons)
{
    std::mt19937 rng(31);
    for (int round = 0; round < 120; ++round) {
        const std::size_t n = 4 + static_cast<std::size_t>(round % 11);
        const auto hull = random_polygon(rng, n, round % 3);
        for (double stop : {0.0, 10.0, 20.0, 30.0}) {
            const SpringMesh mesh = greedy_mesh(hull, stop);
            const auto reference = naive_greedy_springs(hull, stop);
            ASSERT_EQ(mesh.springs.size(), reference.size()) << "round " << round << " stop " << stop;
            for (std::size_t k = 0; k < reference.size(); ++k) {
                EXPECT_EQ(mesh.springs[k].i, reference[k].i) << round << " " << k;
                EXPECT_EQ(mesh.springs[k].j, reference[k].j) << round << " " << k;
                EXPECT_EQ(mesh.springs[k].kind, reference[k].kind) << round << " " << k;
            }
        }
    }
}

TEST(GreedySlow, MinTriangleAngleNeverExceedsTheConstrainedDelaunayOnManyPolygons)
{
    std::mt19937 rng(32);
    for (int round = 0; round < 150; ++round) {
        const std::size_t n = 4 + static_cast<std::size_t>(round % 50);
        const auto hull = random_polygon(rng, n, round % 3);
        const SpringMesh mesh = greedy_mesh(hull, 0.0);
        ASSERT_TRUE(triangles_are_spring_faces(mesh)) << round;
        EXPECT_LE(mesh_min_triangle_angle_deg(mesh), cdt_min_angle_deg(hull) + 1e-9) << round;
    }
}

TEST(GreedySlow, LargerRandomPolygonsAreValid)
{
    std::mt19937 rng(33);
    for (int round = 0; round < 6; ++round) {
        const std::size_t n = 60 + 25 * static_cast<std::size_t>(round);
        const auto hull = random_polygon(rng, n, round % 3);
        for (double stop : {0.0, 15.0}) expect_valid_mesh(hull, greedy_mesh(hull, stop));
    }
}

TEST(GreedySlow, ThousandParticleHullsAreValid)
{
    std::mt19937 rng(34);
    const auto circle = regular_polygon(1000);
    const SpringMesh round_mesh = greedy_mesh(circle, 0.0);
    EXPECT_EQ(round_mesh.springs.size(), 2 * circle.size() - 3);
    expect_valid_mesh(circle, round_mesh);
    const auto star = random_star_polygon(rng, 1000);
    const SpringMesh star_mesh = greedy_mesh(star, 0.0);
    EXPECT_TRUE(triangles_are_spring_faces(star_mesh));
    expect_valid_mesh(star, star_mesh);
}

} // namespace
} // namespace greedy_test
