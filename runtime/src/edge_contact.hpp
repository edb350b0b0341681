#pragma once

#include "meko/vec2.hpp"

// Geometry of one point against one hull edge, for body contact. Hull loops run counter-clockwise,
// so a body's inside is on the left of each edge a -> b and its outside on the right.

namespace meko::edge_contact {

// Whether a point moving straight from p0 to p1 crosses the line of the edge a -> b, itself moving
// from (a0, b0) to (a1, b1) over the same step, from the edge's outer side into the body while on
// the edge. On success `tau` is the fraction of the step at the crossing.
bool enters(Vec2 p0, Vec2 p1, Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, double& tau);

// Parameter in [0, 1] of the point of segment [a, b] closest to p (0 for a zero-length segment).
double closest_parameter(Vec2 p, Vec2 a, Vec2 b);

// Outward unit normal of the hull edge a -> b (its right-hand side); zero for a zero-length edge.
Vec2 outward_normal(Vec2 a, Vec2 b);

} // namespace meko::edge_contact
