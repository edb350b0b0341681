#pragma once

// The zero-energy deformations of a spring framework (its floppy modes): how many there are, the
// number measure_quality() records, and, when asked, the motions themselves, e.g. to animate them.

#include <cstdint>
#include <vector>

#include "meko/asset.hpp"
#include "meko/vec2.hpp"

namespace meko::meshgen {

// Whether analyse_floppy_modes() computes the motions, a dense eigen decomposition of R^T R
// (cubic in the particle count), or only counts them (the pebble game, near linear).
enum class FloppyMotions { skip, compute };

// The floppy modes of a framework; R is its rigidity matrix (one row per spring: the unit spring
// direction at particle i, its negative at j; a zero-length spring constrains nothing).
struct FloppyModes {
    // 2V - 3 - rank(R), as QualityMetrics::floppy_modes (never negative): 0 means infinitesimally
    // rigid.
    std::int32_t count = 0;
    // With FloppyMotions::compute: `count` motions, one velocity per particle each, orthonormal over
    // the 2V coordinates and orthogonal to the translations and the rotation about the centroid,
    // with R v = 0 for each (no spring changes length to first order). Empty otherwise.
    std::vector<std::vector<Vec2>> motions;
};

// Analyses the springs of `asset` (only i and j are read) at its rest positions.
FloppyModes analyse_floppy_modes(const Asset& asset, FloppyMotions motions = FloppyMotions::skip);

} // namespace meko::meshgen
