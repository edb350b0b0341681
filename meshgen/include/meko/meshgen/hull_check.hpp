#pragma once

// Every reason a polygon is not a valid hull, with the vertices and edges it is about: the checks
// of normalised_hull() (which throws the first of them), for tools that show all of them, such as
// the editor's red edges. Crossing and touching edges are decided with exact orientation
// predicates.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "meko/vec2.hpp"

namespace meko::meshgen {

// What is wrong, in the order normalised_hull() checks (duplicate vertices and zero-length edges
// are one check, crossing and touching edges another).
enum class HullProblemKind {
    too_few_vertices,  // fewer than 3
    too_many_vertices, // more than max_hull_vertices
    not_finite,        // a coordinate is not a finite number (the vertex)
    out_of_range,      // a coordinate beyond max_hull_coordinate in magnitude (the vertex)
    too_small,         // the bounding-box diagonal is below min_hull_extent
    imprecise,         // the diagonal is below min_relative_extent of the largest coordinate
    duplicate_vertex,  // two vertices not joined by an edge coincide, or nearly (both vertices)
    zero_length_edge,  // an edge's two vertices coincide, or nearly (the edge and both vertices)
    zero_area,         // the polygon encloses no area
    overlapping_edges, // adjacent edges fold back onto each other (both edges, their shared vertex)
    crossing_edges,    // two edges cross (both edges)
    touching_edges,    // two non-adjacent edges meet without crossing (both edges)
    near_touch,        // a vertex within the near-duplicate tolerance of an edge it is not an end of
};

// One problem. Edge k joins vertex k and vertex (k + 1) % n.
struct HullProblem {
    HullProblemKind kind{};
    std::vector<std::size_t> vertices; // the offending vertices, ascending
    std::vector<std::size_t> edges;    // the offending edges, ascending
    std::string field;                 // what meko::Error names: "hull" or "hull[i]"
    std::string message;               // the problem in words, as normalised_hull() throws it
};

// The problems of a polygon and its orientation.
struct HullReport {
    // In the order normalised_hull() finds them. Once a polygon has too few or too many vertices or
    // unusable coordinates (not finite, out of range, too small) nothing further is checked.
    std::vector<HullProblem> problems;
    // The signed area is negative: normalised_hull() reverses the polygon. Not a problem; false
    // when the coordinates are unusable.
    bool clockwise = false;
    bool valid() const { return problems.empty(); }
};

// How many problems check_hull() reports by default: a polygon can cross itself about n^2 / 4
// times, and a tool has nothing to gain from showing more than this.
inline constexpr std::size_t max_reported_hull_problems = 1000;

// Checks `polygon` as a hull (closed, either orientation) and reports at most `max_problems` (at
// least 1) problems, the first ones normalised_hull() would find.
HullReport check_hull(std::span<const Vec2> polygon, std::size_t max_problems = max_reported_hull_problems);

} // namespace meko::meshgen
