#pragma once

#include <QString>

#include <span>
#include <vector>

#include "meko/meshgen/hull_check.hpp"
#include "meko/vec2.hpp"

namespace meko::editor {

// The result of validating a drawn hull: why it cannot be meshed (empty when it can) and which
// edges cause it. Edge k joins vertex k and vertex (k + 1) % n.
struct HullCheck {
    QString reason;            // one line for the status bar; empty when the hull is valid
    std::vector<int> badEdges; // edges that cross, touch or collapse, ascending
    bool ok() const { return reason.isEmpty(); }
};

// Validates a drawn hull with meshgen::check_hull, which normalised_hull and so every bake use: a
// closed hull's reason is the first problem, worded as meshgen's error; an open hull is not
// meshable yet but still shows its crossing edges.
HullCheck checkHull(std::span<const Vec2> points, bool closed);

// The edges of meshgen's problems, and both edges at each vertex they name (a repeated vertex
// offends with its edges). Open, the polyline is checked as the polygon its closing edge would
// make, and the problems of that edge, which is not drawn, are left out.
std::vector<int> offendingEdges(const meshgen::HullReport& report, std::size_t vertexCount, bool closed);
std::vector<int> offendingEdges(std::span<const Vec2> points, bool closed);

} // namespace meko::editor
