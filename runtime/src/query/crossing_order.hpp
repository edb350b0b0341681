#pragma once

#include "meko/vec2.hpp"

namespace meko {

// Which of two crossings of the ray from -> to comes first: the crossing of its line with line(a1,
// b1) (-1), with line(a2, b2) (+1), or the same point (0); neither line is parallel to the ray.
// Exact (the fractions compared as exact rationals, by expansion arithmetic) while every non-zero
// coordinate is between 2^-100 and 2^100 in magnitude; `exact` is false outside that range, and
// the answer is then the comparison of the fractions in double.
int crossing_order(Vec2 from, Vec2 to, Vec2 a1, Vec2 b1, Vec2 a2, Vec2 b2, bool& exact);

} // namespace meko
