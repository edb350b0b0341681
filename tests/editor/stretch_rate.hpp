#pragma once

// An oracle for the floppy-mode tests, independent of meshgen: how fast the springs change length
// under a velocity field.

#include <cmath>
#include <span>

#include "meko/asset.hpp"
#include "meko/vec2.hpp"

namespace meko::editor::test {

// |R v| / |v|, R the rigidity matrix (one row per spring, the unit spring direction at i and its
// negative at j): 0 for a deformation that stretches no spring to first order.
inline double stretchRate(const Asset& asset, std::span<const Vec2> velocity)
{
    double rates = 0.0;
    double norm = 0.0;
    for (const AssetSpring& s : asset.springs) {
        const Vec2 d = asset.positions[s.i] - asset.positions[s.j];
        const double rate = dot(d / length(d), velocity[s.i] - velocity[s.j]);
        rates += rate * rate;
    }
    for (Vec2 v : velocity) norm += length_squared(v);
    return norm > 0.0 ? std::sqrt(rates / norm) : 0.0;
}

} // namespace meko::editor::test
