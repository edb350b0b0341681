#pragma once

// Ear clipping of a simple polygon given as a cycle of particle indices.

#include <cstdint>
#include <span>
#include <vector>

#include "meko/asset.hpp"
#include "meko/vec2.hpp"

namespace meko::meshgen::greedy {

// Triangulates the simple counter-clockwise polygon points[cycle[0]], points[cycle[1]], ... (no
// repeated vertex, non-zero area; vertices with a straight angle are allowed) into cycle.size() - 2
// counter-clockwise, non-degenerate triangles over the same particle indices, using exact predicates.
std::vector<AssetTriangle> ear_clip(std::span<const Vec2> points, std::span<const std::uint32_t> cycle);

} // namespace meko::meshgen::greedy
