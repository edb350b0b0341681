#pragma once

#include <cstddef>

#include "meko/world.hpp"

// Boxes of a run of particles over one step, the first thing every contact pass needs of a body.
// particle_bounds.cpp is compiled so that its min/max loops vectorise (no NaN or signed-zero
// semantics): the boxes are exact for finite positions, and all_finite tells whether they are.

namespace meko {

// `b` grown by `by` (m) on every side.
inline Box grown(const Box& b, double by)
{
    return {{b.min.x - by, b.min.y - by}, {b.max.x + by, b.max.y + by}};
}

struct ParticleBounds {
    Box swept; // box of the start and end positions
    Box end;   // box of the end positions
};

// Bounds of particles [0, count) (count >= 1) of start positions x0, y0 and end positions x, y.
ParticleBounds particle_bounds(const double* x0, const double* y0, const double* x, const double* y,
                               std::size_t count);

// The drift of explicit integration: x += vx h, y += vy h over [0, count). Returns the largest
// |vx|, |vy| of the run (so no coordinate moved more than that times h, up to rounding), or
// +infinity when a velocity is not finite.
double drift_positions(double* x, double* y, const double* vx, const double* vy, double h, std::size_t count);

// Whether every value of the four arrays' first `count` entries is finite.
bool all_finite(const double* a, const double* b, const double* c, const double* d, std::size_t count);

} // namespace meko
