// Hull validation with CGAL's exact orientation predicates: a hull is accepted only when it is a
// simple polygon, so every mesh algorithm can rely on it. check_hull() collects the problems (up to
// a limit) and normalised_hull() throws the first, so the editor's red edges and the errors of
// `meko bake` come from the same tests.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <queue>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "meko/error.hpp"
#include "meko/meshgen/hull_check.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "polygon.hpp"

namespace meko::meshgen {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using EdgePair = std::pair<std::size_t, std::size_t>;

// Vertices closer than this fraction of the hull's bounding-box diagonal count as duplicates.
constexpr double duplicate_tolerance = 1e-9;
// A hull whose area is below this fraction of its squared diagonal has zero area.
constexpr double zero_area_tolerance = 1e-12;

// The problems found so far; the checks stop adding once `limit` are found.
struct Findings {
    std::size_t limit = 1;
    std::vector<HullProblem> problems;

    bool full() const { return problems.size() >= limit; }
    std::size_t room() const { return limit - problems.size(); }
    void add(HullProblem problem)
    {
        if (!full()) problems.push_back(std::move(problem));
    }
};

std::string vertex_field(std::size_t i)
{
    return "hull[" + std::to_string(i) + "]";
}

std::string short_number(double value)
{
    std::ostringstream text;
    text << std::setprecision(3) << value;
    return text.str();
}

void check_vertex_count(std::span<const Vec2> polygon, Findings& findings)
{
    if (polygon.size() < 3)
        findings.add({HullProblemKind::too_few_vertices,
                      {},
                      {},
                      "hull",
                      "needs at least 3 vertices, got " + std::to_string(polygon.size())});
    else if (polygon.size() > max_hull_vertices)
        findings.add({HullProblemKind::too_many_vertices,
                      {},
                      {},
                      "hull",
                      "has " + std::to_string(polygon.size()) + " vertices, more than " +
                          std::to_string(max_hull_vertices)});
}

void check_coordinates(std::span<const Vec2> polygon, Findings& findings)
{
    for (std::size_t i = 0; i < polygon.size() && !findings.full(); ++i) {
        const Vec2 p = polygon[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            findings.add(
                {HullProblemKind::not_finite, {i}, {}, vertex_field(i), "coordinate is not a finite number"});
    }
}

// Far from the origin a small hull keeps few significant digits of its shape: it is refused when
// its extent falls below min_relative_extent of its largest coordinate.
void check_precision(std::span<const Vec2> polygon, double diagonal, Findings& findings)
{
    double magnitude = 0.0;
    for (Vec2 p : polygon) magnitude = std::max({magnitude, std::abs(p.x), std::abs(p.y)});
    if (diagonal >= min_relative_extent * magnitude) return;
    findings.add({HullProblemKind::imprecise,
                  {},
                  {},
                  "hull",
                  "extent " + short_number(diagonal) + " is too small for coordinates of magnitude " +
                      short_number(magnitude) + " (less than " + short_number(min_relative_extent) +
                      " of it): too few significant digits describe the shape; move it nearer the origin"});
}

// Squared lengths and areas must stay inside the double range: coordinates up to
// max_hull_coordinate and an extent of at least min_hull_extent.
void check_scale(std::span<const Vec2> polygon, double diagonal, Findings& findings)
{
    for (std::size_t i = 0; i < polygon.size() && !findings.full(); ++i) {
        const Vec2 p = polygon[i];
        if (std::abs(p.x) > max_hull_coordinate || std::abs(p.y) > max_hull_coordinate)
            findings.add({HullProblemKind::out_of_range,
                          {i},
                          {},
                          vertex_field(i),
                          "coordinate beyond " + short_number(max_hull_coordinate) +
                              " in magnitude: squared lengths would leave the double range"});
    }
    if (diagonal < min_hull_extent)
        findings.add({HullProblemKind::too_small,
                      {},
                      {},
                      "hull",
                      "extent " + short_number(diagonal) + " is below " + short_number(min_hull_extent) +
                          ": areas and masses would leave the double range; scale the hull up"});
}

double bounding_diagonal(std::span<const Vec2> polygon)
{
    Vec2 lo = polygon[0];
    Vec2 hi = polygon[0];
    for (Vec2 p : polygon) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    return length(hi - lo);
}

// Two (nearly) equal vertices i < j: joined by an edge, that edge has zero length.
HullProblem duplicate(std::span<const Vec2> polygon, std::size_t i, std::size_t j)
{
    const std::size_t n = polygon.size();
    const char* what = polygon[i] == polygon[j] ? "repeats " : "nearly duplicates ";
    HullProblem problem{
        HullProblemKind::duplicate_vertex, {i, j}, {}, vertex_field(j), what + vertex_field(i)};
    if (j == i + 1 || (i == 0 && j == n - 1)) {
        problem.kind = HullProblemKind::zero_length_edge;
        problem.edges = {j == i + 1 ? i : j};
    }
    return problem;
}

// Sweeps vertices sorted by x so that the check is O(n log n) for well-spread hulls.
void check_duplicates(std::span<const Vec2> polygon, double diagonal, Findings& findings)
{
    const double tolerance = duplicate_tolerance * diagonal;
    std::vector<std::size_t> order(polygon.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return polygon[a].x < polygon[b].x || (polygon[a].x == polygon[b].x && a < b);
    });
    for (std::size_t k = 0; k < order.size() && !findings.full(); ++k) {
        for (std::size_t m = k + 1; m < order.size() && !findings.full(); ++m) {
            const Vec2 a = polygon[order[k]];
            const Vec2 b = polygon[order[m]];
            if (b.x - a.x > tolerance) break;
            if (length(b - a) > tolerance) continue;
            findings.add(duplicate(polygon, std::min(order[k], order[m]), std::max(order[k], order[m])));
        }
    }
}

void check_area(double area, double diagonal, Findings& findings)
{
    if (std::abs(area) <= zero_area_tolerance * diagonal * diagonal)
        findings.add({HullProblemKind::zero_area, {}, {}, "hull", "has zero area"});
}

Point point(Vec2 p)
{
    return {p.x, p.y};
}

// Edges k and k+1 share a vertex; they touch elsewhere only when they fold back on a line.
bool adjacent_edges_overlap(Vec2 a, Vec2 b, Vec2 c)
{
    return CGAL::orientation(point(a), point(b), point(c)) == CGAL::COLLINEAR && dot(a - b, c - b) > 0.0;
}

void check_overlaps(std::span<const Vec2> polygon, Findings& findings)
{
    const std::size_t n = polygon.size();
    for (std::size_t k = 0; k < n && !findings.full(); ++k) {
        const std::size_t next = (k + 1) % n;
        if (!adjacent_edges_overlap(polygon[k], polygon[next], polygon[(k + 2) % n])) continue;
        findings.add({HullProblemKind::overlapping_edges,
                      {next},
                      {std::min(k, next), std::max(k, next)},
                      "hull",
                      "edges " + std::to_string(k) + " and " + std::to_string(next) + " overlap"});
    }
}

bool boxes_overlap(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    return std::max(a.x, b.x) >= std::min(c.x, d.x) && std::max(c.x, d.x) >= std::min(a.x, b.x) &&
           std::max(a.y, b.y) >= std::min(c.y, d.y) && std::max(c.y, d.y) >= std::min(a.y, b.y);
}

// Crossing when each edge's end points lie strictly on both sides of the other edge.
HullProblemKind contact_kind(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    const auto o1 = CGAL::orientation(point(a), point(b), point(c));
    const auto o2 = CGAL::orientation(point(a), point(b), point(d));
    const auto o3 = CGAL::orientation(point(c), point(d), point(a));
    const auto o4 = CGAL::orientation(point(c), point(d), point(b));
    const bool proper =
        o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR;
    return proper ? HullProblemKind::crossing_edges : HullProblemKind::touching_edges;
}

// The first `room` pairs by (k, m) of non-adjacent edges k < m that cross or touch, ascending.
// Edges are swept by their smallest x, so each is tested only against the edges whose x range
// overlaps its own: O(n log n) for well-spread hulls. A pair after the `room` first found so far
// is not tested. Zero-length edges are left out: the duplicate check reports them, and their
// neighbours meet whatever they touch.
std::vector<EdgePair> meeting_edges(std::span<const Vec2> polygon, std::size_t room)
{
    const std::size_t n = polygon.size();
    auto at = [&](std::size_t i) { return polygon[i % n]; };
    const auto lo_x = [&](std::size_t k) { return std::min(at(k).x, at(k + 1).x); };
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lo_x(a) < lo_x(b); });
    std::priority_queue<EdgePair> first; // the largest of the first pairs on top
    for (std::size_t u = 0; u < n; ++u) {
        const std::size_t e = order[u];
        const double hi_x = std::max(at(e).x, at(e + 1).x);
        for (std::size_t w = u + 1; w < n && lo_x(order[w]) <= hi_x; ++w) {
            const std::size_t k = std::min(e, order[w]);
            const std::size_t m = std::max(e, order[w]);
            if (m == k + 1 || (k == 0 && m == n - 1)) continue; // adjacent
            const Vec2 a = at(k), b = at(k + 1), c = at(m), d = at(m + 1);
            if (a == b || c == d || !boxes_overlap(a, b, c, d)) continue;
            if (first.size() == room && EdgePair{k, m} > first.top()) continue;
            if (!CGAL::do_intersect(Kernel::Segment_2(point(a), point(b)),
                                    Kernel::Segment_2(point(c), point(d))))
                continue;
            first.push({k, m});
            if (first.size() > room) first.pop();
        }
    }
    std::vector<EdgePair> pairs;
    for (; !first.empty(); first.pop()) pairs.push_back(first.top());
    std::reverse(pairs.begin(), pairs.end());
    return pairs;
}

void check_crossings(std::span<const Vec2> polygon, Findings& findings)
{
    if (findings.full()) return;
    const std::size_t n = polygon.size();
    for (const auto& [k, m] : meeting_edges(polygon, findings.room())) {
        const HullProblemKind kind =
            contact_kind(polygon[k], polygon[(k + 1) % n], polygon[m], polygon[(m + 1) % n]);
        const char* verb = kind == HullProblemKind::crossing_edges ? " cross" : " touch";
        findings.add(
            {kind, {}, {k, m}, "hull", "edges " + std::to_string(k) + " and " + std::to_string(m) + verb});
    }
}

// Distance from p to the segment [a, b], computed relative to a.
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b)
{
    const Vec2 ab = b - a;
    const Vec2 ap = p - a;
    const double t = std::clamp(dot(ap, ab) / dot(ab, ab), 0.0, 1.0);
    return length(ap - ab * t);
}

HullProblem near_touch(std::size_t vertex, std::size_t edge, std::size_t n, double distance)
{
    return {HullProblemKind::near_touch,
            {vertex},
            {edge},
            vertex_field(vertex),
            "nearly touches edge " + std::to_string(edge) + " (" + vertex_field(edge) + " to " +
                vertex_field((edge + 1) % n) + "): " + short_number(distance) + " from it, less than " +
                short_number(duplicate_tolerance) + " of the hull's bounding-box diagonal"};
}

// A vertex within the duplicate tolerance of an edge it is not an end of: the polygon touches
// itself within rounding. The exact tests above miss it (the vertex is a hair off the edge), and
// CGAL's triangulation and refinement break on it: refinement runs without end or trips on a
// collinear face, since the gap would need triangles as thin as the rounding. Vertices are swept
// by x against each edge's box widened by the tolerance; zero-length edges have no direction to
// measure from (the duplicate check reports them).
void check_near_touches(std::span<const Vec2> polygon, double diagonal, Findings& findings)
{
    const double tolerance = duplicate_tolerance * diagonal;
    const std::size_t n = polygon.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return polygon[a].x < polygon[b].x; });
    for (std::size_t k = 0; k < n && !findings.full(); ++k) {
        const Vec2 a = polygon[k];
        const Vec2 b = polygon[(k + 1) % n];
        if (a == b) continue;
        const double lo_x = std::min(a.x, b.x) - tolerance;
        const double hi_x = std::max(a.x, b.x) + tolerance;
        const double lo_y = std::min(a.y, b.y) - tolerance;
        const double hi_y = std::max(a.y, b.y) + tolerance;
        auto it = std::lower_bound(order.begin(), order.end(), lo_x,
                                   [&](std::size_t v, double x) { return polygon[v].x < x; });
        for (; it != order.end() && polygon[*it].x <= hi_x && !findings.full(); ++it) {
            const std::size_t v = *it;
            if (v == k || v == (k + 1) % n) continue;
            const Vec2 p = polygon[v];
            if (p.y < lo_y || p.y > hi_y) continue;
            const double d = distance_to_segment(p, a, b);
            if (d <= tolerance) findings.add(near_touch(v, k, n, d));
        }
    }
}

// The checks that make the later ones meaningful: after a problem here nothing else is checked.
bool check_usable(std::span<const Vec2> polygon, double& diagonal, Findings& findings)
{
    check_vertex_count(polygon, findings);
    if (!findings.problems.empty()) return false;
    check_coordinates(polygon, findings);
    if (!findings.problems.empty()) return false;
    diagonal = bounding_diagonal(polygon);
    check_scale(polygon, diagonal, findings);
    return findings.problems.empty();
}

} // namespace

HullReport check_hull(std::span<const Vec2> polygon, std::size_t max_problems)
{
    Findings findings{std::max<std::size_t>(max_problems, 1), {}};
    HullReport report;
    double diagonal = 0.0;
    if (check_usable(polygon, diagonal, findings)) {
        const double area = signed_area(polygon);
        report.clockwise = area < 0.0;
        check_precision(polygon, diagonal, findings);
        check_duplicates(polygon, diagonal, findings);
        check_area(area, diagonal, findings);
        check_overlaps(polygon, findings);
        check_crossings(polygon, findings);
        check_near_touches(polygon, diagonal, findings);
    }
    report.problems = std::move(findings.problems);
    return report;
}

std::vector<Vec2> normalised_hull(std::span<const Vec2> polygon, std::string_view source)
{
    // Only the first problem is thrown, so the checks stop there.
    const HullReport report = check_hull(polygon, 1);
    if (!report.valid()) {
        const HullProblem& first = report.problems.front();
        throw Error(std::string(source), first.field, first.message);
    }
    std::vector<Vec2> ccw(polygon.begin(), polygon.end());
    // Reversal keeps vertex 0 first: v0, v(n-1), ..., v1.
    if (report.clockwise) std::reverse(ccw.begin() + 1, ccw.end());
    return ccw;
}

} // namespace meko::meshgen
