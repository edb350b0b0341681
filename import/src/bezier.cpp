#include "bezier.hpp"

#include <algorithm>
#include <cmath>

namespace meko::import {
namespace {

// Distance from p to the segment from a to b.
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b)
{
    const Vec2 d = b - a;
    const double length2 = d.x * d.x + d.y * d.y;
    const double t =
        length2 == 0.0 ? 0.0 : std::clamp(((p.x - a.x) * d.x + (p.y - a.y) * d.y) / length2, 0.0, 1.0);
    const Vec2 nearest = a + d * t;
    return std::hypot(p.x - nearest.x, p.y - nearest.y);
}

Vec2 midpoint(Vec2 a, Vec2 b)
{
    return (a + b) * 0.5;
}

// The curve lies in the convex hull of its control points, so when both controls are within the
// tolerance of the chord (a convex set's distance to a segment is at most its farthest corner's), so
// is the whole curve.
void subdivide(Vec2 p0, Vec2 c1, Vec2 c2, Vec2 p3, double tolerance, int depth, Outline& out)
{
    const double flatness = std::max(distance_to_segment(c1, p0, p3), distance_to_segment(c2, p0, p3));
    if (flatness <= tolerance || depth >= 20) {
        out.push_back(p3);
        return;
    }
    // de Casteljau at t = 1/2.
    const Vec2 a = midpoint(p0, c1), b = midpoint(c1, c2), c = midpoint(c2, p3);
    const Vec2 ab = midpoint(a, b), bc = midpoint(b, c);
    const Vec2 middle = midpoint(ab, bc);
    subdivide(p0, a, ab, middle, tolerance, depth + 1, out);
    subdivide(middle, bc, c, p3, tolerance, depth + 1, out);
}

} // namespace

void flatten_cubic(Vec2 p0, Vec2 c1, Vec2 c2, Vec2 p3, double tolerance, Outline& out)
{
    subdivide(p0, c1, c2, p3, tolerance, 0, out);
}

} // namespace meko::import
