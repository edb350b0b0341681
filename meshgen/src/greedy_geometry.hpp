#pragma once

// Exact orientation predicates and the spring angle used by the greedy spring mesh.

#include <cmath>
#include <numbers>

#include "meko/vec2.hpp"

namespace meko::meshgen::greedy {

// Sign of the turn a -> b -> c computed in exact arithmetic (the slow path of orientation()).
int exact_orientation(Vec2 a, Vec2 b, Vec2 c);

// Sign of the turn a -> b -> c: +1 counter-clockwise, -1 clockwise, 0 collinear. Exact for finite
// coordinates: a floating-point determinant with Shewchuk's forward error bound, falling back to
// exact arithmetic when the bound cannot decide the sign.
inline int orientation(Vec2 a, Vec2 b, Vec2 c)
{
    // Shewchuk's ccwerrboundA = (3 + 16 eps) eps with eps = 2^-53.
    constexpr double eps = 0x1p-53;
    constexpr double error_bound = (3.0 + 16.0 * eps) * eps;
    // Below this the products may have underflowed and the bound no longer holds.
    constexpr double underflow_guard = 0x1p-900;
    const double left = (a.x - c.x) * (b.y - c.y);
    const double right = (a.y - c.y) * (b.x - c.x);
    const double det = left - right;
    const double magnitude = std::abs(left) + std::abs(right);
    if (magnitude > underflow_guard && std::abs(det) > error_bound * magnitude) return det > 0.0 ? 1 : -1;
    return exact_orientation(a, b, c);
}

// Whether the direction centre -> p comes strictly before centre -> q in counter-clockwise order
// starting at the +x direction (inclusive). Exact; directions that coincide compare equal.
inline bool angle_less(Vec2 centre, Vec2 p, Vec2 q)
{
    const auto upper = [centre](Vec2 r) { return r.y > centre.y || (r.y == centre.y && r.x > centre.x); };
    const bool p_upper = upper(p);
    const bool q_upper = upper(q);
    if (p_upper != q_upper) return p_upper;
    return orientation(centre, p, q) > 0;
}

// Unsigned angle between the directions u and v, in degrees in [0, 180].
inline double angle_between_deg(Vec2 u, Vec2 v)
{
    return std::atan2(std::abs(cross(u, v)), dot(u, v)) * (180.0 / std::numbers::pi);
}

// A strictly increasing function of the unsigned angle between u and v, from 0 (same direction)
// through 1 (perpendicular) to 2 (opposite): sin / (sin + cos) below 90 degrees, mirrored above.
// The greedy mesh ranks candidates by it: a division where atan2 costs tens of times more, with
// the same order (a naive reference must use the same formula to tie-break alike).
inline double pseudo_angle(Vec2 u, Vec2 v)
{
    const double s = std::abs(cross(u, v));
    const double c = dot(u, v);
    return c >= 0.0 ? s / (s + c) : 2.0 - s / (s - c);
}

// pseudo_angle() of two directions `degrees` apart (0 to 180).
inline double pseudo_angle_of_deg(double degrees)
{
    const double radians = degrees * (std::numbers::pi / 180.0);
    return pseudo_angle({1.0, 0.0}, {std::cos(radians), std::sin(radians)});
}

// The angle swept turning the first direction of a pair onto the second in the pair's own sense
// (counter-clockwise from the first): `unsigned_deg` is angle_between_deg of the pair and `turn`
// the orientation of (centre, first end, second end); a clockwise turn means the sweep is reflex.
inline double sweep_deg(double unsigned_deg, int turn)
{
    return turn < 0 ? 360.0 - unsigned_deg : unsigned_deg;
}

} // namespace meko::meshgen::greedy
