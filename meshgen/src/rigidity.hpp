#pragma once

// The two ways floppy_modes() (quality.hpp) counts: combinatorially and numerically.

#include <cstdint>

#include "meko/asset.hpp"

namespace meko::meshgen {

// 2V - 3 - the generic rank of the springs' rigidity matrix, counted by the pebble game (Laman).
std::int32_t generic_floppy_modes(const Asset& asset);

// 2V - 3 - the numeric rank of the rigidity matrix at the rest positions (Eigen QR).
std::int32_t numeric_floppy_modes(const Asset& asset);

// Whether the rest positions are collinear in a way that can make the rank lower than the generic
// one: a zero-length spring, two springs at a particle in the same direction, or a particle whose
// springs all lie on one line. floppy_modes() counts numerically exactly then.
bool has_degenerate_placement(const Asset& asset);

} // namespace meko::meshgen
