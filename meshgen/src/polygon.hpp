#pragma once

// Plain floating-point polygon and triangle geometry shared by meshgen's algorithms and metrics.

#include <span>

#include "meko/vec2.hpp"

namespace meko::meshgen {

// Shoelace area of a polygon: positive when counter-clockwise (square units).
double signed_area(std::span<const Vec2> polygon);

// Area of triangle abc, positive when counter-clockwise (square units).
double triangle_area(Vec2 a, Vec2 b, Vec2 c);

// Angle at b of the corner a-b-c, in [0, pi] radians.
double corner_angle(Vec2 a, Vec2 b, Vec2 c);

// Whether segment [a, b] properly crosses or touches segment [c, d] away from shared end points.
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

// Whether the segment between hull vertices i and j runs inside the counter-clockwise polygon.
bool diagonal_inside(std::span<const Vec2> ccw_polygon, std::size_t i, std::size_t j);

} // namespace meko::meshgen
