// check_hull() against hand-made polygons and against an independent oracle: every pair of edges
// and every vertex tested by brute force with exact integer arithmetic, on random polygons with
// small integer coordinates (so crossings, touches, collinear folds and repeats are common, and a
// vertex off an edge is at least 1/30 from it, far outside the near-touch tolerance).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "meko/error.hpp"
#include "meko/meshgen/hull_check.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

using Kind = HullProblemKind;
using Indices = std::vector<std::size_t>;
// A problem without its words: kind, vertices, edges.
using Finding = std::tuple<Kind, Indices, Indices>;

std::set<Finding> findings(const HullReport& report)
{
    std::set<Finding> out;
    for (const HullProblem& p : report.problems) out.insert({p.kind, p.vertices, p.edges});
    return out;
}

// --- the oracle: exact integer geometry, every pair -------------------------------------------

struct IntPoint {
    std::int64_t x = 0;
    std::int64_t y = 0;
    bool operator==(const IntPoint&) const = default;
};

int orientation(IntPoint a, IntPoint b, IntPoint c)
{
    const std::int64_t d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    return (d > 0) - (d < 0);
}

std::int64_t dot(IntPoint a, IntPoint b, IntPoint c) // (a - b) . (c - b)
{
    return (a.x - b.x) * (c.x - b.x) + (a.y - b.y) * (c.y - b.y);
}

// p on the closed segment [a, b].
bool on_segment(IntPoint p, IntPoint a, IntPoint b)
{
    return orientation(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
           std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

bool segments_meet(IntPoint a, IntPoint b, IntPoint c, IntPoint d)
{
    const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
    const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return on_segment(c, a, b) || on_segment(d, a, b) || on_segment(a, c, d) || on_segment(b, c, d);
}

bool segments_cross(IntPoint a, IntPoint b, IntPoint c, IntPoint d)
{
    return orientation(a, b, c) * orientation(a, b, d) < 0 && orientation(c, d, a) * orientation(c, d, b) < 0;
}

// Every problem of an integer polygon, found pair by pair.
std::set<Finding> oracle(const std::vector<IntPoint>& p)
{
    const std::size_t n = p.size();
    auto at = [&](std::size_t i) { return p[i % n]; };
    std::set<Finding> out;
    if (std::all_of(p.begin(), p.end(), [&](IntPoint q) { return q == p[0]; }))
        return {{Kind::too_small, {}, {}}}; // no extent: nothing else can be measured
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            if (!(p[i] == p[j])) continue;
            if (j == i + 1)
                out.insert({Kind::zero_length_edge, {i, j}, {i}});
            else if (i == 0 && j == n - 1)
                out.insert({Kind::zero_length_edge, {i, j}, {j}});
            else
                out.insert({Kind::duplicate_vertex, {i, j}, {}});
        }
    std::int64_t twice_area = 0;
    for (std::size_t k = 0; k < n; ++k) twice_area += at(k).x * at(k + 1).y - at(k + 1).x * at(k).y;
    if (twice_area == 0) out.insert({Kind::zero_area, {}, {}});
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t next = (k + 1) % n;
        if (orientation(at(k), at(k + 1), at(k + 2)) == 0 && dot(at(k), at(k + 1), at(k + 2)) > 0)
            out.insert({Kind::overlapping_edges, {next}, {std::min(k, next), std::max(k, next)}});
    }
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t m = k + 2; m < n; ++m) {
            if (k == 0 && m == n - 1) continue; // adjacent
            const IntPoint a = at(k), b = at(k + 1), c = at(m), d = at(m + 1);
            if (a == b || c == d || !segments_meet(a, b, c, d)) continue;
            out.insert(
                {segments_cross(a, b, c, d) ? Kind::crossing_edges : Kind::touching_edges, {}, {k, m}});
        }
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t v = 0; v < n; ++v) {
            if (v == k || v == (k + 1) % n || at(k) == at(k + 1)) continue;
            if (on_segment(p[v], at(k), at(k + 1))) out.insert({Kind::near_touch, {v}, {k}});
        }
    return out;
}

std::vector<IntPoint> random_polygon(std::mt19937& rng)
{
    std::uniform_int_distribution<int> size(3, 12);
    std::uniform_int_distribution<std::int64_t> coordinate(0, 7);
    std::vector<IntPoint> polygon(static_cast<std::size_t>(size(rng)));
    for (IntPoint& q : polygon) q = {coordinate(rng), coordinate(rng)};
    return polygon;
}

std::vector<Vec2> as_doubles(const std::vector<IntPoint>& polygon)
{
    std::vector<Vec2> out;
    for (IntPoint q : polygon) out.push_back({static_cast<double>(q.x), static_cast<double>(q.y)});
    return out;
}

std::string thrown(const std::vector<Vec2>& polygon)
{
    try {
        (void)normalised_hull(polygon, "p");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// --- tests -------------------------------------------------------------------------------------

TEST(HullCheck, CrossingEdgesAreReportedWithBothEdges)
{
    // Bow tie: edge 0 (v0-v1) crosses edge 2 (v2-v3), and nothing else is wrong.
    const HullReport report = check_hull(std::vector<Vec2>{{0, 0}, {2, 2}, {2, 0}, {0, 3}});
    ASSERT_EQ(report.problems.size(), 1u);
    const HullProblem& crossing = report.problems[0];
    EXPECT_EQ(crossing.kind, Kind::crossing_edges);
    EXPECT_EQ(crossing.edges, (Indices{0, 2}));
    EXPECT_TRUE(crossing.vertices.empty());
    EXPECT_EQ(crossing.message, "edges 0 and 2 cross");
}

TEST(HullCheck, AVertexNearlyOnAnEdgeIsReportedWithThatEdge)
{
    // A notch whose tip comes down to 1e-11 above edge 0: no exact test sees it touch.
    const std::vector<Vec2> notch{{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 1e-11}, {4, 10}, {0, 10}};
    const HullReport report = check_hull(notch);
    EXPECT_EQ(findings(report), (std::set<Finding>{{Kind::near_touch, {4}, {0}}}));
    EXPECT_EQ(report.problems[0].field, "hull[4]");
    // Touching exactly, it is also a touch of edge 0 by the tip's two edges.
    std::vector<Vec2> touching = notch;
    touching[4].y = 0.0;
    EXPECT_EQ(findings(check_hull(touching)), (std::set<Finding>{{Kind::touching_edges, {}, {0, 3}},
                                                                 {Kind::touching_edges, {}, {0, 4}},
                                                                 {Kind::near_touch, {4}, {0}}}));
}

TEST(HullCheck, ValidPolygonsHaveNoProblems)
{
    for (const HullSource& hull : test::sample_hulls()) {
        SCOPED_TRACE(hull.name);
        EXPECT_TRUE(check_hull(hull.hull).valid());
    }
    const std::vector<Vec2> counter_clockwise{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const std::vector<Vec2> clockwise{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    EXPECT_FALSE(check_hull(counter_clockwise).clockwise);
    const HullReport report = check_hull(clockwise);
    EXPECT_TRUE(report.valid()); // normalised_hull() turns it round
    EXPECT_TRUE(report.clockwise);
}

TEST(HullCheck, UnusableCoordinatesStopTheChecks)
{
    const HullReport few = check_hull(std::vector<Vec2>{{0, 0}, {1, 0}});
    EXPECT_EQ(findings(few), (std::set<Finding>{{Kind::too_few_vertices, {}, {}}}));
    // Both non-finite vertices are named, and the crossing the rest would make is not looked for.
    const std::vector<Vec2> broken{{0, 0}, {NAN, 0}, {2, 0}, {0, INFINITY}, {1, 1}};
    EXPECT_EQ(findings(check_hull(broken)),
              (std::set<Finding>{{Kind::not_finite, {1}, {}}, {Kind::not_finite, {3}, {}}}));
    const std::vector<Vec2> huge{{0, 0}, {1e101, 0}, {0, 1}};
    EXPECT_EQ(findings(check_hull(huge)), (std::set<Finding>{{Kind::out_of_range, {1}, {}}}));
}

TEST(HullCheck, AgreesWithBruteForceExactTestsOnRandomIntegerPolygons)
{
    std::mt19937 rng(2024);
    int invalid = 0;
    for (int round = 0; round < 3000; ++round) {
        const std::vector<IntPoint> polygon = random_polygon(rng);
        const HullReport report = check_hull(as_doubles(polygon));
        ASSERT_EQ(findings(report), oracle(polygon)) << "round " << round;
        if (!report.valid()) ++invalid;
    }
    EXPECT_GT(invalid, 1000); // the oracle was exercised, not only on valid polygons
}

TEST(HullCheck, NormalisedHullThrowsTheFirstProblem)
{
    std::mt19937 rng(7);
    for (int round = 0; round < 500; ++round) {
        const std::vector<Vec2> polygon = as_doubles(random_polygon(rng));
        const HullReport report = check_hull(polygon);
        if (report.valid()) {
            EXPECT_EQ(thrown(polygon), "");
            continue;
        }
        const HullProblem& first = report.problems.front();
        EXPECT_EQ(thrown(polygon), Error("p", first.field, first.message).what()) << "round " << round;
    }
}

TEST(HullCheck, ReportsAtMostTheLimitTheFirstOnes)
{
    // A zigzag whose long edges cross each other many times.
    std::vector<Vec2> zigzag;
    for (int k = 0; k < 40; ++k) zigzag.push_back({static_cast<double>(k), k % 2 == 0 ? 0.0 : 10.0 + k});
    zigzag.push_back({20, -5});
    const HullReport all = check_hull(zigzag);
    ASSERT_GT(all.problems.size(), 10u);
    const HullReport first = check_hull(zigzag, 10);
    ASSERT_EQ(first.problems.size(), 10u);
    for (std::size_t k = 0; k < 10; ++k) {
        EXPECT_EQ(first.problems[k].kind, all.problems[k].kind) << k;
        EXPECT_EQ(first.problems[k].edges, all.problems[k].edges) << k;
    }
    EXPECT_EQ(check_hull(zigzag, 0).problems.size(), 1u);
}

} // namespace
} // namespace meko::meshgen
