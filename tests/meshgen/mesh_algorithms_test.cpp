#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

constexpr double degrees = 180.0 / std::numbers::pi;

double angle_at(Vec2 a, Vec2 b, Vec2 c)
{
    const Vec2 u = a - b;
    const Vec2 v = c - b;
    return std::atan2(std::abs(cross(u, v)), dot(u, v)) * degrees;
}

// Interior angle (degrees) of a counter-clockwise polygon at vertex k.
double interior_angle(const std::vector<Vec2>& p, std::size_t k)
{
    const std::size_t n = p.size();
    const Vec2 prev = p[(k + n - 1) % n];
    const Vec2 next = p[(k + 1) % n];
    const double a = angle_at(prev, p[k], next);
    return cross(p[k] - prev, next - p[k]) >= 0.0 ? a : 360.0 - a;
}

double polygon_area(const std::vector<Vec2>& p)
{
    double twice = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) twice += cross(p[k], p[(k + 1) % p.size()]);
    return 0.5 * twice;
}

double triangle_area_sum(const Asset& asset)
{
    double sum = 0.0;
    for (const AssetTriangle& t : asset.triangles)
        sum += 0.5 * cross(asset.positions[t.b] - asset.positions[t.a],
                           asset.positions[t.c] - asset.positions[t.a]);
    return sum;
}

class EverySample : public ::testing::TestWithParam<Algorithm> {};

TEST_P(EverySample, IsRigidAndCoversTheHull)
{
    for (const HullSource& hull : test::sample_hulls()) {
        SCOPED_TRACE(hull.name);
        const Asset asset = bake(hull, GetParam());
        EXPECT_EQ(asset.metrics.floppy_modes, 0);
        std::vector<Vec2> polygon = normalised_hull(hull.hull, hull.name);
        if (hull.options.resample_spacing > 0)
            polygon = resampled_hull(polygon, hull.options.resample_spacing, "r");
        // Triangles are counter-clockwise and tile the polygon exactly.
        EXPECT_NEAR(triangle_area_sum(asset), polygon_area(polygon), 1e-9 * polygon_area(polygon));
        EXPECT_EQ(asset.metrics.hull_springs, asset.hull.size());
    }
}

INSTANTIATE_TEST_SUITE_P(Rigid, EverySample,
                         ::testing::Values(Algorithm::greedy, Algorithm::cdt, Algorithm::cdt_hull,
                                           Algorithm::refined),
                         [](const auto& param_info) {
                             std::string name = to_string(param_info.param);
                             std::erase(name, '-');
                             return name;
                         });

TEST(Greedy, ThePaperAlgorithmAloneFoldsOnFineHulls)
{
    // Finishing is what makes greedy rigid: without it the fine circle keeps floppy quads.
    for (const HullSource& sample : test::sample_hulls()) {
        if (sample.name != "circle200") continue;
        HullSource paper = sample;
        paper.options.greedy_finish = GreedyFinish::none;
        EXPECT_GT(bake(paper, Algorithm::greedy).metrics.floppy_modes, 0);
        EXPECT_EQ(bake(sample, Algorithm::greedy).metrics.floppy_modes, 0);
        EXPECT_NE(bake(paper, Algorithm::greedy).parameters.find("\"greedy_finish\":\"none\""),
                  std::string::npos);
        return;
    }
    FAIL() << "no circle200 sample";
}

TEST(Cdt, TriangulatesThePolygonWithNMinusTwoTriangles)
{
    for (const HullSource& hull : test::sample_hulls()) {
        if (hull.options.resample_spacing > 0) continue;
        SCOPED_TRACE(hull.name);
        const Asset asset = bake(hull, Algorithm::cdt);
        const std::size_t n = hull.hull.size();
        EXPECT_EQ(asset.positions.size(), n);
        EXPECT_EQ(asset.triangles.size(), n - 2);
        EXPECT_EQ(asset.metrics.internal_springs, n - 3);
        EXPECT_EQ(asset.metrics.external_springs, 0u);
        // Without external springs the angles between springs are the triangles' angles.
        EXPECT_NEAR(asset.metrics.min_spring_angle_deg, asset.metrics.min_triangle_angle_deg, 1e-9);
    }
}

TEST(CdtHull, AddsExternalSpringsOnlyAcrossConcavities)
{
    for (const HullSource& hull : test::sample_hulls()) {
        SCOPED_TRACE(hull.name);
        const Asset inside = bake(hull, Algorithm::cdt);
        const Asset outside = bake(hull, Algorithm::cdt_hull);
        EXPECT_EQ(outside.metrics.internal_springs, inside.metrics.internal_springs);
        EXPECT_EQ(outside.triangles.size(), inside.triangles.size());
        const bool convex = hull.name == "triangle" || hull.name == "square" || hull.name == "circle200" ||
                            hull.name == "plank";
        if (convex)
            EXPECT_EQ(outside.metrics.external_springs, 0u);
        else
            EXPECT_GT(outside.metrics.external_springs, 0u);
    }
}

TEST(CdtHull, PlusHasOneExternalSpringPerConcaveCorner)
{
    HullSource plus = test::hull_of(
        "plus",
        {{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3}, {1, 2}, {0, 2}, {0, 1}, {1, 1}});
    const Asset asset = bake(plus, Algorithm::cdt_hull);
    // Each of the four notches is a right triangle outside the body: its long side is an external
    // spring on the convex hull.
    EXPECT_EQ(asset.metrics.external_springs, 4u);
}

TEST(Refined, MeetsItsAngleBoundExceptAtSmallInputAngles)
{
    auto hulls = test::sample_hulls();
    // A sliver wedge whose tip (vertex 0) is sharper than the bound.
    hulls.push_back(test::hull_of("wedge", {{0, 0}, {4, -0.3}, {4.2, 0}, {4, 0.3}}));
    for (HullSource& hull : hulls) {
        SCOPED_TRACE(hull.name);
        const double bound = hull.options.refine_min_angle_deg;
        std::vector<Vec2> polygon = normalised_hull(hull.hull, hull.name);
        if (hull.options.resample_spacing > 0)
            polygon = resampled_hull(polygon, hull.options.resample_spacing, "r");
        const Asset asset = bake(hull, Algorithm::refined);
        EXPECT_GT(asset.metrics.added_particles + asset.metrics.hull_particles, polygon.size() - 1);
        // Positions are centred; undo it to compare with the input vertices.
        const Vec2 shift = polygon[0] - asset.positions[0];
        for (const AssetTriangle& t : asset.triangles) {
            const Vec2 p[3] = {asset.positions[t.a] + shift, asset.positions[t.b] + shift,
                               asset.positions[t.c] + shift};
            for (int c = 0; c < 3; ++c) {
                const double angle = angle_at(p[(c + 2) % 3], p[c], p[(c + 1) % 3]);
                if (angle >= bound - 1e-6) continue;
                // A smaller angle is allowed only at an input corner sharper than the bound.
                bool at_sharp_corner = false;
                for (std::size_t k = 0; k < polygon.size(); ++k)
                    if (length(polygon[k] - p[c]) < 1e-9 && interior_angle(polygon, k) < bound)
                        at_sharp_corner = true;
                EXPECT_TRUE(at_sharp_corner)
                    << "angle " << angle << " at (" << p[c].x << ", " << p[c].y << ")";
            }
        }
    }
}

TEST(Refined, MaxEdgeAndLloydAddParticles)
{
    HullSource square = test::hull_of("square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    const Asset coarse = bake(square, Algorithm::refined);
    square.options.refine_max_edge = 0.1;
    const Asset fine = bake(square, Algorithm::refined);
    EXPECT_GT(fine.positions.size(), 4 * coarse.positions.size());
    for (const AssetSpring& s : fine.springs) EXPECT_LE(s.rest_length, 0.1 + 1e-9);
    square.options.lloyd_iterations = 5;
    const Asset smooth = bake(square, Algorithm::refined);
    EXPECT_EQ(smooth.metrics.floppy_modes, 0);
    EXPECT_NEAR(triangle_area_sum(smooth), 1.0, 1e-9);
    square.options.refine_max_edge = 1e-4;
    EXPECT_THROW(bake(square, Algorithm::refined), Error);
}

TEST(AllPairs, JoinsEveryPairAndKeepsKinds)
{
    const HullSource plus = test::hull_of(
        "plus",
        {{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3}, {1, 2}, {0, 2}, {0, 1}, {1, 1}});
    const Asset asset = bake(plus, Algorithm::all_pairs);
    const std::size_t n = plus.hull.size();
    EXPECT_EQ(asset.springs.size(), n * (n - 1) / 2);
    EXPECT_EQ(asset.metrics.hull_springs, n);
    std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (const AssetSpring& s : asset.springs) pairs.insert({std::min(s.i, s.j), std::max(s.i, s.j)});
    EXPECT_EQ(pairs.size(), asset.springs.size());
    // Vertices 0 and 2 are opposite corners of the bottom arm's square: inside. Vertices 2 and 5
    // join two reflex corners through the centre: inside. 0 and 3 cross the notch: outside.
    auto kind_of = [&](std::uint32_t i, std::uint32_t j) {
        for (const AssetSpring& s : asset.springs)
            if ((s.i == i && s.j == j) || (s.i == j && s.j == i)) return s.kind;
        return SpringKind::hull;
    };
    EXPECT_EQ(kind_of(0, 2), SpringKind::internal);
    EXPECT_EQ(kind_of(2, 5), SpringKind::internal);
    EXPECT_EQ(kind_of(1, 3), SpringKind::external);
    EXPECT_EQ(asset.metrics.floppy_modes, 0);
    EXPECT_EQ(asset.triangles.size(), n - 2);
}

TEST(Bake, RecordsGeneratorParametersAndSourceHash)
{
    HullSource hull = test::hull_of("tri", {{0, 0}, {1, 0}, {0.5, 0.8}});
    hull.source_hash = 0x1234;
    hull.options.refine_max_edge = 0.4;
    const Asset asset = bake(hull, Algorithm::refined);
    EXPECT_EQ(asset.name, "tri");
    EXPECT_EQ(asset.generator, "refined");
    EXPECT_EQ(asset.source_hash, 0x1234u);
    EXPECT_NE(asset.parameters.find("\"refine_max_edge\":0.4"), std::string::npos);
    EXPECT_GE(asset.metrics.build_ms, 0.0);
}

TEST(Bake, ResamplesTheHullFirst)
{
    HullSource hull = test::hull_of("square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    hull.options.resample_spacing = 0.25;
    const Asset asset = bake(hull, Algorithm::cdt);
    EXPECT_EQ(asset.hull.size(), 16u);
}

} // namespace
} // namespace meko::meshgen
