#pragma once

// Which particles of a face see each other: the greedy mesh's initial candidate springs.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "meko/vec2.hpp"

namespace meko::meshgen::greedy {

// A pair of particle indices, smaller first.
using ParticlePair = std::pair<std::uint32_t, std::uint32_t>;

// Every pair of vertices of the simple counter-clockwise polygon points[cycle[...]] whose segment is
// a boundary edge or runs through the polygon's interior without touching its boundary or any other
// vertex. Each pair once, smaller index first, grouped by the face vertex that sees it. Works on an
// ear-clipping triangulation: from each vertex it walks across diagonals, narrowing the visible wedge with
// exact orientation tests, so it takes O(m) per vertex (the triangulation's dual is a tree) and O(m^2) in
// all.
std::vector<ParticlePair> visible_pairs(std::span<const Vec2> points, std::span<const std::uint32_t> cycle);

} // namespace meko::meshgen::greedy
