#pragma once

// The integrators' per-particle arrays, sized when bodies are added, only as many as the world's
// integrator uses (the others stay empty).

#include <cstddef>
#include <vector>

#include "meko/world_def.hpp"

namespace meko {

struct IntegratorScratch {
    std::vector<double> x0, y0;           // positions at the start of the step
    std::vector<double> sx, sy, svx, svy; // a stage's state (rk2, rk4); xpbd: displacement over the step
    std::vector<double> kx, ky, kvx, kvy; // rk4 weighted sums
    std::vector<double> ax, ay;           // accelerations of the last evaluation
    // implicit-euler: velocity change of the last step (the next solve's first guess), conjugate
    // gradient vectors (6 per particle), inverse diagonal blocks (3 per particle), spring blocks (4
    // per spring).
    std::vector<double> dvx, dvy, cg, cg_diagonal, spring_blocks;

    // Sizes the arrays `integrator` uses for n particles and `springs` springs.
    void resize(Integrator integrator, std::size_t n, std::size_t springs);
    // Removes particles [first, first + count) from every array in use, springs likewise.
    void erase(std::size_t first, std::size_t count, std::size_t first_spring, std::size_t springs);
};

} // namespace meko
