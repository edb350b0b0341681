#pragma once

// How near two hull polygons, or a hull and a segment, are (the event pass's touching test): exact
// for whether they share a point, in floating point for the distance when they do not. A hull is
// the closed polygon of its particles' positions (it may cross itself when crushed); its region is
// what it winds around (non-zero winding) plus the loop itself.

#include <cstdint>
#include <span>

#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko {

// A hull loop over the world's particle positions.
struct HullView {
    const double* x = nullptr;
    const double* y = nullptr;
    std::span<const std::uint32_t> loop; // world particle indices
    Vec2 at(std::size_t k) const { return {x[loop[k]], y[loop[k]]}; }
};

// Where two shapes come nearest: the nearest points (equal when they share a point) and the
// distance between them (0 when they share one). on_a/on_b name the features: a vertex (edge_s 0 or
// 1) or a point along an edge of each shape (edge index and parameter s from its first point).
struct Proximity {
    bool shared = false; // the shapes share a point (exact)
    double distance = 0.0;
    Vec2 point_a, point_b;
    std::uint32_t edge_a = 0, edge_b = 0; // edges (hull loop positions) the nearest points are on
    double s_a = 0.0, s_b = 0.0;          // where along them (0 at the edge's first point)
};

// Exact: whether p is in the hull's region (winding number non-zero, or on the loop).
bool hull_contains(const HullView& hull, Vec2 p);
// The nearest points of two hull regions, or of a hull region and a segment; only looked for within
// `reach` (distance is +infinity when nothing comes within it). `box_a` and `box_b` are the shapes'
// boxes, used to skip edges that cannot come near.
Proximity hull_near_hull(const HullView& a, const Box& box_a, const HullView& b, const Box& box_b,
                         double reach);
Proximity hull_near_segment(const HullView& a, const Box& box_a, Vec2 p, Vec2 q, double reach);
// Exact: whether a hull region shares a point with a closed polygon's region (`loop` of points, the
// last equal to the first) or, with closed false, with the polyline's segments.
bool hull_meets_polyline(const HullView& hull, const Box& hull_box, std::span<const Vec2> points,
                         bool closed);

} // namespace meko
