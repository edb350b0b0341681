#pragma once

// Outlines that touch themselves, repaired before meshgen sees them: a traced picture with a
// visible shape always gives a valid hull.

#include <cstddef>

#include "meko/import/outlines.hpp"

namespace meko::import {

// `outline` with its self-contacts removed, as meshgen::check_hull finds them: where it touches
// itself (a pinch point, a one-pixel bridge, a vertex on another edge, two near-duplicate
// vertices) it is split in two and the larger side kept; a zero-length edge or a spike folding
// back on itself loses its vertex. Problems no split mends (too few vertices, no area) are left for
// meshgen to name. Each repair removes at least one vertex, so there are fewer than outline.size().
struct Repair {
    Outline outline;
    std::size_t pieces_dropped = 0; // the smaller sides of splits
    double area_dropped = 0.0;      // their total absolute area
};
Repair repaired(Outline outline);

} // namespace meko::import
