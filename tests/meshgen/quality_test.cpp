#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

const double sqrt3 = std::sqrt(3.0);

TEST(QualityMetrics, EquilateralTriangle)
{
    Asset asset = test::asset_of({{0, 0}, {1, 0}, {0.5, sqrt3 / 2}}, {{0, 1}, {1, 2}, {2, 0}}, {{0, 1, 2}});
    asset.hull = {0, 1, 2};
    const QualityMetrics m = measure_quality(asset);
    EXPECT_EQ(m.hull_particles, 3u);
    EXPECT_EQ(m.added_particles, 0u);
    EXPECT_EQ(m.triangles, 1u);
    EXPECT_NEAR(m.min_triangle_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.max_triangle_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.p5_min_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.min_spring_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.max_spring_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.worst_radius_edge, 1.0 / sqrt3, 1e-12);
    EXPECT_EQ(m.floppy_modes, 0);
}

TEST(QualityMetrics, RightTriangleAnglesAndRadiusEdge)
{
    // 3-4-5 triangle: circumradius 2.5, shortest edge 3; angles 90, atan(3/4), atan(4/3).
    Asset asset = test::asset_of({{0, 0}, {4, 0}, {0, 3}}, {{0, 1}, {1, 2}, {2, 0}}, {{0, 1, 2}});
    asset.hull = {0, 1, 2};
    const QualityMetrics m = measure_quality(asset);
    EXPECT_NEAR(m.min_triangle_angle_deg, std::atan2(3.0, 4.0) * 180.0 / std::numbers::pi, 1e-9);
    EXPECT_NEAR(m.max_triangle_angle_deg, 90.0, 1e-9);
    EXPECT_NEAR(m.worst_radius_edge, 2.5 / 3.0, 1e-12);
}

TEST(QualityMetrics, PercentileIsNearestRank)
{
    // Twenty triangles: one sliver (min angle ~5.7 deg) and nineteen equilateral ones.
    std::vector<Vec2> positions;
    std::vector<AssetTriangle> triangles;
    for (std::uint32_t k = 0; k < 20; ++k) {
        const double x = 3.0 * k;
        const double h = k == 0 ? 0.05 : sqrt3 / 2;
        positions.insert(positions.end(), {{x, 0}, {x + 1, 0}, {x + 0.5, h}});
        triangles.push_back({3 * k, 3 * k + 1, 3 * k + 2});
    }
    Asset asset = test::asset_of(positions, {}, triangles);
    QualityMetrics m;
    m = measure_quality(asset);
    EXPECT_NEAR(m.p5_min_angle_deg, std::atan2(0.05, 0.5) * 180.0 / std::numbers::pi,
                1e-9); // rank ceil(0.05 * 20) = 1
    EXPECT_LT(m.min_triangle_angle_deg, 6.0);
}

TEST(QualityMetrics, SpringAnglesLeaveOutTheGapOutsideTheHull)
{
    // Unit square with one diagonal: angles between springs are 45 and 90 inside.
    Asset asset = test::asset_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}},
                                 {{0, 1, 2}, {0, 2, 3}});
    asset.hull = {0, 1, 2, 3};
    const QualityMetrics m = measure_quality(asset);
    EXPECT_NEAR(m.min_spring_angle_deg, 45.0, 1e-9);
    EXPECT_NEAR(m.max_spring_angle_deg, 90.0, 1e-9);
}

TEST(Rigidity, SquareWithoutDiagonalHasOneFloppyMode)
{
    const Asset square = test::asset_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
    EXPECT_EQ(measure_quality(square).floppy_modes, 1);
    const Asset braced =
        test::asset_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}});
    EXPECT_EQ(measure_quality(braced).floppy_modes, 0);
    const Asset both =
        test::asset_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {1, 3}});
    EXPECT_EQ(measure_quality(both).floppy_modes, 0);
}

TEST(Rigidity, CollinearSpringsAreFloppy)
{
    // Three particles on a line: the middle one can move sideways to first order.
    const Asset line = test::asset_of({{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 2}, {0, 2}});
    EXPECT_EQ(measure_quality(line).floppy_modes, 1);
}

TEST(Rigidity, LargeMeshesUseTheSparseAndGramPaths)
{
    // Refined 1 x 1 square with many particles (sparse QR) and all-pairs on a 40-gon (Gram matrix).
    HullSource square = test::hull_of("square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    square.options.refine_max_edge = 0.06;
    const Asset fine = bake(square, Algorithm::refined);
    ASSERT_GT(fine.positions.size(), 600u);
    EXPECT_EQ(fine.metrics.floppy_modes, 0);
    Asset loose = fine;
    std::erase_if(loose.springs, [&](const AssetSpring& s) { return s.i == 0 || s.j == 0; });
    loose.triangles.clear();
    EXPECT_EQ(measure_quality(loose).floppy_modes, 2); // particle 0 is free

    std::vector<Vec2> polygon;
    for (int k = 0; k < 40; ++k)
        polygon.push_back({std::cos(k * std::numbers::pi / 20), std::sin(k * std::numbers::pi / 20)});
    EXPECT_EQ(bake(test::hull_of("round", polygon), Algorithm::all_pairs).metrics.floppy_modes, 0);
}

} // namespace
} // namespace meko::meshgen
