#pragma once

#include <QString>

#include <span>
#include <vector>

#include "meko/vec2.hpp"

namespace meko::editor {

// The result of validating a drawn hull: why it cannot be meshed (empty when it can) and which
// edges cause it. Edge k joins vertex k and vertex (k + 1) % n.
struct HullCheck {
    QString reason;            // one line for the status bar; empty when the hull is valid
    std::vector<int> badEdges; // edges that cross, touch or collapse, ascending
    bool ok() const { return reason.isEmpty(); }
};

// Validates a drawn hull. A closed hull is checked by meshgen::normalised_hull (its error gives
// the reason); the offending edges are found here by exact segment tests. An open hull is not
// meshable yet but still reports crossing edges.
HullCheck checkHull(std::span<const Vec2> points, bool closed);

// Edges of the polyline (closed: also the last-to-first edge) that cross or touch a non-adjacent
// edge or have (nearly) zero length.
std::vector<int> offendingEdges(std::span<const Vec2> points, bool closed);

} // namespace meko::editor
