#include <algorithm>
#include <cmath>
#include <limits>

#include "world/world_state.hpp"

namespace meko {

// pin_travel: how far through this step's pin (and kinematic obstacle) motion the integrator step
// ends, in (0, 1].
void WorldState::integrate_step(double h, double pin_travel)
{
    if (!mJoints.pins.empty()) begin_pin_substep(pin_travel, h);
    if (!mKinematic.empty()) begin_kinematic_substep(pin_travel, h);
    StepContext step{h};
    step.drift = integrate(h); // keeps the start positions in mScratch.x0, mScratch.y0
    if (!mModels.shape_matches.empty()) {
        match_shapes(h);
        step.drift = std::numeric_limits<double>::infinity(); // it moves particles past the drift bound
    }
    step.clear_bodies = resolve_obstacle_contacts(step.drift);
    // Obstacle corners alone, and every body skipped by the obstacle pass as far from obstacles:
    // no corner can be near a body either. Bodies still apart: no pair to look for.
    const bool pairs = mBodyContact && !bodies_still_apart(step.drift);
    if (pairs || (!mContacts.corners.empty() && step.clear_bodies < mBodies.size()) ||
        !mKinematic.corner_end.empty()) {
        resolve_body_contacts(pairs);
    } else {
        mContacts.contacts.clear();
        mLastBodyContacts = 0;
    }
    if (mJoints.active()) after_joint_step(h);
    update_sleep(h);
    mTime += h;
    ++mStepCount;
}

void WorldState::clear_external_forces()
{
    for (const std::uint32_t p : mForcedParticles) {
        mExtFX[p] = 0.0;
        mExtFY[p] = 0.0;
        mForced[p] = 0;
    }
    mForcedParticles.clear();
}

void WorldState::begin_step_call()
{
    mJoints.broken.clear();
    mJoints.torn.clear();
    clear_events();
}

void WorldState::advance(double h)
{
    begin_step_call();
    begin_frame();
    integrate_step(h);
    end_frame();
    clear_external_forces();
    finish_step_call();
}

void WorldState::step()
{
    begin_step_call();
    begin_frame();
    const int n = mSubsteps; // an attachment breaking in a substep changes mSubsteps for the next step
    const double h = mDef.dt / n;
    for (int k = 0; k < n; ++k) integrate_step(h, static_cast<double>(k + 1) / n);
    end_frame();
    clear_external_forces();
    finish_step_call();
}

// Variable stepping: the frame, clamped, in equal steps: the configured substeps, or with auto as
// few as keep every body stable (one when the whole frame is stable, as in the paper).
int WorldState::variable_steps(double frame_seconds)
{
    const double frame = std::min(frame_seconds, mDef.max_frame_seconds);
    const int steps =
        mDef.substeps == auto_substeps ? std::min(stable_substeps(frame), max_auto_substeps) : mDef.substeps;
    const double h = frame / steps;
    begin_frame();
    for (int k = 0; k < steps; ++k) integrate_step(h, static_cast<double>(k + 1) / steps);
    end_frame();
    return steps;
}

int WorldState::fixed_steps(double frame_seconds)
{
    mAccumulator += frame_seconds;
    int fixed_steps = 0, steps = 0;
    while (mAccumulator >= mDef.dt && fixed_steps < mDef.max_steps_per_update) {
        // Pins travel over the first step; the later ones start where it ended.
        const int n = mSubsteps;
        const double h = mDef.dt / n;
        begin_frame();
        for (int k = 0; k < n; ++k) integrate_step(h, static_cast<double>(k + 1) / n);
        end_frame();
        mAccumulator -= mDef.dt;
        ++fixed_steps;
        steps += n;
    }
    // Falling behind: drop whole steps rather than spiral into ever longer updates.
    if (mAccumulator >= mDef.dt) mAccumulator = std::fmod(mAccumulator, mDef.dt);
    return steps;
}

int WorldState::update(double frame_seconds)
{
    begin_step_call();
    if (!(frame_seconds > 0.0)) {
        finish_step_call();
        return 0;
    }
    const int steps =
        mDef.stepping == TimeStepping::variable ? variable_steps(frame_seconds) : fixed_steps(frame_seconds);
    // Forces applied for a frame too short for a fixed step wait for the step that uses them.
    if (steps > 0) clear_external_forces();
    finish_step_call();
    return steps;
}

} // namespace meko
