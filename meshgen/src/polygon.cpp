#include "polygon.hpp"

#include <algorithm>
#include <cmath>

namespace meko::meshgen {

double signed_area(std::span<const Vec2> polygon)
{
    double twice = 0.0;
    for (std::size_t k = 0; k < polygon.size(); ++k)
        twice += cross(polygon[k], polygon[(k + 1) % polygon.size()]);
    return 0.5 * twice;
}

double triangle_area(Vec2 a, Vec2 b, Vec2 c)
{
    return 0.5 * cross(b - a, c - a);
}

double corner_angle(Vec2 a, Vec2 b, Vec2 c)
{
    const Vec2 u = a - b;
    const Vec2 v = c - b;
    // atan2 of cross and dot stays accurate for angles near 0 and pi, unlike acos.
    return std::atan2(std::abs(cross(u, v)), dot(u, v));
}

bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    if (a == c || a == d || b == c || b == d) return false;
    const double o1 = cross(b - a, c - a);
    const double o2 = cross(b - a, d - a);
    const double o3 = cross(d - c, a - c);
    const double o4 = cross(d - c, b - c);
    return o1 * o2 <= 0.0 && o3 * o4 <= 0.0 && std::max(a.x, b.x) >= std::min(c.x, d.x) &&
           std::max(c.x, d.x) >= std::min(a.x, b.x) && std::max(a.y, b.y) >= std::min(c.y, d.y) &&
           std::max(c.y, d.y) >= std::min(a.y, b.y);
}

namespace {

// Whether direction d leaves hull vertex i into the body (strictly inside its interior cone).
bool enters_body(std::span<const Vec2> p, std::size_t i, Vec2 d)
{
    const std::size_t n = p.size();
    const Vec2 to_next = p[(i + 1) % n] - p[i];
    const Vec2 to_prev = p[(i + n - 1) % n] - p[i];
    const bool convex = cross(to_next, to_prev) > 0.0;
    const bool after_next = cross(to_next, d) > 0.0;
    const bool before_prev = cross(d, to_prev) > 0.0;
    return convex ? (after_next && before_prev) : (after_next || before_prev);
}

} // namespace

bool diagonal_inside(std::span<const Vec2> ccw_polygon, std::size_t i, std::size_t j)
{
    const Vec2 a = ccw_polygon[i];
    const Vec2 b = ccw_polygon[j];
    if (!enters_body(ccw_polygon, i, b - a) || !enters_body(ccw_polygon, j, a - b)) return false;
    const std::size_t n = ccw_polygon.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t m = (k + 1) % n;
        if (k == i || k == j || m == i || m == j) continue;
        if (segments_meet(a, b, ccw_polygon[k], ccw_polygon[m])) return false;
    }
    return true;
}

} // namespace meko::meshgen
