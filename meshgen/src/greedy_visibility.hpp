#pragma once

// Which particles of a face see each other: the greedy mesh's initial candidate springs.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "meko/vec2.hpp"

namespace meko::meshgen::greedy {

struct Triangulation;
class VisibilityWalk;

// Which vertices of one face, the simple counter-clockwise polygon points[cycle[...]], a vertex
// sees: those whose segment to it is a boundary edge or runs through the polygon's interior
// without touching its boundary or any other vertex. Built on an ear-clipping triangulation of the
// face: from the viewer it walks across diagonals, narrowing the visible wedge with exact
// orientation tests, so one viewer takes O(m) (the triangulation's dual is a tree). A strictly
// convex face (every turn counter-clockwise) needs no walk: every vertex sees every other.
class FaceVisibility {
public:
    FaceVisibility(std::span<const Vec2> points, std::vector<std::uint32_t> cycle);
    ~FaceVisibility();
    FaceVisibility(const FaceVisibility&) = delete;
    FaceVisibility& operator=(const FaceVisibility&) = delete;

    // Replaces `out` with the particles `particle` (a vertex of the face) sees, itself excluded.
    void seen_from(std::uint32_t particle, std::vector<std::uint32_t>& out) const;

private:
    std::vector<std::uint32_t> mCycle;
    std::unique_ptr<Triangulation> mTriangulation; // none for a strictly convex face
    std::unique_ptr<VisibilityWalk> mWalk;
};

} // namespace meko::meshgen::greedy
