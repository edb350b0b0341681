#pragma once

// Helpers of the body models (gas pressure, shape matching) shared inside the runtime.

#include "meko/asset.hpp"

namespace meko {

// An upper bound on the top eigenvalue of M^-1 K_gas for `asset` at `scale` with gas `pressure`
// (1/s^2), counting the gas stiffer under a squeeze; 0 without gas (body_pressure.cpp).
double pressure_omega2(const Asset& asset, double scale, double pressure);

// The fraction of the way to its goal a shape-matched particle moves in one step of h seconds, for
// the pull shape_stiffness in a step of 1/60 s (body_shape_matching.cpp).
double shape_pull_per_step(double shape_stiffness, double h);

} // namespace meko
