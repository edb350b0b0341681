#pragma once

// Turns a SpringMesh into an asset's particles and springs: masses and spring coefficients from a
// Material (raw per-kind values, calibrated from triangle areas, or calibrated with the stiffness a
// preset's sag asks for), centred on the centre of mass.

#include "meko/asset.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "spring_mesh.hpp"

namespace meko::meshgen {

// Fills positions, masses, springs, hull, triangles and features of `asset` from `mesh`; returns
// the material used (for a preset, its stiffness is the one found for the mesh).
Material weight_mesh(const SpringMesh& mesh, const Material& material, Asset& asset);

} // namespace meko::meshgen
