// The paper's greedy max-min-angle spring mesh, checked against exact CGAL predicates, CGAL's
// constrained Delaunay triangulation and a naive reference implementation of the source paper's
// section 5 (docs/paper.md).

#include <gtest/gtest.h>

#include "greedy_test_oracles.hpp"
#include "meko/error.hpp"

namespace greedy_test {
namespace {

using meko::meshgen::greedy_mesh;

bool joins(const MeshSpring& s, std::uint32_t a, std::uint32_t b)
{
    return (s.i == a && s.j == b) || (s.i == b && s.j == a);
}

bool has_spring(const SpringMesh& mesh, std::uint32_t a, std::uint32_t b)
{
    return std::any_of(mesh.springs.begin(), mesh.springs.end(),
                       [&](const MeshSpring& s) { return joins(s, a, b); });
}

bool same_springs(const std::vector<MeshSpring>& a, const std::vector<MeshSpring>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].i != b[k].i || a[k].j != b[k].j || a[k].kind != b[k].kind) return false;
    return true;
}

std::string describe(const std::vector<MeshSpring>& springs)
{
    std::string text;
    for (const MeshSpring& s : springs)
        text += "{" + std::to_string(s.i) + "," + std::to_string(s.j) + "," +
                std::to_string(static_cast<int>(s.kind)) + "} ";
    return text;
}

// The paper's figure 5 (docs/paper.md, section 5) is a drawing of particles p0..p8 without
// coordinates, so this is a reconstruction, not the paper's data: nine particles with a shallow dent
// at p2, placed by hand so that the outcome the paper states holds ({p8, p5} first, then {p2, p8},
// and only the external {p1, p3} never added, its minimum angle being too small).
const std::vector<Vec2> figure5{{10.6, 0.7},  {8.7, 7.0},   {0.6, 7.1},   {-4.2, 8.2}, {-9.4, 4.3},
                                {-8.2, -3.9}, {-6.2, -8.4}, {2.9, -10.7}, {6.9, -5.9}};

TEST(Greedy, Figure5AddsP8P5ThenP2P8AndNeverTheExternalP1P3)
{
    ASSERT_TRUE(is_simple(figure5));
    const SpringMesh mesh = greedy_mesh(figure5, 10.0);
    expect_valid_mesh(figure5, mesh);
    ASSERT_GE(mesh.springs.size(), 11u);
    EXPECT_TRUE(joins(mesh.springs[9], 5, 8)) << describe(mesh.springs);
    EXPECT_TRUE(joins(mesh.springs[10], 2, 8)) << describe(mesh.springs);
    // Every candidate but {p1, p3} was added: the interior is fully triangulated, nothing outside.
    EXPECT_EQ(count_kind(mesh, SpringKind::internal), 6u);
    EXPECT_EQ(count_kind(mesh, SpringKind::external), 0u);
    EXPECT_TRUE(triangles_are_spring_faces(mesh));
    EXPECT_FALSE(has_spring(mesh, 1, 3));
    // {p1, p3} is the one candidate left, and only its small angle kept it out.
    const SpringMesh all = greedy_mesh(figure5, 0.0);
    ASSERT_EQ(all.springs.size(), mesh.springs.size() + 1);
    EXPECT_TRUE(joins(all.springs.back(), 1, 3));
    EXPECT_EQ(all.springs.back().kind, SpringKind::external);
    EXPECT_LT(std::min(angle_deg(figure5[3] - figure5[1], figure5[2] - figure5[1]),
                       angle_deg(figure5[1] - figure5[3], figure5[2] - figure5[3])),
              10.0);
}

TEST(Greedy, EverySpringIsTheBestCandidateAboveTheStopAngleWhenAdded)
{
    // What the paper's greedy promises, measured on its output with the naive angle at each step:
    // each spring's minimum angle (against the springs before it) is at least the stop angle and
    // never larger than the previous one's, since the best is taken and angles only shrink.
    std::mt19937 rng(17);
    for (int round = 0; round < 20; ++round) {
        const std::size_t n = 6 + static_cast<std::size_t>(round);
        const auto hull =
            round % 3 == 0 ? random_star_polygon(rng, n) : random_simple_polygon(rng, n, round % 3 == 1);
        for (double stop : {0.0, 15.0}) {
            const SpringMesh mesh = greedy_mesh(hull, stop);
            double previous = 360.0;
            for (std::size_t k = hull.size(); k < mesh.springs.size(); ++k) {
                const std::vector<MeshSpring> before(mesh.springs.begin(),
                                                     mesh.springs.begin() + static_cast<std::ptrdiff_t>(k));
                const double angle = min_pseudo_angle_against(hull, before, mesh.springs[k]);
                EXPECT_GE(angle, pseudo_angle_of_deg(stop)) << round << " spring " << k;
                EXPECT_LE(angle, previous) << round << " spring " << k;
                previous = angle;
            }
        }
    }
}

TEST(Greedy, AmongEqualMinimumAnglesTheSmallerLargestAngleWins)
{
    // The paper's secondary goal decides ties: find grid polygons where the first spring's choice
    // turns on it (not on the index order), and check greedy makes that choice.
    std::mt19937 rng(2024);
    int decided = 0;
    for (int round = 0; round < 400 && decided < 5; ++round) {
        const auto hull = random_simple_polygon(rng, 5 + static_cast<std::size_t>(round % 6), true);
        const auto tie = first_choice_decided_by_largest_angle(hull);
        if (!tie) continue;
        ++decided;
        const SpringMesh mesh = greedy_mesh(hull, 0.0);
        ASSERT_GT(mesh.springs.size(), hull.size());
        EXPECT_TRUE(joins(mesh.springs[hull.size()], tie->i, tie->j)) << round;
    }
    EXPECT_EQ(decided, 5);
}

TEST(Greedy, TriangleHasOnlyItsHull)
{
    const std::vector<Vec2> hull{{0, 0}, {1, 0}, {0, 1}};
    const SpringMesh mesh = greedy_mesh(hull, 0.0);
    expect_valid_mesh(hull, mesh);
    EXPECT_EQ(mesh.springs.size(), 3u);
    ASSERT_EQ(mesh.triangles.size(), 1u);
}

TEST(Greedy, SquareGetsOneDiagonalWithTieBrokenToTheSmallestPair)
{
    const std::vector<Vec2> hull{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const SpringMesh mesh = greedy_mesh(hull, 0.0);
    expect_valid_mesh(hull, mesh);
    ASSERT_EQ(mesh.springs.size(), 5u);
    // Both diagonals make 45 degrees everywhere: {0, 2} comes before {1, 3}.
    EXPECT_EQ(mesh.springs[4].i, 0u);
    EXPECT_EQ(mesh.springs[4].j, 2u);
    EXPECT_EQ(mesh.springs[4].kind, SpringKind::internal);
}

TEST(Greedy, StopAngleAbove45LeavesTheSquareFloppyButFilled)
{
    const std::vector<Vec2> hull{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const SpringMesh mesh = greedy_mesh(hull, 46.0);
    EXPECT_EQ(mesh.springs.size(), 4u);
    // The face left with four particles is still filled, without new springs.
    expect_valid_mesh(hull, mesh);
    EXPECT_FALSE(triangles_are_spring_faces(mesh));
}

TEST(Greedy, ConvexPolygonWithZeroStopAngleIsAFullTriangulation)
{
    for (std::size_t n : {5u, 6u, 13u, 24u}) {
        const auto hull = regular_polygon(n);
        const SpringMesh mesh = greedy_mesh(hull, 0.0);
        expect_valid_mesh(hull, mesh);
        EXPECT_EQ(mesh.springs.size(), 2 * n - 3) << n;
        EXPECT_EQ(count_kind(mesh, SpringKind::external), 0u);
        EXPECT_TRUE(triangles_are_spring_faces(mesh));
    }
}

TEST(Greedy, CollinearSideParticlesAreNeverCrossedOrPassedThrough)
{
    // A square resampled along its sides: many candidates would pass through particles.
    std::vector<Vec2> hull;
    for (int k = 0; k < 3; ++k) hull.push_back({static_cast<double>(k), 0});
    for (int k = 0; k < 3; ++k) hull.push_back({3, static_cast<double>(k)});
    for (int k = 3; k > 0; --k) hull.push_back({static_cast<double>(k), 3});
    for (int k = 3; k > 0; --k) hull.push_back({0, static_cast<double>(k)});
    const SpringMesh mesh = greedy_mesh(hull, 0.0);
    expect_valid_mesh(hull, mesh);
    EXPECT_EQ(mesh.springs.size(), 2 * hull.size() - 3);
    EXPECT_TRUE(same_springs(mesh.springs, naive_greedy_springs(hull, 0.0)));
}

TEST(Greedy, ConcaveShapesGetExternalSpringsAcrossTheirPockets)
{
    for (const auto& [name, hull] : paper_shapes()) {
        SCOPED_TRACE(name);
        const SpringMesh mesh = greedy_mesh(hull, 0.0);
        expect_valid_mesh(hull, mesh);
        EXPECT_TRUE(triangles_are_spring_faces(mesh));
        EXPECT_EQ(count_kind(mesh, SpringKind::internal), hull.size() - 3);
        const bool convex = name == "triangle" || name == "square" || name == "square-with-side-particles" ||
                            name == "circle-32";
        EXPECT_EQ(count_kind(mesh, SpringKind::external) == 0, convex);
    }
}

TEST(Greedy, HorseshoeClosesItsOpeningWithAnExternalSpring)
{
    const std::vector<Vec2> hull{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
    const SpringMesh mesh = greedy_mesh(hull, 0.0);
    expect_valid_mesh(hull, mesh);
    // The pocket (2,3)-(2,1)-(1,1)-(1,3) is a convex quadrilateral: its lid {3, 6} and one diagonal.
    EXPECT_EQ(count_kind(mesh, SpringKind::external), 2u);
    EXPECT_TRUE(has_spring(mesh, 3, 6));
}

TEST(Greedy, MinTriangleAngleNeverExceedsTheConstrainedDelaunay)
{
    for (const auto& [name, hull] : paper_shapes()) {
        const SpringMesh mesh = greedy_mesh(hull, 0.0);
        EXPECT_LE(mesh_min_triangle_angle_deg(mesh), cdt_min_angle_deg(hull) + 1e-9) << name;
    }
    std::mt19937 rng(7);
    for (int round = 0; round < 60; ++round) {
        const std::size_t n = 4 + static_cast<std::size_t>(round % 20);
        const auto hull =
            round % 3 == 0 ? random_star_polygon(rng, n) : random_simple_polygon(rng, n, round % 3 == 1);
        const SpringMesh mesh = greedy_mesh(hull, 0.0);
        ASSERT_TRUE(triangles_are_spring_faces(mesh)) << round;
        EXPECT_LE(mesh_min_triangle_angle_deg(mesh), cdt_min_angle_deg(hull) + 1e-9) << round;
    }
}

TEST(Greedy, MatchesTheNaiveReferenceOnSmallRandomPolygons)
{
    std::mt19937 rng(2012);
    for (int round = 0; round < 30; ++round) {
        const std::size_t n = 4 + static_cast<std::size_t>(round % 7);
        const auto hull =
            round % 3 == 0 ? random_star_polygon(rng, n) : random_simple_polygon(rng, n, round % 3 == 1);
        for (double stop : {0.0, 20.0}) {
            const SpringMesh mesh = greedy_mesh(hull, stop);
            const auto reference = naive_greedy_springs(hull, stop);
            EXPECT_TRUE(same_springs(mesh.springs, reference))
                << "round " << round << " stop " << stop << "\n greedy " << describe(mesh.springs)
                << "\n naive  " << describe(reference);
            expect_valid_mesh(hull, mesh);
        }
    }
}

TEST(Greedy, ValidOnLargerRandomPolygons)
{
    std::mt19937 rng(99);
    for (int round = 0; round < 4; ++round) {
        const std::size_t n = 20 + 6 * static_cast<std::size_t>(round);
        const auto hull =
            round % 2 == 0 ? random_star_polygon(rng, n) : random_simple_polygon(rng, n, round % 4 == 1);
        for (double stop : {0.0, 20.0}) expect_valid_mesh(hull, greedy_mesh(hull, stop));
    }
}

TEST(Greedy, StoppingEarlierGivesAPrefixOfTheSameSequence)
{
    std::mt19937 rng(5);
    const auto hull = random_simple_polygon(rng, 24, false);
    const SpringMesh all = greedy_mesh(hull, 0.0);
    for (double stop : {5.0, 15.0, 30.0}) {
        const SpringMesh part = greedy_mesh(hull, stop);
        ASSERT_LE(part.springs.size(), all.springs.size());
        EXPECT_TRUE(same_springs(
            part.springs,
            {all.springs.begin(), all.springs.begin() + static_cast<std::ptrdiff_t>(part.springs.size())}));
    }
}

TEST(Greedy, IsDeterministic)
{
    std::mt19937 rng(11);
    const auto hull = random_simple_polygon(rng, 60, true);
    const SpringMesh a = greedy_mesh(hull, 0.0);
    const SpringMesh b = greedy_mesh(hull, 0.0);
    EXPECT_TRUE(same_springs(a.springs, b.springs));
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    for (std::size_t k = 0; k < a.triangles.size(); ++k) {
        EXPECT_EQ(a.triangles[k].a, b.triangles[k].a);
        EXPECT_EQ(a.triangles[k].b, b.triangles[k].b);
        EXPECT_EQ(a.triangles[k].c, b.triangles[k].c);
    }
}

TEST(Greedy, RejectsTooFewParticlesAndBadStopAngles)
{
    const std::vector<Vec2> two{{0, 0}, {1, 0}};
    EXPECT_THROW(greedy_mesh(two, 0.0), meko::Error);
    const std::vector<Vec2> hull{{0, 0}, {1, 0}, {0, 1}};
    EXPECT_THROW(greedy_mesh(hull, -1.0), meko::Error);
    EXPECT_THROW(greedy_mesh(hull, std::nan("")), meko::Error);
    EXPECT_THROW(greedy_mesh(hull, 181.0), meko::Error);
}

} // namespace
} // namespace greedy_test
