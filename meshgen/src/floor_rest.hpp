#pragma once

// How a body rests on a floor under its own weight: the static equilibrium behind the material
// presets and predicted_sag() (method in floor_rest.cpp, docs/meshgen.md "Presets").

#include "meko/asset.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen {

// The asset's sag on a floor under standard gravity, in the pose its positions give, with every
// spring's stiffness multiplied by `stiffness_scale` (masses as they are).
Sag floor_sag(const Asset& asset, double stiffness_scale);

// The stiffness scale at which the asset sags by `target` (a fraction of its height), within 1% of
// it, in the pose it rolls to from the one it is drawn in; its springs give the stiffness at scale 1.
double stiffness_scale_for_sag(const Asset& asset, double target);

} // namespace meko::meshgen
