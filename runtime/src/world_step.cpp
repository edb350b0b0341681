#include <algorithm>
#include <cmath>

#include "meko/world.hpp"

namespace meko {

void World::integrate_step(double h)
{
    std::copy(mX.begin(), mX.end(), mX0.begin());
    std::copy(mY.begin(), mY.end(), mY0.begin());
    integrate(h);
    resolve_contacts();
    mTime += h;
    ++mStepCount;
}

// Contacts use the straight displacement of the whole step, from the start position to the
// integrator's result, whatever the integrator (PAPER.md section 2).
void World::resolve_contacts()
{
    mLastContacts = 0;
    if (mObstacles.empty()) return;
    const std::size_t n = mX.size();
    for (std::size_t p = 0; p < n; ++p) {
        const ParticleMove move = resolve_particle_move(mObstacles, mDef.contact, {mX0[p], mY0[p]},
                                                        {mX[p], mY[p]}, {mVX[p], mVY[p]});
        mX[p] = move.position.x;
        mY[p] = move.position.y;
        mVX[p] = move.velocity.x;
        mVY[p] = move.velocity.y;
        if (move.bounces > 0) ++mLastContacts;
    }
}

void World::clear_external_forces()
{
    if (!mHasExternalForces) return;
    std::fill(mExtFX.begin(), mExtFX.end(), 0.0);
    std::fill(mExtFY.begin(), mExtFY.end(), 0.0);
    mHasExternalForces = false;
}

void World::advance(double h)
{
    integrate_step(h);
    clear_external_forces();
}

void World::step()
{
    const double h = mDef.dt / mDef.substeps;
    for (int k = 0; k < mDef.substeps; ++k) integrate_step(h);
    clear_external_forces();
}

int World::update(double frame_seconds)
{
    if (!(frame_seconds > 0.0)) return 0;
    int steps = 0;
    if (mDef.stepping == TimeStepping::variable) {
        const double h = frame_seconds / mDef.substeps;
        for (int k = 0; k < mDef.substeps; ++k) integrate_step(h);
        steps = mDef.substeps;
    } else {
        mAccumulator += frame_seconds;
        const double h = mDef.dt / mDef.substeps;
        int fixed_steps = 0;
        while (mAccumulator >= mDef.dt && fixed_steps < mDef.max_steps_per_update) {
            for (int k = 0; k < mDef.substeps; ++k) integrate_step(h);
            mAccumulator -= mDef.dt;
            ++fixed_steps;
        }
        // Falling behind: drop whole steps rather than spiral into ever longer updates.
        if (mAccumulator >= mDef.dt) mAccumulator = std::fmod(mAccumulator, mDef.dt);
        steps = fixed_steps * mDef.substeps;
    }
    clear_external_forces();
    return steps;
}

} // namespace meko
