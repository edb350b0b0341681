#include <algorithm>
#include <atomic>
#include <limits>

#include "world/particle_bounds.hpp"
#include "world/task_pool.hpp"
#include "world/world_state.hpp"

// One integrator step of h for every particle, without contacts. Every method reads the state at
// the start of the step, keeps the start positions (mScratch.x0, mScratch.y0: contacts follow the straight
// path from there) and leaves the new positions and velocities in place; contacts are then resolved once, on
// the final displacement of the step, so intermediate stages of rk2, rk4 and verlet may evaluate forces at
// positions beyond an obstacle. Each loop is one pass over particles, split into chunks over the workers: a
// particle's update reads and writes only that particle.

namespace meko {

template <class Pass>
void WorldState::for_awake_particles(Pass& pass)
{
    mPool->parallel_for(mSleep.awake_ranges.size(), 1, [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t k = begin; k < end; ++k)
            pass(std::size_t{mSleep.awake_ranges[k].begin}, std::size_t{mSleep.awake_ranges[k].end});
    });
}

double WorldState::integrate(double h)
{
    if (mSleep.awake_ranges_stale) rebuild_awake_ranges();
    double* x = mX.data();
    double* y = mY.data();
    double* vx = mVX.data();
    double* vy = mVY.data();
    double* x0 = mScratch.x0.data();
    double* y0 = mScratch.y0.data();
    const double* ax = mScratch.ax.data();
    const double* ay = mScratch.ay.data();
    const auto each = [this](auto&& pass) { for_awake_particles(pass); };
    const auto keep_start = [&](std::size_t b, std::size_t e) {
        std::copy(x + b, x + e, x0 + b);
        std::copy(y + b, y + e, y0 + b);
    };
    // The explicit Euler methods move every particle by its velocity times h, and report the
    // fastest (far-field skipping, world_obstacle_contacts.cpp); the others leave the bound infinite.
    std::atomic<double> fastest{0.0};
    const auto drift = [&](std::size_t b, std::size_t e) {
        const double v = drift_positions(x + b, y + b, vx + b, vy + b, h, e - b);
        for (double seen = fastest.load(); v > seen && !fastest.compare_exchange_weak(seen, v);) {
        }
    };
    switch (mDef.integrator) {
    case Integrator::paper_euler: // the paper: velocity first, then position with the new velocity
        evaluate(x, y, vx, vy);
        each([&](std::size_t b, std::size_t e) {
            keep_start(b, e);
            for (std::size_t p = b; p < e; ++p) {
                vx[p] += ax[p] * h;
                vy[p] += ay[p] * h;
            }
            drift(b, e);
        });
        break;
    case Integrator::euler: // forward: position with the old velocity
        evaluate(x, y, vx, vy);
        each([&](std::size_t b, std::size_t e) {
            keep_start(b, e);
            drift(b, e);
            for (std::size_t p = b; p < e; ++p) {
                vx[p] += ax[p] * h;
                vy[p] += ay[p] * h;
            }
        });
        break;
    case Integrator::symplectic_euler: // drift then kick: the adjoint of the paper's ordering
        each([&](std::size_t b, std::size_t e) {
            keep_start(b, e);
            drift(b, e);
        });
        evaluate(x, y, vx, vy);
        each([&](std::size_t b, std::size_t e) {
            for (std::size_t p = b; p < e; ++p) {
                vx[p] += ax[p] * h;
                vy[p] += ay[p] * h;
            }
        });
        break;
    case Integrator::verlet: { // velocity Verlet: half kick, drift, half kick
        // The second half kick needs forces at the end velocity, unknown yet: damping there is
        // evaluated at the predicted v + h a (off by O(h^2)), which keeps the method second order.
        const double half = 0.5 * h;
        double* pvx = mScratch.svx.data();
        double* pvy = mScratch.svy.data();
        evaluate(x, y, vx, vy);
        each([&](std::size_t b, std::size_t e) {
            keep_start(b, e);
            for (std::size_t p = b; p < e; ++p) {
                pvx[p] = vx[p] + ax[p] * h;
                pvy[p] = vy[p] + ay[p] * h;
                vx[p] += ax[p] * half;
                vy[p] += ay[p] * half;
                x[p] += vx[p] * h;
                y[p] += vy[p] * h;
            }
        });
        evaluate(x, y, pvx, pvy);
        each([&](std::size_t b, std::size_t e) {
            for (std::size_t p = b; p < e; ++p) {
                vx[p] += ax[p] * half;
                vy[p] += ay[p] * half;
            }
        });
        break;
    }
    case Integrator::rk2: { // explicit midpoint
        const double half = 0.5 * h;
        double* sx = mScratch.sx.data();
        double* sy = mScratch.sy.data();
        double* svx = mScratch.svx.data();
        double* svy = mScratch.svy.data();
        evaluate(x, y, vx, vy);
        each([&](std::size_t b, std::size_t e) {
            for (std::size_t p = b; p < e; ++p) {
                sx[p] = x[p] + vx[p] * half;
                sy[p] = y[p] + vy[p] * half;
                svx[p] = vx[p] + ax[p] * half;
                svy[p] = vy[p] + ay[p] * half;
            }
        });
        evaluate(sx, sy, svx, svy);
        each([&](std::size_t b, std::size_t e) {
            keep_start(b, e);
            for (std::size_t p = b; p < e; ++p) {
                x[p] += svx[p] * h;
                y[p] += svy[p] * h;
                vx[p] += ax[p] * h;
                vy[p] += ay[p] * h;
            }
        });
        break;
    }
    case Integrator::rk4: integrate_rk4(h); break;
    case Integrator::implicit_euler: integrate_implicit_euler(h); break;
    case Integrator::xpbd: integrate_xpbd(h); break;
    }
    const Integrator method = mDef.integrator;
    if (method == Integrator::paper_euler || method == Integrator::euler ||
        method == Integrator::symplectic_euler)
        return fastest.load() * h;
    return std::numeric_limits<double>::infinity();
}

// Classic fourth order, weights 1 2 2 1.
void WorldState::integrate_rk4(double h)
{
    const double half = 0.5 * h;
    double* x = mX.data();
    double* y = mY.data();
    double* vx = mVX.data();
    double* vy = mVY.data();
    double* sx = mScratch.sx.data();
    double* sy = mScratch.sy.data();
    double* svx = mScratch.svx.data();
    double* svy = mScratch.svy.data();
    double* kx = mScratch.kx.data();
    double* ky = mScratch.ky.data();
    double* kvx = mScratch.kvx.data();
    double* kvy = mScratch.kvy.data();
    const double* ax = mScratch.ax.data();
    const double* ay = mScratch.ay.data();
    const auto each = [this](auto&& pass) { for_awake_particles(pass); };
    evaluate(x, y, vx, vy);
    each([&](std::size_t b, std::size_t e) {
        for (std::size_t p = b; p < e; ++p) {
            kx[p] = vx[p];
            ky[p] = vy[p];
            kvx[p] = ax[p];
            kvy[p] = ay[p];
            sx[p] = x[p] + vx[p] * half;
            sy[p] = y[p] + vy[p] * half;
            svx[p] = vx[p] + ax[p] * half;
            svy[p] = vy[p] + ay[p] * half;
        }
    });
    for (int stage = 2; stage <= 3; ++stage) {
        const double to = stage == 2 ? half : h; // stage 2 feeds the midpoint, stage 3 the end
        evaluate(sx, sy, svx, svy);
        each([&](std::size_t b, std::size_t e) {
            for (std::size_t p = b; p < e; ++p) {
                kx[p] += 2.0 * svx[p];
                ky[p] += 2.0 * svy[p];
                kvx[p] += 2.0 * ax[p];
                kvy[p] += 2.0 * ay[p];
                sx[p] = x[p] + svx[p] * to;
                sy[p] = y[p] + svy[p] * to;
                svx[p] = vx[p] + ax[p] * to;
                svy[p] = vy[p] + ay[p] * to;
            }
        });
    }
    evaluate(sx, sy, svx, svy);
    const double sixth = h / 6.0;
    each([&](std::size_t b, std::size_t e) {
        std::copy(x + b, x + e, mScratch.x0.data() + b);
        std::copy(y + b, y + e, mScratch.y0.data() + b);
        for (std::size_t p = b; p < e; ++p) {
            x[p] += (kx[p] + svx[p]) * sixth;
            y[p] += (ky[p] + svy[p]) * sixth;
            vx[p] += (kvx[p] + ax[p]) * sixth;
            vy[p] += (kvy[p] + ay[p]) * sixth;
        }
    });
}

} // namespace meko
