#pragma once

// The parts of measure_quality(), one concept per file.

#include <cstdint>

#include "meko/asset.hpp"

namespace meko::meshgen {

// Particle, spring (by kind) and triangle counts.
void count_elements(const Asset& asset, QualityMetrics& metrics);

// Spring angles at particles and fill-triangle angles, percentile and radius-edge ratio.
void measure_angles(const Asset& asset, QualityMetrics& metrics);

// 2V - 3 - rank of the rigidity matrix of the springs at rest (0 = infinitesimally rigid).
std::int32_t floppy_modes(const Asset& asset);

// 2 / omega_max, omega_max^2 the largest eigenvalue of M^-1 K at rest, undamped (seconds).
// With the stretch-limit flag, a spring's stiffer stretch coefficient bounds the step.
double stable_time_step(const Asset& asset);

} // namespace meko::meshgen
