#pragma once

// The pebble game (Jacobs and Hendrickson 1997): which springs of a 2D framework are independent
// in the generic rigidity matroid (Laman: (2,3)-sparse), counted combinatorially.

#include <cstdint>
#include <span>
#include <utility>

namespace meko::meshgen {

// Number of springs, taken in order, that are independent for a generic placement of `particles`
// particles: the rank of the rigidity matrix for almost every placement. Each spring is a pair of
// particle indices; repeated springs and springs from a particle to itself are dependent.
std::size_t independent_springs(std::size_t particles,
                                std::span<const std::pair<std::uint32_t, std::uint32_t>> springs);

} // namespace meko::meshgen
