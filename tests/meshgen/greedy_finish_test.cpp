// The greedy mesh finished (the default bake): rigid on every hull, checked with exact predicates
// and the rigidity count, and the measured reason the faces are finished by their CDT.

#include <gtest/gtest.h>

#include "greedy_test_oracles.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace greedy_test {
namespace {

using meko::meshgen::Algorithm;
using meko::meshgen::greedy_mesh;
using meko::meshgen::GreedyFinish;
using meko::meshgen::HullSource;

// A spiky x-monotone polygon: a lower and an upper chain of random heights that never meet.
std::vector<Vec2> random_monotone_polygon(std::mt19937& rng, std::size_t n)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> xs;
    for (std::size_t k = 0; k < n; ++k) xs.push_back(unit(rng));
    std::sort(xs.begin(), xs.end());
    std::vector<Vec2> lower{{xs.front(), 0.0}};
    std::vector<Vec2> upper;
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const bool up = unit(rng) < 0.5;
        const double height = 0.05 + unit(rng);
        (up ? upper : lower).push_back({xs[k], up ? height : -height});
    }
    lower.push_back({xs.back(), 0.0});
    std::reverse(upper.begin(), upper.end());
    lower.insert(lower.end(), upper.begin(), upper.end());
    return lower;
}

// Random simple polygons of 10 to 1,000 vertices: untangled random points (real and on a grid)
// and star-shaped ones up to 100, star-shaped and spiky monotone ones beyond.
std::vector<std::vector<Vec2>> random_polygons()
{
    std::mt19937 rng(13);
    std::vector<std::vector<Vec2>> polygons;
    for (std::size_t n : {10u, 30u, 100u}) {
        polygons.push_back(random_simple_polygon(rng, n, false));
        polygons.push_back(random_simple_polygon(rng, n, true));
        polygons.push_back(random_star_polygon(rng, n));
    }
    for (std::size_t n : {300u, 1000u}) {
        polygons.push_back(random_star_polygon(rng, n));
        polygons.push_back(random_monotone_polygon(rng, n));
    }
    return polygons;
}

HullSource source_of(const std::vector<Vec2>& polygon)
{
    HullSource source;
    source.name = "random";
    source.hull = polygon;
    source.material.mode = meko::meshgen::CoefficientMode::raw; // what is measured is the topology
    return source;
}

TEST(GreedyFinish, DefaultBakeOfRandomPolygonsHasNoFloppyMode)
{
    for (const auto& polygon : random_polygons()) {
        SCOPED_TRACE(polygon.size());
        ASSERT_TRUE(polygon.size() > 300 || is_simple(polygon));
        const HullSource source = source_of(polygon);
        ASSERT_EQ(source.options.greedy_finish, GreedyFinish::cdt);
        const meko::Asset asset = meko::meshgen::bake(source, Algorithm::greedy);
        EXPECT_EQ(asset.metrics.floppy_modes, 0);
        EXPECT_EQ(asset.triangles.size(), polygon.size() - 2);
    }
}

TEST(GreedyFinish, PaperGreedyLeavesTheseSameHullsFloppy)
{
    // The test above can fail: the paper's algorithm alone, at the default stop angle, folds.
    std::size_t floppy = 0;
    for (const auto& polygon : random_polygons()) {
        HullSource source = source_of(polygon);
        source.options.greedy_finish = GreedyFinish::none;
        floppy += meko::meshgen::bake(source, Algorithm::greedy).metrics.floppy_modes > 0;
    }
    EXPECT_GT(floppy, 0u);
}

TEST(GreedyFinish, BothFinishesTriangulateTheInteriorWithSprings)
{
    std::mt19937 rng(21);
    for (int round = 0; round < 12; ++round) {
        const std::size_t n = 8 + static_cast<std::size_t>(round) * 3;
        const auto hull =
            round % 3 == 0 ? random_star_polygon(rng, n) : random_simple_polygon(rng, n, round % 3 == 1);
        for (GreedyFinish finish : {GreedyFinish::greedy, GreedyFinish::cdt}) {
            SCOPED_TRACE(std::to_string(round) + " " + meko::meshgen::to_string(finish));
            const SpringMesh paper = greedy_mesh(hull, 25.0);
            const SpringMesh mesh = greedy_mesh(hull, 25.0, finish);
            expect_valid_mesh(hull, mesh);
            EXPECT_TRUE(triangles_are_spring_faces(mesh));
            EXPECT_EQ(count_kind(mesh, SpringKind::internal), hull.size() - 3);
            // The paper's springs come first, unchanged; the finish only adds internal springs.
            ASSERT_GE(mesh.springs.size(), paper.springs.size());
            for (std::size_t k = 0; k < paper.springs.size(); ++k) {
                EXPECT_EQ(mesh.springs[k].i, paper.springs[k].i);
                EXPECT_EQ(mesh.springs[k].j, paper.springs[k].j);
            }
            for (std::size_t k = paper.springs.size(); k < mesh.springs.size(); ++k)
                EXPECT_EQ(mesh.springs[k].kind, SpringKind::internal);
        }
    }
}

TEST(GreedyFinish, GreedyFinishIsTheGreedyWithoutStopAngleInsideTheBody)
{
    // Finishing by greedy continues the same sequence with no stop angle, internal springs only:
    // on a convex hull (no pockets) that is exactly the greedy with stop angle 0.
    for (std::size_t n : {7u, 16u, 40u}) {
        const auto hull = regular_polygon(n);
        const SpringMesh finished = greedy_mesh(hull, 30.0, GreedyFinish::greedy);
        const SpringMesh all = greedy_mesh(hull, 0.0);
        ASSERT_EQ(finished.springs.size(), all.springs.size());
        for (std::size_t k = 0; k < all.springs.size(); ++k) {
            EXPECT_EQ(finished.springs[k].i, all.springs[k].i) << n << " " << k;
            EXPECT_EQ(finished.springs[k].j, all.springs[k].j) << n << " " << k;
        }
    }
}

TEST(GreedyFinish, CdtFinishNeverHasASmallerMinAngleThanGreedyFinish)
{
    // Why the default is the CDT: per face it maximises the minimum angle over all triangulations,
    // so it can only match or beat greedy inside the same face; and it is never slower.
    std::mt19937 rng(22);
    int strictly_better = 0;
    for (int round = 0; round < 30; ++round) {
        const std::size_t n = 10 + static_cast<std::size_t>(round) * 2;
        const auto hull =
            round % 3 == 0 ? random_star_polygon(rng, n) : random_simple_polygon(rng, n, round % 3 == 1);
        const double by_cdt = mesh_min_triangle_angle_deg(greedy_mesh(hull, 15.0, GreedyFinish::cdt));
        const double by_greedy = mesh_min_triangle_angle_deg(greedy_mesh(hull, 15.0, GreedyFinish::greedy));
        EXPECT_GE(by_cdt, by_greedy - 1e-9) << round;
        strictly_better += by_cdt > by_greedy + 1e-9;
    }
    EXPECT_GT(strictly_better, 0);
}

} // namespace
} // namespace greedy_test
