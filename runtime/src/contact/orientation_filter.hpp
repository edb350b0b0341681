#pragma once

#include <algorithm>
#include <cmath>

#include "meko/vec2.hpp"

// The exact orientation predicate and the segment tests built on it, inline for the runtime's own
// hot loops (obstacle contact calls them several times per particle and step). The public
// meko::orientation, segments_touch and point_on_segment forward here. Only translation units
// compiled with the runtime's flags (-ffp-contract=off) may include this header: the filter's error
// bound assumes each product is rounded on its own.

namespace meko::predicates {

// The exact stage, for inputs the filter cannot decide (collision_predicates.cpp).
int exact_orientation(Vec2 a, Vec2 b, Vec2 c);

// (3 + 16 eps) eps with eps = 2^-53: the bound of Shewchuk's orient2d stage A.
constexpr double orientation_error_bound = 3.3306690738754716e-16;

// +1 when c is left of the directed line a -> b, -1 right, 0 exactly on it.
inline int orientation(Vec2 a, Vec2 b, Vec2 c)
{
    const double left = (a.x - c.x) * (b.y - c.y);
    const double right = (a.y - c.y) * (b.x - c.x);
    const double det = left - right;
    const double magnitude = std::abs(left) + std::abs(right);
    const double bound = orientation_error_bound * magnitude;
    // The filter's bound assumes no underflow: products this small go to the exact path.
    if (magnitude > 0x1p-900) {
        if (det > bound) return 1;
        if (-det > bound) return -1;
    }
    return exact_orientation(a, b, c);
}

inline bool boxes_overlap(Vec2 p, Vec2 q, Vec2 a, Vec2 b)
{
    return std::max(p.x, q.x) >= std::min(a.x, b.x) && std::max(a.x, b.x) >= std::min(p.x, q.x) &&
           std::max(p.y, q.y) >= std::min(a.y, b.y) && std::max(a.y, b.y) >= std::min(p.y, q.y);
}

// Whether the closed segments [p, q] and [a, b] share a point, exactly.
inline bool segments_touch(Vec2 p, Vec2 q, Vec2 a, Vec2 b)
{
    if (!boxes_overlap(p, q, a, b)) return false;
    const int o1 = predicates::orientation(a, b, p);
    const int o2 = predicates::orientation(a, b, q);
    if (o1 * o2 > 0) return false;
    const int o3 = predicates::orientation(p, q, a);
    const int o4 = predicates::orientation(p, q, b);
    // All four collinear: overlapping boxes of collinear segments mean overlapping segments.
    return o3 * o4 <= 0;
}

// Whether p lies on the closed segment [a, b], exactly.
inline bool point_on_segment(Vec2 p, Vec2 a, Vec2 b)
{
    return boxes_overlap(p, p, a, b) && predicates::orientation(a, b, p) == 0;
}

} // namespace meko::predicates
