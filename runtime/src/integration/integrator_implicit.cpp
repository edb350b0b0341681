// implicit-euler: backward Euler with one Newton step (Baraff and Witkin, "Large Steps in Cloth
// Simulation", 1998). Linearising the spring forces f(x, v) about the step's start gives, for the
// velocity change dv,
//
//   (M + h C + h^2 K) dv = h (f + h (-K) v),     then v += dv, x += h v,
//
// with C = sum c u u^T (damping along each spring) and K = sum k (u u^T + max(0, 1 - L/l) (I - u u^T))
// (the tangent stiffness, its transverse part kept only under tension so that the matrix stays
// symmetric positive definite). Each body's system is independent and is solved by conjugate
// gradients with a 2x2 block-Jacobi preconditioner, warm-started from the body's last dv; bodies are
// solved in parallel, each by one thread, so results do not depend on the workers. Nothing is
// allocated here: the scratch arrays are sized when bodies are added.

#include <algorithm>
#include <cmath>

#include "world/task_pool.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

// Conjugate gradients stops when the preconditioned residual falls below this fraction of the
// right-hand side's, or after max_iterations (the step is then a slightly inexact Newton step).
constexpr double relative_tolerance = 1e-6;
constexpr int max_iterations = 200;

// A spring's block of the system matrix, alpha u u^T + beta (I - u u^T), applied to d.
struct SpringBlock {
    double ux = 0.0, uy = 0.0, alpha = 0.0, beta = 0.0;
    void apply(double dx, double dy, double& ox, double& oy) const
    {
        const double along = ux * dx + uy * dy;
        ox = beta * dx + (alpha - beta) * along * ux;
        oy = beta * dy + (alpha - beta) * along * uy;
    }
};

} // namespace

// Fills each spring's block and the right-hand side (slots 0, 1 of mScratch.cg) of one body.
void WorldState::assemble_implicit(const Body& body, double h)
{
    auto* blocks = reinterpret_cast<SpringBlock*>(mScratch.spring_blocks.data());
    double* bx = mScratch.cg.data();
    const std::uint32_t first = body.first_particle, end = first + body.particle_count;
    for (std::uint32_t p = first; p < end; ++p) { // h f (gravity and external forces included)
        bx[6 * p] = h * mMass[p] * mScratch.ax[p];
        bx[6 * p + 1] = h * mMass[p] * mScratch.ay[p];
    }
    for (std::uint32_t s = body.first_spring; s < body.first_spring + body.spring_count; ++s) {
        const std::uint32_t i = mSpringI[s], j = mSpringJ[s];
        const double dx = mX[i] - mX[j], dy = mY[i] - mY[j];
        const double len = std::sqrt(dx * dx + dy * dy);
        SpringBlock& b = blocks[s];
        if (!(len > 0.0)) {
            b = SpringBlock{};
            continue;
        }
        const bool stretched = body.stretch_limit && len > mRest[s];
        const std::uint32_t limited = body.first_stretch + (s - body.first_spring);
        const double k = stretched ? mStretchStiffness[limited] : mStiffness[s];
        const double c = stretched ? mStretchDamping[limited] : mDamping[s];
        const double transverse = k * std::max(0.0, 1.0 - mRest[s] / len);
        b.ux = dx / len;
        b.uy = dy / len;
        // -h^2 K v: the stiffness part of the block, applied to the relative velocity.
        const SpringBlock stiffness{b.ux, b.uy, h * h * k, h * h * transverse};
        double kx = 0.0, ky = 0.0;
        stiffness.apply(mVX[i] - mVX[j], mVY[i] - mVY[j], kx, ky);
        bx[6 * i] -= kx;
        bx[6 * i + 1] -= ky;
        bx[6 * j] += kx;
        bx[6 * j + 1] += ky;
        b.alpha = h * c + h * h * k;
        b.beta = h * h * transverse;
    }
}

// out = A d over one body's particles (d and out are particle-strided views into mScratch.cg).
void WorldState::apply_implicit_matrix(const Body& body, std::size_t d, std::size_t out)
{
    const auto* blocks = reinterpret_cast<const SpringBlock*>(mScratch.spring_blocks.data());
    double* cg = mScratch.cg.data();
    const std::uint32_t first = body.first_particle, end = first + body.particle_count;
    for (std::uint32_t p = first; p < end; ++p) {
        cg[6 * p + out] = mMass[p] * cg[6 * p + d];
        cg[6 * p + out + 1] = mMass[p] * cg[6 * p + d + 1];
    }
    for (std::uint32_t s = body.first_spring; s < body.first_spring + body.spring_count; ++s) {
        const std::uint32_t i = mSpringI[s], j = mSpringJ[s];
        double fx = 0.0, fy = 0.0;
        blocks[s].apply(cg[6 * i + d] - cg[6 * j + d], cg[6 * i + d + 1] - cg[6 * j + d + 1], fx, fy);
        cg[6 * i + out] += fx;
        cg[6 * i + out + 1] += fy;
        cg[6 * j + out] -= fx;
        cg[6 * j + out + 1] -= fy;
    }
    if (body.model.pressure > 0.0)
        apply_implicit_pressure(static_cast<std::uint32_t>(&body - mBodies.data()), d, out);
}

// The inverse of each particle's 2x2 diagonal block, m I + sum of its springs' blocks.
void WorldState::invert_implicit_diagonal(const Body& body)
{
    const auto* blocks = reinterpret_cast<const SpringBlock*>(mScratch.spring_blocks.data());
    double* inv = mScratch.cg_diagonal.data();
    const std::uint32_t first = body.first_particle, end = first + body.particle_count;
    for (std::uint32_t p = first; p < end; ++p) {
        inv[3 * p] = mMass[p];
        inv[3 * p + 1] = 0.0;
        inv[3 * p + 2] = mMass[p];
    }
    for (std::uint32_t s = body.first_spring; s < body.first_spring + body.spring_count; ++s) {
        const SpringBlock& b = blocks[s];
        const double xx = b.beta + (b.alpha - b.beta) * b.ux * b.ux;
        const double xy = (b.alpha - b.beta) * b.ux * b.uy;
        const double yy = b.beta + (b.alpha - b.beta) * b.uy * b.uy;
        for (const std::uint32_t p : {mSpringI[s], mSpringJ[s]}) {
            inv[3 * p] += xx;
            inv[3 * p + 1] += xy;
            inv[3 * p + 2] += yy;
        }
    }
    for (std::uint32_t p = first; p < end; ++p) {
        const double a = inv[3 * p], b = inv[3 * p + 1], c = inv[3 * p + 2];
        const double det = a * c - b * b; // > 0: the block is positive definite
        inv[3 * p] = c / det;
        inv[3 * p + 1] = -b / det;
        inv[3 * p + 2] = a / det;
    }
}

// Preconditioned conjugate gradients on one body. mScratch.cg holds, per particle, six doubles: the
// right-hand side then residual r (0, 1), the search direction (2, 3), and A times it, then the
// preconditioned residual z (4, 5); mScratch.dvx/mScratch.dvy hold dv, the starting guess on entry.
void WorldState::solve_implicit_body(const Body& body)
{
    double* cg = mScratch.cg.data();
    const double* inv = mScratch.cg_diagonal.data();
    const std::uint32_t first = body.first_particle, end = first + body.particle_count;
    const auto precondition = [&](std::uint32_t p, double& zx, double& zy) {
        zx = inv[3 * p] * cg[6 * p] + inv[3 * p + 1] * cg[6 * p + 1];
        zy = inv[3 * p + 1] * cg[6 * p] + inv[3 * p + 2] * cg[6 * p + 1];
    };
    // r = b - A dv, with dv in the direction slots for one product.
    double rhs_norm = 0.0;
    for (std::uint32_t p = first; p < end; ++p) {
        double zx = 0.0, zy = 0.0;
        precondition(p, zx, zy);
        rhs_norm += zx * cg[6 * p] + zy * cg[6 * p + 1];
        cg[6 * p + 2] = mScratch.dvx[p];
        cg[6 * p + 3] = mScratch.dvy[p];
    }
    if (!(rhs_norm > 0.0)) {
        for (std::uint32_t p = first; p < end; ++p) mScratch.dvx[p] = mScratch.dvy[p] = 0.0;
        return;
    }
    apply_implicit_matrix(body, 2, 4);
    double rz = 0.0;
    for (std::uint32_t p = first; p < end; ++p) {
        cg[6 * p] -= cg[6 * p + 4];
        cg[6 * p + 1] -= cg[6 * p + 5];
        double zx = 0.0, zy = 0.0;
        precondition(p, zx, zy);
        cg[6 * p + 2] = zx;
        cg[6 * p + 3] = zy;
        rz += zx * cg[6 * p] + zy * cg[6 * p + 1];
    }
    // Relative to the larger of the right-hand side and the first residual: a warm start far from a
    // small answer must not ask for more digits than the arithmetic holds. In exact arithmetic CG
    // ends within 2n iterations (n particles).
    const double stop = relative_tolerance * relative_tolerance * std::max(rhs_norm, rz);
    const int iterations = std::min(max_iterations, static_cast<int>(4 * body.particle_count));
    for (int it = 0; it < iterations && rz > stop; ++it) {
        apply_implicit_matrix(body, 2, 4);
        double pap = 0.0;
        for (std::uint32_t p = first; p < end; ++p)
            pap += cg[6 * p + 2] * cg[6 * p + 4] + cg[6 * p + 3] * cg[6 * p + 5];
        if (!(pap > 0.0)) break;
        const double alpha = rz / pap;
        double next_rz = 0.0;
        for (std::uint32_t p = first; p < end; ++p) {
            mScratch.dvx[p] += alpha * cg[6 * p + 2];
            mScratch.dvy[p] += alpha * cg[6 * p + 3];
            cg[6 * p] -= alpha * cg[6 * p + 4];
            cg[6 * p + 1] -= alpha * cg[6 * p + 5];
            double zx = 0.0, zy = 0.0;
            precondition(p, zx, zy);
            next_rz += zx * cg[6 * p] + zy * cg[6 * p + 1];
            cg[6 * p + 4] = zx; // A p is used up: its slots keep z for the direction update
            cg[6 * p + 5] = zy;
        }
        const double beta = next_rz / rz;
        rz = next_rz;
        for (std::uint32_t p = first; p < end; ++p) {
            cg[6 * p + 2] = cg[6 * p + 4] + beta * cg[6 * p + 2];
            cg[6 * p + 3] = cg[6 * p + 5] + beta * cg[6 * p + 3];
        }
    }
}

void WorldState::integrate_implicit_euler(double h)
{
    evaluate(mX.data(), mY.data(), mVX.data(),
             mVY.data()); // f at the step's start, into mScratch.ax, mScratch.ay
    mPool->parallel_for(mBodies.size(), 1, [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t b = begin; b < end; ++b) {
            if (mSleep.asleep[b]) continue;
            const Body& body = mBodies[b];
            assemble_implicit(body, h);
            if (body.model.pressure > 0.0) assemble_implicit_pressure(static_cast<std::uint32_t>(b), h);
            invert_implicit_diagonal(body);
            solve_implicit_body(body);
            const std::uint32_t first = body.first_particle, last = first + body.particle_count;
            for (std::uint32_t p = first; p < last; ++p) {
                mScratch.x0[p] = mX[p];
                mScratch.y0[p] = mY[p];
                mVX[p] += mScratch.dvx[p];
                mVY[p] += mScratch.dvy[p];
                mX[p] += h * mVX[p];
                mY[p] += h * mVY[p];
            }
        }
    });
}

} // namespace meko
