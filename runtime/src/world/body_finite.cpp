#include <bit>
#include <cstdint>

#include "world/particle_bounds.hpp"

namespace meko {

// v - v is +0 (all bits clear) for a finite v and NaN otherwise; OR-ing the bits of the sums needs
// no branch and vectorises.
bool all_finite(const double* a, const double* b, const double* c, const double* d, std::size_t count)
{
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const double zero = ((a[k] - a[k]) + (b[k] - b[k])) + ((c[k] - c[k]) + (d[k] - d[k]));
        bits |= std::bit_cast<std::uint64_t>(zero);
    }
    return bits == 0;
}

} // namespace meko
