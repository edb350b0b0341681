#pragma once

// The pockets of a concave hull: where the greedy mesh's external springs run.

#include <cstdint>
#include <span>
#include <vector>

#include "meko/vec2.hpp"

namespace meko::meshgen::greedy {

// The regions between a simple counter-clockwise polygon and its convex hull, each as a
// counter-clockwise cycle of polygon vertex indices: the polygon chain between two consecutive
// convex hull vertices, closed by the hull edge (the lid) between them. A polygon vertex lying on
// a lid splits it, so no lid passes through a particle. Empty for a convex polygon.
std::vector<std::vector<std::uint32_t>> pockets(std::span<const Vec2> ccw_polygon);

} // namespace meko::meshgen::greedy
