#pragma once

// Outlines that touch themselves, repaired before meshgen sees them: a traced picture with a
// visible shape always gives a valid hull.

#include "meko/import/outlines.hpp"

namespace meko::import {

// `outline` with its self-contacts removed, as meshgen::check_hull finds them: where it touches
// itself (a pinch point, a one-pixel bridge, a vertex on another edge, two near-duplicate
// vertices) it is split in two and the larger side kept; a zero-length edge or a spike folding
// back on itself loses its vertex. Problems no split mends (too few vertices, no area) are left for
// meshgen to name. Each repair removes at least one vertex, so there are fewer than outline.size().
Outline repaired(Outline outline);

} // namespace meko::import
