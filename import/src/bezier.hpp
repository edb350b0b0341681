#pragma once

// Flattening of cubic Bezier curves into line segments.

#include "meko/import/outlines.hpp"

namespace meko::import {

// Appends points of the cubic Bezier from p0 (not appended) through controls c1, c2 to p3
// (appended last), so that the polyline stays within `tolerance` of the curve.
void flatten_cubic(Vec2 p0, Vec2 c1, Vec2 c2, Vec2 p3, double tolerance, Outline& out);

} // namespace meko::import
