#include "query/hull_tests.hpp"

#include <algorithm>
#include <cmath>

#include "contact/orientation_filter.hpp"
#include "query/crossing_order.hpp"

namespace meko {
namespace {

// The winding number's step for edge a -> b around p (Sunday's crossing rule on the horizontal line
// through p, half-open in y): +1 for an upward edge with p on its left, -1 for a downward one with
// p on its right. Only comparisons and the exact orientation: exact.
int winding_step(Vec2 a, Vec2 b, Vec2 p)
{
    if (a.y <= p.y) {
        if (b.y > p.y && predicates::orientation(a, b, p) > 0) return 1;
    } else if (b.y <= p.y && predicates::orientation(a, b, p) < 0) {
        return -1;
    }
    return 0;
}

// Where p is along a -> b (0 at a, 1 at b), for p on that line.
double along(Vec2 a, Vec2 b, Vec2 p)
{
    const Vec2 d = b - a;
    const double dd = dot(d, d);
    return dd > 0.0 ? dot(p - a, d) / dd : 0.0;
}

Vec2 unit(Vec2 v)
{
    const double l = length(v);
    return l > 0.0 ? v / l : Vec2{};
}

// Of two points on the line from -> to, the one met first going from `from` toward `to` (exactly:
// collinear points are ordered along an axis the line is not perpendicular to).
Vec2 first_along(Vec2 from, Vec2 to, Vec2 a, Vec2 b)
{
    const Vec2 d = to - from;
    if (std::abs(d.x) >= std::abs(d.y)) return (d.x > 0.0) == (a.x < b.x) ? a : b;
    return (d.y > 0.0) == (a.y < b.y) ? a : b;
}

// Weights of p on a degenerate triangle (its corners on one line), on the first side holding p.
TriangleWeights flat_weights(Vec2 a, Vec2 b, Vec2 c, Vec2 p)
{
    const Vec2 corner[3] = {a, b, c};
    TriangleWeights out;
    for (int k = 0; k < 3; ++k) {
        const Vec2 u = corner[k], v = corner[(k + 1) % 3];
        if (!predicates::point_on_segment(p, u, v)) continue;
        const double s = along(u, v, p);
        out.inside = true;
        out.w[k] = 1.0 - s;
        out.w[(k + 1) % 3] = s;
        return out;
    }
    return out;
}

// A crossing whose denominator rounds to zero (the segment almost along the ray): between the
// segment's ends as their distances from the ray's line weigh, the order left to exact comparison.
SegmentTouch nearly_parallel_crossing(Vec2 from, Vec2 to, Vec2 a, Vec2 b, Vec2 normal)
{
    const Vec2 d = to - from;
    const double da = cross(d, a - from), db = cross(d, b - from);
    const double s = (da > 0.0) != (db > 0.0) && da != db ? da / (da - db) : 0.5;
    const double t = along(from, to, a + (b - a) * std::clamp(s, 0.0, 1.0));
    return {std::clamp(t, 0.0, 1.0), normal, false, {}, a, b, 1.0};
}

} // namespace

bool hull_contains(ParticlePositions at, std::span<const std::uint32_t> hull, Vec2 p)
{
    int winding = 0;
    for (std::size_t k = 0; k < hull.size(); ++k) {
        const Vec2 a = at[hull[k]];
        const Vec2 b = at[hull[k + 1 < hull.size() ? k + 1 : 0]];
        if (predicates::point_on_segment(p, a, b)) return true;
        winding += winding_step(a, b, p);
    }
    return winding != 0;
}

// Separating axes: the box's two and the segment's normal (the box's corners all strictly on one
// side of the segment's line).
bool segment_touches_box(Vec2 a, Vec2 b, const Box& box)
{
    if (std::max(a.x, b.x) < box.min.x || std::min(a.x, b.x) > box.max.x || std::max(a.y, b.y) < box.min.y ||
        std::min(a.y, b.y) > box.max.y)
        return false;
    if (a == b) return true;
    const Vec2 corners[4] = {box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}};
    bool left = false, right = false;
    for (const Vec2 c : corners) {
        const int side = predicates::orientation(a, b, c);
        left = left || side >= 0;
        right = right || side <= 0;
    }
    return left && right;
}

// When no edge meets the box, the winding number is the same all over it: one corner tells.
bool hull_touches_box(ParticlePositions at, std::span<const std::uint32_t> hull, const Box& box)
{
    for (std::size_t k = 0; k < hull.size(); ++k) {
        if (segment_touches_box(at[hull[k]], at[hull[k + 1 < hull.size() ? k + 1 : 0]], box)) return true;
    }
    return hull_contains(at, hull, box.min);
}

TriangleWeights triangle_weights(Vec2 a, Vec2 b, Vec2 c, Vec2 p)
{
    TriangleWeights out;
    if (p.x < std::min({a.x, b.x, c.x}) || p.x > std::max({a.x, b.x, c.x}) ||
        p.y < std::min({a.y, b.y, c.y}) || p.y > std::max({a.y, b.y, c.y}))
        return out;
    const int turn = predicates::orientation(a, b, c);
    if (turn == 0) return flat_weights(a, b, c, p);
    // Inside or on it: p on no side's outer side (the sides' orientations never oppose the turn).
    if (predicates::orientation(a, b, p) == -turn || predicates::orientation(b, c, p) == -turn ||
        predicates::orientation(c, a, p) == -turn)
        return out;
    const double area = cross(b - a, c - a);
    out.inside = true;
    out.w[0] = cross(b - p, c - p) / area;
    out.w[1] = cross(c - p, a - p) / area;
    out.w[2] = 1.0 - out.w[0] - out.w[1];
    return out;
}

// The cases by the exact orientations: along the segment's line (the first point of overlap), from
// on the segment (0), an end point on the ray (its place along the ray: a corner shared by two
// segments gives both the same fraction), `to` on the segment (1), or a crossing inside both (the
// lines' intersection, in double).
SegmentTouch first_touch(Vec2 from, Vec2 to, Vec2 a, Vec2 b)
{
    const Vec2 d = to - from;
    const auto at = [&](Vec2 p, double fraction, Vec2 normal) {
        return SegmentTouch{std::clamp(fraction, 0.0, 1.0), normal, true, p, a, b};
    };
    const int side_a = predicates::orientation(from, to, a);
    const int side_b = predicates::orientation(from, to, b);
    if (side_a == 0 && side_b == 0) {
        if (from == to) return at(from, 0.0, unit(perp(a - b)));
        if (predicates::point_on_segment(from, a, b)) return at(from, 0.0, unit(-d));
        const Vec2 first = first_along(from, to, a, b);
        return at(first, along(from, to, first), unit(-d));
    }
    const Vec2 left = unit(perp(b - a));
    const int side_from = predicates::orientation(a, b, from);
    const int side_to = predicates::orientation(a, b, to);
    // Facing the start: its side, or for a start on the line the side the ray does not go to.
    const Vec2 normal = (side_from != 0 ? side_from : -side_to) > 0 ? left : -left;
    if (side_from == 0) return at(from, 0.0, normal);
    if (side_a == 0) return at(a, along(from, to, a), normal);
    if (side_b == 0) return at(b, along(from, to, b), normal);
    if (side_to == 0) return at(to, 1.0, normal);
    const Vec2 u = a - from, e = b - a;
    const double denominator = cross(d, e);
    const double t = cross(u, e) / denominator;
    if (!std::isfinite(t)) return nearly_parallel_crossing(from, to, a, b, normal);
    // Each difference and product rounds once (relative 2^-53): the numerator and denominator are
    // off by at most 4 units of their terms' sizes; 16 units of 2^-53 bound what that makes of t.
    constexpr double unit_error = 16.0 * 0x1p-53;
    const double terms =
        std::abs(u.x * e.y) + std::abs(u.y * e.x) + std::abs(t) * (std::abs(d.x * e.y) + std::abs(d.y * e.x));
    const double error = unit_error * (terms / std::abs(denominator) + std::abs(t));
    return {std::clamp(t, 0.0, 1.0), normal, false, {}, a, b, error};
}

namespace {

// Two points of the ray's line, in order along it (exact: compared on an axis it is not
// perpendicular to).
int point_order(Vec2 p, Vec2 q, Vec2 from, Vec2 to)
{
    if (p == q) return 0;
    return first_along(from, to, p, q) == p ? -1 : 1;
}

// A point of the ray's line against the crossing with segment [a, b]'s line: the points before the
// crossing lie on the start's side of that line (the start is not on it: that touch is a point).
int point_crossing_order(Vec2 p, const SegmentTouch& crossing, Vec2 from)
{
    const int side = predicates::orientation(crossing.a, crossing.b, p);
    if (side == 0) return 0;
    return side == predicates::orientation(crossing.a, crossing.b, from) ? -1 : 1;
}

// Two crossings of segments with a common end c (off the ray's line): seen from c, the crossings
// turn the way c lies from the ray, so orientation(c, x's other end, y's other end) tells.
int shared_end_order(const SegmentTouch& x, const SegmentTouch& y, Vec2 from, Vec2 to, bool& decided)
{
    decided = true;
    for (const Vec2 c : {x.a, x.b}) {
        if (c != y.a && c != y.b) continue;
        const Vec2 px = c == x.a ? x.b : x.a, py = c == y.a ? y.b : y.a;
        const int turn = predicates::orientation(c, px, py);
        if (turn == 0) return 0; // folded onto each other: one crossing
        return turn == predicates::orientation(from, to, c) ? -1 : 1;
    }
    // On one line: they cross the ray at one point.
    if (predicates::orientation(x.a, x.b, y.a) == 0 && predicates::orientation(x.a, x.b, y.b) == 0) return 0;
    decided = false;
    return 0;
}

} // namespace

int touch_order(const SegmentTouch& x, const SegmentTouch& y, Vec2 from, Vec2 to)
{
    if (x.at_point && y.at_point) return point_order(x.point, y.point, from, to);
    if (x.at_point) return point_crossing_order(x.point, y, from);
    if (y.at_point) return -point_crossing_order(y.point, x, from);
    bool decided = false;
    const int order = shared_end_order(x, y, from, to, decided);
    if (decided) return order;
    // Farther apart than their rounding: that order.
    if (std::abs(x.fraction - y.fraction) > x.error + y.error) return x.fraction < y.fraction ? -1 : 1;
    return crossing_order(from, to, x.a, x.b, y.a, y.b, decided);
}

} // namespace meko
