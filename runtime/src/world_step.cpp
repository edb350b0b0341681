#include <algorithm>
#include <cmath>

#include "meko/world.hpp"

namespace meko {

void World::integrate_step(double h)
{
    integrate(h); // keeps the start positions in mX0, mY0
    resolve_obstacle_contacts();
    if (mBodyContact || !mCorners.empty()) resolve_body_contacts();
    update_sleep(h);
    mTime += h;
    ++mStepCount;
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
