#include "events/hull_proximity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/edge_contact.hpp"
#include "contact/orientation_filter.hpp"
#include "query/hull_tests.hpp"

namespace meko {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// Exact winding test of p against the closed loop point(0) .. point(count - 1): on the loop, or
// wound around a non-zero number of times (a sensor's own polygon; hulls use the queries' test).
template <class Point>
bool loop_contains(std::size_t count, Point&& point, Vec2 p)
{
    int winding = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const Vec2 a = point(k);
        const Vec2 b = point(k + 1 == count ? 0 : k + 1);
        if (predicates::point_on_segment(p, a, b)) return true;
        if (a.y <= p.y && b.y > p.y && predicates::orientation(a, b, p) > 0) ++winding;
        if (b.y <= p.y && a.y > p.y && predicates::orientation(a, b, p) < 0) --winding;
    }
    return winding != 0;
}

bool box_near(Vec2 a, Vec2 b, const Box& box, double reach)
{
    return std::max(a.x, b.x) >= box.min.x - reach && std::min(a.x, b.x) <= box.max.x + reach &&
           std::max(a.y, b.y) >= box.min.y - reach && std::min(a.y, b.y) <= box.max.y + reach;
}

// The nearest points of segments [a0, a1] and [b0, b1] that do not cross, into `out` when nearer
// than what it holds.
void nearer_of_segments(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, std::uint32_t ea, std::uint32_t eb,
                        Proximity& out)
{
    const auto take = [&](Vec2 pa, double sa, Vec2 pb, double sb) {
        const double d = length(pa - pb);
        if (d >= out.distance) return;
        out = {false, d, pa, pb, ea, eb, sa, sb};
    };
    const double sb0 = edge_contact::closest_parameter(a0, b0, b1);
    const double sb1 = edge_contact::closest_parameter(a1, b0, b1);
    const double sa0 = edge_contact::closest_parameter(b0, a0, a1);
    const double sa1 = edge_contact::closest_parameter(b1, a0, a1);
    take(a0, 0.0, b0 + (b1 - b0) * sb0, sb0);
    take(a1, 1.0, b0 + (b1 - b0) * sb1, sb1);
    take(a0 + (a1 - a0) * sa0, sa0, b0, 0.0);
    take(a0 + (a1 - a0) * sa1, sa1, b1, 1.0);
}

// Where crossing segments meet (in floating point; they share a point exactly).
Proximity crossing(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, std::uint32_t ea, std::uint32_t eb)
{
    const Vec2 d = a1 - a0;
    const Vec2 e = b1 - b0;
    const double denom = cross(d, e);
    const double s = denom != 0.0 ? std::clamp(cross(b0 - a0, e) / denom, 0.0, 1.0)
                                  : edge_contact::closest_parameter(b0, a0, a1);
    const Vec2 p = a0 + d * s;
    return {true, 0.0, p, p, ea, eb, s, edge_contact::closest_parameter(p, b0, b1)};
}

// Shapes given as edge lists (hull loops, or one segment): the nearest points within reach.
template <class EdgeA, class EdgeB>
Proximity nearest(std::size_t count_a, EdgeA&& edge_a, const Box& box_a, std::size_t count_b, EdgeB&& edge_b,
                  const Box& box_b, double reach)
{
    Proximity best;
    best.distance = infinity;
    for (std::uint32_t i = 0; i < count_a; ++i) {
        const auto [a0, a1] = edge_a(i);
        if (!box_near(a0, a1, box_b, reach)) continue;
        for (std::uint32_t j = 0; j < count_b; ++j) {
            const auto [b0, b1] = edge_b(j);
            if (!box_near(b0, b1, box_a, reach)) continue;
            const Box edge{{std::min(a0.x, a1.x), std::min(a0.y, a1.y)},
                           {std::max(a0.x, a1.x), std::max(a0.y, a1.y)}};
            if (!box_near(b0, b1, edge, reach)) continue;
            if (predicates::segments_touch(a0, a1, b0, b1)) return crossing(a0, a1, b0, b1, i, j);
            nearer_of_segments(a0, a1, b0, b1, i, j, best);
        }
    }
    if (best.distance > reach) best.distance = infinity;
    return best;
}

auto hull_edges(const HullView& hull)
{
    return [&hull](std::uint32_t k) {
        return std::pair{hull.at(k), hull.at(k + 1 == hull.loop.size() ? 0 : k + 1)};
    };
}

Proximity inside_at(Vec2 p)
{
    return {true, 0.0, p, p, 0, 0, 0.0, 0.0};
}

} // namespace

bool hull_contains(const HullView& hull, Vec2 p)
{
    return hull_contains(ParticlePositions{hull.x, hull.y}, hull.loop, p); // the queries' exact test
}

Proximity hull_near_hull(const HullView& a, const Box& box_a, const HullView& b, const Box& box_b,
                         double reach)
{
    Proximity near = nearest(a.loop.size(), hull_edges(a), box_a, b.loop.size(), hull_edges(b), box_b, reach);
    if (near.shared || a.loop.empty() || b.loop.empty()) return near;
    if (hull_contains(b, a.at(0))) return inside_at(a.at(0));
    if (hull_contains(a, b.at(0))) return inside_at(b.at(0));
    return near;
}

Proximity hull_near_segment(const HullView& a, const Box& box_a, Vec2 p, Vec2 q, double reach)
{
    const Box box_s{{std::min(p.x, q.x), std::min(p.y, q.y)}, {std::max(p.x, q.x), std::max(p.y, q.y)}};
    const auto segment = [p, q](std::uint32_t) { return std::pair{p, q}; };
    Proximity near = nearest(a.loop.size(), hull_edges(a), box_a, 1, segment, box_s, reach);
    if (near.shared || a.loop.empty()) return near;
    if (hull_contains(a, p)) return inside_at(p);
    return near;
}

bool hull_meets_polyline(const HullView& hull, const Box& hull_box, std::span<const Vec2> points, bool closed)
{
    if (hull.loop.empty() || points.empty()) return false;
    const std::size_t segments = points.size() - 1;
    const auto segment = [points](std::uint32_t k) { return std::pair{points[k], points[k + 1]}; };
    Box box{points[0], points[0]};
    for (const Vec2 p : points)
        box = {{std::min(box.min.x, p.x), std::min(box.min.y, p.y)},
               {std::max(box.max.x, p.x), std::max(box.max.y, p.y)}};
    if (nearest(hull.loop.size(), hull_edges(hull), hull_box, segments, segment, box, 0.0).shared)
        return true;
    if (hull_contains(hull, points[0])) return true;
    return closed && loop_contains(
                         segments, [points](std::size_t k) { return points[k]; }, hull.at(0));
}

} // namespace meko
