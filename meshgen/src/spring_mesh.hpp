#pragma once

// meshgen's internal mesh: geometry and topology before coefficients, masses and metrics.

#include <cstdint>
#include <span>
#include <vector>

#include "meko/asset.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "meko/vec2.hpp"

namespace meko::meshgen {

// A spring between two particles of a SpringMesh, with its kind.
struct MeshSpring {
    std::uint32_t i = 0;
    std::uint32_t j = 0;
    SpringKind kind = SpringKind::internal;
};

// Particles, springs and fill triangles produced by a mesh algorithm.
struct SpringMesh {
    std::vector<Vec2> positions;          // hull particles first, in hull order, then added ones
    std::uint32_t hull_count = 0;         // number of hull particles (positions[0..hull_count))
    std::vector<MeshSpring> springs;      // includes the hull springs {k, k+1}
    std::vector<AssetTriangle> triangles; // counter-clockwise fill triangles covering the polygon
};

// Puts the springs after the hull springs in an order that depends only on which springs there are:
// each runs from its lower particle index to its higher, sorted by kind, then by those indices. The
// hull springs {k, k+1} stay first, in hull order. A CGAL triangulation lists its edges in an order
// that depends on where its faces were allocated, so without this two bakes of one hull could differ.
void put_springs_in_canonical_order(SpringMesh& mesh);

// The source paper's greedy max-min-angle mesh (its section 5, docs/paper.md) of a validated
// counter-clockwise hull; stops when the best candidate's minimum angle is below min_angle_deg, then
// finishes the interior faces left with more than three particles as `finish` says (none: the paper
// exactly).
SpringMesh greedy_mesh(std::span<const Vec2> ccw_hull, double min_angle_deg,
                       GreedyFinish finish = GreedyFinish::none);

} // namespace meko::meshgen
