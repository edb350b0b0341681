#pragma once

#include <algorithm>
#include <cmath>

#include "meko/vec2.hpp"

// Geometry of one point against one hull edge, for body contact. Hull loops run counter-clockwise,
// so a body's inside is on the left of each edge a -> b and its outside on the right. Inline: the
// detection loops call these for every particle and nearby edge.

namespace meko::edge_contact {
namespace detail {

// The root in (0, 1] of f(t) = (a t + b) t + c, given f(0) = c < 0 <= f(1) = f1: Newton steps kept
// inside a shrinking bracket, starting from the secant.
inline double root_in_step(double a, double b, double c, double f1)
{
    double lo = 0.0;
    double hi = 1.0;
    double t = c / (c - f1);
    for (int k = 0; k < 12; ++k) {
        const double f = (a * t + b) * t + c;
        if (f < 0.0) {
            lo = t;
        } else {
            hi = t;
        }
        const double slope = 2.0 * a * t + b;
        double next = slope != 0.0 ? t - f / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - t) <= 1e-14) return next;
        t = next;
    }
    return t;
}

} // namespace detail

// Whether a point moving straight from p0 to p1 crosses the line of the edge a -> b, itself moving
// from (a0, b0) to (a1, b1) over the same step, from the edge's outer side into the body while on
// the edge. On success `tau` is the fraction of the step at the crossing.
inline bool enters(Vec2 p0, Vec2 p1, Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, double& tau)
{
    // f(t) = cross(edge(t), point(t) - a(t)): negative outside (right of a -> b), positive inside.
    const Vec2 e0 = b0 - a0;
    const Vec2 r0 = p0 - a0;
    const double f0 = cross(e0, r0);
    if (!(f0 < 0.0)) return false;
    const Vec2 e1 = b1 - a1;
    const Vec2 r1 = p1 - a1;
    const double f1 = cross(e1, r1);
    if (!(f1 >= 0.0)) return false; // still outside at the end (or in and out within the step)
    const Vec2 de = e1 - e0;
    const Vec2 dr = r1 - r0;
    const double t = detail::root_in_step(cross(de, dr), cross(e0, dr) + cross(de, r0), f0, f1);
    const Vec2 e = e0 + de * t;
    const Vec2 r = r0 + dr * t;
    const double e2 = length_squared(e);
    if (!(e2 > 0.0)) return false;
    const double s = dot(r, e) / e2;
    // Crossed the line beside the edge; the margin keeps a point that meets a hull vertex exactly
    // from slipping between its two edges through rounding.
    constexpr double vertex_margin = 1e-9;
    if (s < -vertex_margin || s > 1.0 + vertex_margin) return false;
    tau = t;
    return true;
}

// Parameter in [0, 1] of the point of segment [a, b] closest to p (0 for a zero-length segment).
inline double closest_parameter(Vec2 p, Vec2 a, Vec2 b)
{
    const Vec2 e = b - a;
    const double e2 = length_squared(e);
    if (!(e2 > 0.0)) return 0.0;
    return std::clamp(dot(p - a, e) / e2, 0.0, 1.0);
}

// Outward unit normal of the hull edge a -> b (its right-hand side); zero for a zero-length edge.
inline Vec2 outward_normal(Vec2 a, Vec2 b)
{
    const Vec2 e = b - a;
    const double len = length(e);
    if (!(len > 0.0)) return {0.0, 0.0};
    return {e.y / len, -e.x / len};
}

} // namespace meko::edge_contact
