#include "world/particle_bounds.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

// Compiled with -ffinite-math-only -fno-signed-zeros (runtime/CMakeLists.txt): the min/max
// reductions below then vectorise (GCC 12: two doubles per instruction). Nothing here tests for NaN
// or infinity; all_finite, which must, is in body_finite.cpp, compiled normally.

namespace meko {

// One pass, eight running extremes: the end box over x, y and the start box over x0, y0, joined.
ParticleBounds particle_bounds(const double* x0, const double* y0, const double* x, const double* y,
                               std::size_t count)
{
    double end_lo_x = x[0], end_hi_x = x[0], end_lo_y = y[0], end_hi_y = y[0];
    double start_lo_x = x0[0], start_hi_x = x0[0], start_lo_y = y0[0], start_hi_y = y0[0];
    for (std::size_t k = 0; k < count; ++k) {
        end_lo_x = x[k] < end_lo_x ? x[k] : end_lo_x;
        end_hi_x = x[k] > end_hi_x ? x[k] : end_hi_x;
        end_lo_y = y[k] < end_lo_y ? y[k] : end_lo_y;
        end_hi_y = y[k] > end_hi_y ? y[k] : end_hi_y;
        start_lo_x = x0[k] < start_lo_x ? x0[k] : start_lo_x;
        start_hi_x = x0[k] > start_hi_x ? x0[k] : start_hi_x;
        start_lo_y = y0[k] < start_lo_y ? y0[k] : start_lo_y;
        start_hi_y = y0[k] > start_hi_y ? y0[k] : start_hi_y;
    }
    const Box end{{end_lo_x, end_lo_y}, {end_hi_x, end_hi_y}};
    const Box swept{
        {start_lo_x < end_lo_x ? start_lo_x : end_lo_x, start_lo_y < end_lo_y ? start_lo_y : end_lo_y},
        {start_hi_x > end_hi_x ? start_hi_x : end_hi_x, start_hi_y > end_hi_y ? start_hi_y : end_hi_y}};
    return {swept, end};
}

double drift_positions(double* x, double* y, const double* vx, const double* vy, double h, std::size_t count)
{
    double fastest = 0.0;
    std::uint64_t not_finite = 0;
    for (std::size_t k = 0; k < count; ++k) {
        x[k] += vx[k] * h;
        y[k] += vy[k] * h;
        const double ax = std::abs(vx[k]);
        const double ay = std::abs(vy[k]);
        fastest = ax > fastest ? ax : fastest;
        fastest = ay > fastest ? ay : fastest;
        // The exponent field all ones (infinity or NaN) gives (2047 + 1) >> 11 = 1; integer
        // arithmetic, which the compile options leave alone.
        const std::uint64_t ex = std::bit_cast<std::uint64_t>(vx[k]) >> 52 & 0x7ffu;
        const std::uint64_t ey = std::bit_cast<std::uint64_t>(vy[k]) >> 52 & 0x7ffu;
        not_finite |= ((ex + 1) | (ey + 1)) >> 11;
    }
    return not_finite != 0 ? std::numeric_limits<double>::infinity() : fastest;
}

} // namespace meko
