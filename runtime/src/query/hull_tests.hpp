#pragma once

// The queries' exact geometry (docs/runtime.md, "Asking the world: queries"): which hulls contain a
// point or meet a box, which triangle holds a point, where a ray first touches a segment. Every
// yes-or-no answer is exact for double inputs (the runtime's exact orientation); only the numbers
// handed back (weights, fractions, normals) are computed in double.

#include <cstdint>
#include <span>

#include "meko/asset.hpp"
#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko {

// Particle positions, read by world particle index.
struct ParticlePositions {
    const double* x = nullptr;
    const double* y = nullptr;
    Vec2 operator[](std::uint32_t particle) const { return {x[particle], y[particle]}; }
};

// Whether the closed polygon through `hull` contains p: a nonzero winding number, or p on an edge.
bool hull_contains(ParticlePositions at, std::span<const std::uint32_t> hull, Vec2 p);

// Whether the closed segment [a, b] and the closed box share a point.
bool segment_touches_box(Vec2 a, Vec2 b, const Box& box);

// Whether the region of the closed hull polygon (as hull_contains) and the closed box share a point.
bool hull_touches_box(ParticlePositions at, std::span<const std::uint32_t> hull, const Box& box);

// Where p lies in a triangle that contains it (closed, either winding): its corners' weights.
struct TriangleWeights {
    bool inside = false;
    double w[3] = {0.0, 0.0, 0.0};
};
TriangleWeights triangle_weights(Vec2 a, Vec2 b, Vec2 c, Vec2 p);

// Where the ray from -> to first touches the closed segment [a, b], which it is known to touch
// (segments_touch): the fraction along the ray, the segment's unit normal facing the ray's start,
// and the place exactly: a point of the ray given in doubles (an end of the segment on the ray's
// line, the ray's start or end on the segment, the first point of a collinear overlap), or else the
// crossing of the two lines, strictly inside both (`a`, `b` kept for comparing).
struct SegmentTouch {
    double fraction = 0.0;
    Vec2 normal;
    bool at_point = false; // the place is `point`, exactly
    Vec2 point;
    Vec2 a, b;
    double error = 0.0; // a crossing's: a bound on how far `fraction` is from the exact one
};
SegmentTouch first_touch(Vec2 from, Vec2 to, Vec2 a, Vec2 b);

// Which of two touches of the ray from -> to comes first: -1 x, +1 y, 0 the same point. Exact for
// coordinates within 2^+-100 (crossing_order.hpp); beyond, two crossings of segments without a
// common end are ordered by their fractions in double.
int touch_order(const SegmentTouch& x, const SegmentTouch& y, Vec2 from, Vec2 to);

} // namespace meko
