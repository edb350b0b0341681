// Hull validation with CGAL's exact orientation predicates: a hull is accepted only when it is a
// simple polygon, so every mesh algorithm can rely on it.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "polygon.hpp"

namespace meko::meshgen {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

// Vertices closer than this fraction of the hull's bounding-box diagonal count as duplicates.
constexpr double duplicate_tolerance = 1e-9;
// A hull whose area is below this fraction of its squared diagonal has zero area.
constexpr double zero_area_tolerance = 1e-12;

std::string vertex_field(std::size_t i)
{
    return "hull[" + std::to_string(i) + "]";
}

void check_coordinates(std::span<const Vec2> polygon, std::string_view source)
{
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 p = polygon[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            throw Error(std::string(source), vertex_field(i), "coordinate is not a finite number");
    }
}

std::string short_number(double value)
{
    std::ostringstream text;
    text << std::setprecision(3) << value;
    return text.str();
}

// Far from the origin a small hull keeps few significant digits of its shape: it is refused when
// its extent falls below min_relative_extent of its largest coordinate.
void check_precision(std::span<const Vec2> polygon, double diagonal, std::string_view source)
{
    double magnitude = 0.0;
    for (Vec2 p : polygon) magnitude = std::max({magnitude, std::abs(p.x), std::abs(p.y)});
    if (diagonal >= min_relative_extent * magnitude) return;
    throw Error(std::string(source), "hull",
                "extent " + short_number(diagonal) + " is too small for coordinates of magnitude " +
                    short_number(magnitude) + " (less than " + short_number(min_relative_extent) +
                    " of it): too few significant digits describe the shape; move it nearer the origin");
}

// Squared lengths and areas must stay inside the double range: coordinates up to
// max_hull_coordinate and an extent of at least min_hull_extent.
void check_scale(std::span<const Vec2> polygon, double diagonal, std::string_view source)
{
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 p = polygon[i];
        if (std::abs(p.x) > max_hull_coordinate || std::abs(p.y) > max_hull_coordinate)
            throw Error(std::string(source), vertex_field(i),
                        "coordinate beyond " + short_number(max_hull_coordinate) +
                            " in magnitude: squared lengths would leave the double range");
    }
    if (diagonal < min_hull_extent)
        throw Error(std::string(source), "hull",
                    "extent " + short_number(diagonal) + " is below " + short_number(min_hull_extent) +
                        ": areas and masses would leave the double range; scale the hull up");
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

// Sweeps vertices sorted by x so that the check is O(n log n) for well-spread hulls.
void check_duplicates(std::span<const Vec2> polygon, double diagonal, std::string_view source)
{
    const double tolerance = duplicate_tolerance * diagonal;
    std::vector<std::size_t> order(polygon.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return polygon[a].x < polygon[b].x || (polygon[a].x == polygon[b].x && a < b);
    });
    for (std::size_t k = 0; k < order.size(); ++k) {
        for (std::size_t m = k + 1; m < order.size(); ++m) {
            const Vec2 a = polygon[order[k]];
            const Vec2 b = polygon[order[m]];
            if (b.x - a.x > tolerance) break;
            if (length(b - a) > tolerance) continue;
            const std::size_t first = std::min(order[k], order[m]);
            const std::size_t second = std::max(order[k], order[m]);
            const char* what = a == b ? "repeats " : "nearly duplicates ";
            throw Error(std::string(source), vertex_field(second), what + vertex_field(first));
        }
    }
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

bool boxes_overlap(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    return std::max(a.x, b.x) >= std::min(c.x, d.x) && std::max(c.x, d.x) >= std::min(a.x, b.x) &&
           std::max(a.y, b.y) >= std::min(c.y, d.y) && std::max(c.y, d.y) >= std::min(a.y, b.y);
}

// "cross" when each edge's end points lie strictly on both sides of the other edge.
const char* contact_kind(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    const auto o1 = CGAL::orientation(point(a), point(b), point(c));
    const auto o2 = CGAL::orientation(point(a), point(b), point(d));
    const auto o3 = CGAL::orientation(point(c), point(d), point(a));
    const auto o4 = CGAL::orientation(point(c), point(d), point(b));
    const bool proper =
        o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR;
    return proper ? "cross" : "touch";
}

// Edges k < m, not adjacent, that cross or touch. Edges are swept by their smallest x, so each is
// tested only against the edges whose x range overlaps its own: O(n log n) for well-spread hulls.
// Of the offending pairs the first by (k, m) is reported, the one a test of every pair in order
// would find.
void check_simple(std::span<const Vec2> polygon, std::string_view source)
{
    const std::size_t n = polygon.size();
    auto at = [&](std::size_t i) { return polygon[i % n]; };
    for (std::size_t k = 0; k < n; ++k) {
        if (adjacent_edges_overlap(at(k), at(k + 1), at(k + 2)))
            throw Error(std::string(source), "hull",
                        "edges " + std::to_string(k) + " and " + std::to_string((k + 1) % n) + " overlap");
    }
    const auto lo_x = [&](std::size_t k) { return std::min(at(k).x, at(k + 1).x); };
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lo_x(a) < lo_x(b); });
    std::pair<std::size_t, std::size_t> first{n, n};
    for (std::size_t u = 0; u < n; ++u) {
        const std::size_t e = order[u];
        const double hi_x = std::max(at(e).x, at(e + 1).x);
        for (std::size_t w = u + 1; w < n && lo_x(order[w]) <= hi_x; ++w) {
            const std::size_t k = std::min(e, order[w]);
            const std::size_t m = std::max(e, order[w]);
            if (m == k + 1 || (k == 0 && m == n - 1)) continue; // adjacent
            const Vec2 a = at(k), b = at(k + 1), c = at(m), d = at(m + 1);
            if (!boxes_overlap(a, b, c, d) || std::pair{k, m} > first) continue;
            if (CGAL::do_intersect(Kernel::Segment_2(point(a), point(b)),
                                   Kernel::Segment_2(point(c), point(d))))
                first = {k, m};
        }
    }
    if (first.first == n) return;
    const auto [k, m] = first;
    throw Error(std::string(source), "hull",
                "edges " + std::to_string(k) + " and " + std::to_string(m) + " " +
                    contact_kind(at(k), at(k + 1), at(m), at(m + 1)));
}

// Distance from p to the segment [a, b], computed relative to a.
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b)
{
    const Vec2 ab = b - a;
    const Vec2 ap = p - a;
    const double t = std::clamp(dot(ap, ab) / dot(ab, ab), 0.0, 1.0);
    return length(ap - ab * t);
}

// A vertex within the duplicate tolerance of an edge it is not an end of: the polygon touches
// itself within rounding. The exact tests above miss it (the vertex is a hair off the edge), and
// CGAL's triangulation and refinement break on it: refinement runs without end or trips on a
// collinear face, since the gap would need triangles as thin as the rounding. Vertices are swept
// by x against each edge's box widened by the tolerance.
void check_near_touches(std::span<const Vec2> polygon, double diagonal, std::string_view source)
{
    const double tolerance = duplicate_tolerance * diagonal;
    const std::size_t n = polygon.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return polygon[a].x < polygon[b].x; });
    for (std::size_t k = 0; k < n; ++k) {
        const Vec2 a = polygon[k];
        const Vec2 b = polygon[(k + 1) % n];
        const double lo_x = std::min(a.x, b.x) - tolerance;
        const double hi_x = std::max(a.x, b.x) + tolerance;
        const double lo_y = std::min(a.y, b.y) - tolerance;
        const double hi_y = std::max(a.y, b.y) + tolerance;
        auto it = std::lower_bound(order.begin(), order.end(), lo_x,
                                   [&](std::size_t v, double x) { return polygon[v].x < x; });
        for (; it != order.end() && polygon[*it].x <= hi_x; ++it) {
            const std::size_t v = *it;
            if (v == k || v == (k + 1) % n) continue;
            const Vec2 p = polygon[v];
            if (p.y < lo_y || p.y > hi_y) continue;
            const double d = distance_to_segment(p, a, b);
            if (d > tolerance) continue;
            throw Error(std::string(source), vertex_field(v),
                        "nearly touches edge " + std::to_string(k) + " (" + vertex_field(k) + " to " +
                            vertex_field((k + 1) % n) + "): " + short_number(d) + " from it, less than " +
                            short_number(duplicate_tolerance) + " of the hull's bounding-box diagonal");
        }
    }
}

} // namespace

std::vector<Vec2> normalised_hull(std::span<const Vec2> polygon, std::string_view source)
{
    if (polygon.size() < 3)
        throw Error(std::string(source), "hull",
                    "needs at least 3 vertices, got " + std::to_string(polygon.size()));
    if (polygon.size() > max_hull_vertices)
        throw Error(std::string(source), "hull",
                    "has " + std::to_string(polygon.size()) + " vertices, more than " +
                        std::to_string(max_hull_vertices));
    check_coordinates(polygon, source);
    const double diagonal = bounding_diagonal(polygon);
    check_scale(polygon, diagonal, source);
    check_precision(polygon, diagonal, source);
    check_duplicates(polygon, diagonal, source);
    const double area = signed_area(polygon);
    if (std::abs(area) <= zero_area_tolerance * diagonal * diagonal)
        throw Error(std::string(source), "hull", "has zero area");
    check_simple(polygon, source);
    check_near_touches(polygon, diagonal, source);
    std::vector<Vec2> ccw(polygon.begin(), polygon.end());
    // Reversal keeps vertex 0 first: v0, v(n-1), ..., v1.
    if (area < 0.0) std::reverse(ccw.begin() + 1, ccw.end());
    return ccw;
}

} // namespace meko::meshgen
