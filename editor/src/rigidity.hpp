#pragma once

#include <span>
#include <vector>

#include "meko/asset.hpp"
#include "meko/vec2.hpp"

namespace meko::editor {

// Infinitesimal rigidity of a spring framework: how many independent zero-energy deformations
// (floppy modes) it has besides translations and rotation, and one of them to animate.
struct RigidityAnalysis {
    int floppyModes = 0;    // nullity of the rigidity matrix minus the rigid motions
    std::vector<Vec2> mode; // a floppy mode's velocity per particle, largest length 1; empty if rigid
};

// Analyses the framework of `positions` joined by `springs` (only i and j are read). The null
// space of the rigidity matrix R (one row per spring: the unit spring direction at i, its negative
// at j) comes from the eigen decomposition of R^T R; the rigid motions are projected out.
RigidityAnalysis analyseRigidity(std::span<const Vec2> positions, std::span<const AssetSpring> springs);

// Residual |R v| / |v| of a velocity field: 0 for a zero-energy deformation.
double rigidityResidual(std::span<const Vec2> positions, std::span<const AssetSpring> springs,
                        std::span<const Vec2> velocity);

} // namespace meko::editor
