#include "meko/world.hpp"

// One integrator step of h for every particle, without contacts. Every method reads the state at
// the start of the step and leaves the new positions and velocities in place; contacts are then
// resolved once, on the final displacement of the step (World::resolve_contacts), so intermediate
// stages of rk2, rk4 and verlet may evaluate forces at positions beyond an obstacle.

namespace meko {

void World::integrate(double h)
{
    const std::size_t n = mX.size();
    double* x = mX.data();
    double* y = mY.data();
    double* vx = mVX.data();
    double* vy = mVY.data();
    const double* ax = mAX.data();
    const double* ay = mAY.data();
    switch (mDef.integrator) {
    case Integrator::paper_euler: // the paper: velocity first, then position with the new velocity
        evaluate(x, y, vx, vy);
        for (std::size_t p = 0; p < n; ++p) {
            vx[p] += ax[p] * h;
            vy[p] += ay[p] * h;
            x[p] += vx[p] * h;
            y[p] += vy[p] * h;
        }
        break;
    case Integrator::euler: // forward: position with the old velocity
        evaluate(x, y, vx, vy);
        for (std::size_t p = 0; p < n; ++p) {
            x[p] += vx[p] * h;
            y[p] += vy[p] * h;
            vx[p] += ax[p] * h;
            vy[p] += ay[p] * h;
        }
        break;
    case Integrator::symplectic_euler: // drift then kick: the adjoint of the paper's ordering
        for (std::size_t p = 0; p < n; ++p) {
            x[p] += vx[p] * h;
            y[p] += vy[p] * h;
        }
        evaluate(x, y, vx, vy);
        for (std::size_t p = 0; p < n; ++p) {
            vx[p] += ax[p] * h;
            vy[p] += ay[p] * h;
        }
        break;
    case Integrator::verlet: { // velocity Verlet: half kick, drift, half kick
        const double half = 0.5 * h;
        evaluate(x, y, vx, vy);
        for (std::size_t p = 0; p < n; ++p) {
            vx[p] += ax[p] * half;
            vy[p] += ay[p] * half;
            x[p] += vx[p] * h;
            y[p] += vy[p] * h;
        }
        evaluate(x, y, vx, vy);
        for (std::size_t p = 0; p < n; ++p) {
            vx[p] += ax[p] * half;
            vy[p] += ay[p] * half;
        }
        break;
    }
    case Integrator::rk2: { // explicit midpoint
        const double half = 0.5 * h;
        evaluate(x, y, vx, vy);
        for (std::size_t p = 0; p < n; ++p) {
            mSX[p] = x[p] + vx[p] * half;
            mSY[p] = y[p] + vy[p] * half;
            mSVX[p] = vx[p] + ax[p] * half;
            mSVY[p] = vy[p] + ay[p] * half;
        }
        evaluate(mSX.data(), mSY.data(), mSVX.data(), mSVY.data());
        for (std::size_t p = 0; p < n; ++p) {
            x[p] += mSVX[p] * h;
            y[p] += mSVY[p] * h;
            vx[p] += ax[p] * h;
            vy[p] += ay[p] * h;
        }
        break;
    }
    case Integrator::rk4: { // classic fourth order, weights 1 2 2 1
        const double half = 0.5 * h;
        evaluate(x, y, vx, vy);
        for (std::size_t p = 0; p < n; ++p) {
            mKX[p] = vx[p];
            mKY[p] = vy[p];
            mKVX[p] = ax[p];
            mKVY[p] = ay[p];
            mSX[p] = x[p] + vx[p] * half;
            mSY[p] = y[p] + vy[p] * half;
            mSVX[p] = vx[p] + ax[p] * half;
            mSVY[p] = vy[p] + ay[p] * half;
        }
        for (int stage = 2; stage <= 3; ++stage) {
            const double to = stage == 2 ? half : h; // stage 2 feeds the midpoint, stage 3 the end
            evaluate(mSX.data(), mSY.data(), mSVX.data(), mSVY.data());
            for (std::size_t p = 0; p < n; ++p) {
                mKX[p] += 2.0 * mSVX[p];
                mKY[p] += 2.0 * mSVY[p];
                mKVX[p] += 2.0 * ax[p];
                mKVY[p] += 2.0 * ay[p];
                mSX[p] = x[p] + mSVX[p] * to;
                mSY[p] = y[p] + mSVY[p] * to;
                mSVX[p] = vx[p] + ax[p] * to;
                mSVY[p] = vy[p] + ay[p] * to;
            }
        }
        evaluate(mSX.data(), mSY.data(), mSVX.data(), mSVY.data());
        const double sixth = h / 6.0;
        for (std::size_t p = 0; p < n; ++p) {
            x[p] += (mKX[p] + mSVX[p]) * sixth;
            y[p] += (mKY[p] + mSVY[p]) * sixth;
            vx[p] += (mKVX[p] + ax[p]) * sixth;
            vy[p] += (mKVY[p] + ay[p]) * sixth;
        }
        break;
    }
    }
}

} // namespace meko
