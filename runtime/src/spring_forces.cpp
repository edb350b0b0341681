#include <cmath>

#include "meko/world.hpp"

// PAPER.md eq. (1) with the paper's damping along the spring:
//   u = (p_i - p_j) / |p_i - p_j|,  F_i = (-k (|p_i - p_j| - d) - c (v_i - v_j).u) u,  F_j = -F_i.
// A spring of zero current length has no direction and exerts no force.

namespace meko {

void World::accumulate_plain_springs(const Body& body, const double* x, const double* y, const double* vx,
                                     const double* vy)
{
    const std::uint32_t end = body.first_spring + body.spring_count;
    for (std::uint32_t s = body.first_spring; s < end; ++s) {
        const std::uint32_t i = mSpringI[s];
        const std::uint32_t j = mSpringJ[s];
        const double dx = x[i] - x[j];
        const double dy = y[i] - y[j];
        const double len = std::sqrt(dx * dx + dy * dy);
        if (len == 0.0) continue;
        const double ux = dx / len;
        const double uy = dy / len;
        const double closing = (vx[i] - vx[j]) * ux + (vy[i] - vy[j]) * uy;
        const double f = -mStiffness[s] * (len - mRest[s]) - mDamping[s] * closing;
        mFX[i] += f * ux;
        mFY[i] += f * uy;
        mFX[j] -= f * ux;
        mFY[j] -= f * uy;
    }
}

// The paper's stretch limit: while longer than its rest length a spring uses its (much larger)
// stretch coefficients, so it returns to rest length within a few steps.
void World::accumulate_limited_springs(const Body& body, const double* x, const double* y, const double* vx,
                                       const double* vy)
{
    for (std::uint32_t k = 0; k < body.spring_count; ++k) {
        const std::uint32_t s = body.first_spring + k;
        const std::uint32_t i = mSpringI[s];
        const std::uint32_t j = mSpringJ[s];
        const double dx = x[i] - x[j];
        const double dy = y[i] - y[j];
        const double len = std::sqrt(dx * dx + dy * dy);
        if (len == 0.0) continue;
        const double ux = dx / len;
        const double uy = dy / len;
        const double closing = (vx[i] - vx[j]) * ux + (vy[i] - vy[j]) * uy;
        const bool stretched = len > mRest[s];
        const double stiffness = stretched ? mStretchStiffness[body.first_stretch + k] : mStiffness[s];
        const double damping = stretched ? mStretchDamping[body.first_stretch + k] : mDamping[s];
        const double f = -stiffness * (len - mRest[s]) - damping * closing;
        mFX[i] += f * ux;
        mFY[i] += f * uy;
        mFX[j] -= f * ux;
        mFY[j] -= f * uy;
    }
}

void World::evaluate(const double* x, const double* y, const double* vx, const double* vy)
{
    const std::size_t n = mX.size();
    if (mHasExternalForces) {
        for (std::size_t p = 0; p < n; ++p) {
            mFX[p] = mExtFX[p];
            mFY[p] = mExtFY[p];
        }
    } else {
        for (std::size_t p = 0; p < n; ++p) {
            mFX[p] = 0.0;
            mFY[p] = 0.0;
        }
    }
    for (const Body& body : mBodies) {
        if (body.stretch_limit) {
            accumulate_limited_springs(body, x, y, vx, vy);
        } else {
            accumulate_plain_springs(body, x, y, vx, vy);
        }
    }
    // Gravity is added as an acceleration, not as m g / m, so free fall is exact.
    const double gx = mDef.gravity.x;
    const double gy = mDef.gravity.y;
    for (std::size_t p = 0; p < n; ++p) {
        mAX[p] = mFX[p] * mInvMass[p] + gx;
        mAY[p] = mFY[p] * mInvMass[p] + gy;
    }
}

} // namespace meko
