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

// The largest stable symplectic Euler step with the springs' damping counted (seconds; 0 without a
// bound), and the mode that limits it (stable_dt, critical_omega2, critical_damping; stable_step.cpp).
// With the stretch-limit flag, a spring's stiffer stretch coefficients bound the step.
void measure_stable_step(const Asset& asset, QualityMetrics& metrics);
double stable_time_step(const Asset& asset);

} // namespace meko::meshgen
