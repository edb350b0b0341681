#pragma once

// Perimeter and area keeping's geometry (the source paper's sections 6 and 7, docs/paper.md), behind
// BodyOutline. Internal: not installed; tests reach it through meko::runtime_internal.

#include <cstdint>
#include <span>
#include <vector>

#include "meko/asset.hpp"
#include "meko/render_geometry.hpp"
#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko {

// The hull's rest shape from a baked asset placed at uniform `scale` (> 0): rest lengths from the
// hull springs joining consecutive hull particles (the rest distance where no such spring exists).
HullShape make_hull_shape(const Asset& asset, double scale);

// Signed shoelace area of a closed polygon (m^2): positive when counter-clockwise.
double polygon_area(std::span<const Vec2> points);

// How much each hull spring is bent, for the hull points `hull_points` (the current positions of
// the hull loop, in order), as signed heights of its parabola (m; > 0 bends outward, away from
// the body, for a counter-clockwise hull). `heights` has one entry per hull spring.
// ShapeKeeping::none writes zeros; perimeter and area follow the source paper's sections 6 and 7
// (docs/paper.md).
void compute_bend_heights(ShapeKeeping keeping, std::span<const Vec2> hull_points, const HullShape& shape,
                          std::span<double> heights);

// Perimeter keeping (the source paper's section 6, docs/paper.md): every shortened hull spring bends
// outward so that its arc length is its rest length; stretched springs stay straight (the physics'
// stretch limit shortens them).
void perimeter_bend_heights(std::span<const Vec2> hull_points, const HullShape& shape,
                            std::span<double> heights);

// Area keeping (the source paper's section 7, docs/paper.md): the area error P0 - P is spread over
// the stretched (bent inward) and compressed (bent outward) hull springs as the paper gives it, so
// that the hull polygon plus the parabola areas is exactly P0. Degenerate cases are described in
// docs/shape-keeping.md.
void area_bend_heights(std::span<const Vec2> hull_points, const HullShape& shape, std::span<double> heights);

// How much farther from the chord than its height tessellate_outline places a bend's points:
// s^2 / (s^2 - 1) with exact_area (s = segments), else 1.
double outline_height_scale(int segments, bool exact_area);

// Lowers the bends (signed heights as above, changed in place) so that the outline
// tessellate_outline draws from them, with its points at `height_scale` times the heights (1, or
// s^2 / (s^2 - 1) with exact_area), never crosses itself where the hull polygon does not: no bend
// taller than its chord; two bends meeting at a hull point on the same side share 0.95 of the angle
// there, a bend alone keeps within 0.95 of the angle on its side; bends of springs not next to
// each other, when the quadrilaterals they lie in meet, are lowered by one factor until they are
// apart. Where the hull polygon itself is not simple (two springs not next to each other touch,
// or a spring folds back onto the next) the springs involved are drawn straight.
// docs/rendering.md gives the reasons. No allocation: `boxes` (4 per spring) and `order` (one per
// spring, kept between calls: last frame's order makes this one's sort nearly free) are the
// caller's scratch. Springs not next to each other are paired by a sweep over their bends'
// bounding boxes, so only springs whose boxes overlap are compared.
void keep_outline_simple(std::span<const Vec2> hull_points, std::span<double> heights, double height_scale,
                         std::span<double> boxes, std::span<std::uint32_t> order);

// Writes a closed outline: for hull spring k, hull point k followed by segments - 1 points on the
// spring's parabola of signed height heights[k] (> 0 to the right of the spring's direction, i.e.
// outward for a counter-clockwise hull). With `exact_area` the points lie on a parabola scaled by
// s^2 / (s^2 - 1) (s = segments), so that the polyline itself encloses the parabola's area.
// `out` holds hull_points.size() * segments points; segments >= 2.
void tessellate_outline(std::span<const Vec2> hull_points, std::span<const double> heights, int segments,
                        bool exact_area, std::span<Vec2> out);

} // namespace meko
