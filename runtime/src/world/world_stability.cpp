// Each body's largest stable step and the substeps the world takes (WorldDef::substeps).

#include <algorithm>
#include <cmath>
#include <limits>

#include "body_models/body_models.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

constexpr double unbounded = std::numeric_limits<double>::infinity();

using LimitingMode = WorldState::LimitingMode;

// An upper bound on the largest eigenvalues of M^-1 K and M^-1 C (Gershgorin's row sums of
// M^-1 K: each spring adds k |u_r| (|u_x| + |u_y|) / m to its two rows at each end), for assets
// that do not record their limiting mode (written by hand or before version 1.1). It can
// overestimate by about 2x: the step it allows is safe, not the largest.
LimitingMode bounded_mode(const Asset& asset, bool stretch_limit)
{
    std::vector<double> stiffness_row(2 * asset.positions.size(), 0.0);
    std::vector<double> damping_row(stiffness_row.size(), 0.0);
    for (const AssetSpring& s : asset.springs) {
        const Vec2 d = asset.positions[s.i] - asset.positions[s.j];
        const double len = length(d);
        if (!(len > 0.0)) continue;
        const double ux = std::abs(d.x) / len, uy = std::abs(d.y) / len;
        const double k = stretch_limit ? std::max(s.stiffness, s.stretch_stiffness) : s.stiffness;
        const double c = stretch_limit ? std::max(s.damping, s.stretch_damping) : s.damping;
        for (const std::uint32_t p : {s.i, s.j}) {
            stiffness_row[2 * p] += 2.0 * k * ux * (ux + uy);
            stiffness_row[2 * p + 1] += 2.0 * k * uy * (ux + uy);
            damping_row[2 * p] += 2.0 * c * ux * (ux + uy);
            damping_row[2 * p + 1] += 2.0 * c * uy * (ux + uy);
        }
    }
    LimitingMode mode;
    for (std::size_t r = 0; r < stiffness_row.size(); ++r) {
        mode.omega2 = std::max(mode.omega2, stiffness_row[r] / asset.masses[r / 2]);
        mode.damping = std::max(mode.damping, damping_row[r] / asset.masses[r / 2]);
    }
    return mode;
}

// How much stiffer (and more damped) a body is with stretch limiting on than its asset was baked.
LimitingMode stretch_factors(const Asset& asset)
{
    LimitingMode factor{1.0, 1.0};
    for (const AssetSpring& s : asset.springs) {
        if (s.stiffness > 0.0) factor.omega2 = std::max(factor.omega2, s.stretch_stiffness / s.stiffness);
        if (s.damping > 0.0) factor.damping = std::max(factor.damping, s.stretch_damping / s.damping);
    }
    return factor;
}

} // namespace

// A body's limiting mode after its scales and gas: {0, 0} when nothing limits its step.
LimitingMode WorldState::body_mode(const Asset& asset, const BodyDef& def, bool stretch_limit) const
{
    if (asset.springs.empty() && !(def.pressure.value_or(asset.model.pressure) > 0.0)) return {};
    const QualityMetrics& m = asset.metrics;
    const bool recorded = m.critical_omega2 > 0.0 || m.critical_damping > 0.0;
    LimitingMode mode =
        recorded ? LimitingMode{m.critical_omega2, m.critical_damping} : bounded_mode(asset, stretch_limit);
    if (recorded && stretch_limit && (asset.features & feature::stretch_limit) == 0) {
        const LimitingMode factor = stretch_factors(asset);
        mode.omega2 *= factor.omega2;
        mode.damping *= factor.damping;
    }
    // Scale changes lengths, not masses or coefficients: M^-1 K depends on directions only. The gas
    // adds its own stiffness (bounded by the sum: lambda_max(A + B) <= lambda_max(A) + lambda_max(B)).
    const double gas = pressure_omega2(asset, def.scale, def.pressure.value_or(asset.model.pressure));
    return {mode.omega2 * def.stiffness_scale + gas, mode.damping * def.damping_scale};
}

// A body's stable steps from its mode and what its attachments add (attachment_forces.cpp).
void WorldState::set_stable_steps(std::uint32_t body)
{
    StabilityState& s = mStability;
    // With attachments the limiting mode's damping lies between theirs alone and the sum: damping
    // shortens the stable step of some integrators and lengthens forward Euler's, so take the worse.
    const double omega2 = s.omega2[body] + s.joint_omega2[body];
    const double damping = s.damping[body] + s.joint_damping[body];
    const bool joined = s.joint_omega2[body] > 0.0 || s.joint_damping[body] > 0.0;
    const auto step = [&](Integrator integrator) {
        const double summed = meko::stable_step(integrator, omega2, damping);
        return joined ? std::min(summed, meko::stable_step(integrator, omega2, s.joint_damping[body]))
                      : summed;
    };
    s.stable_step[body] = step(mDef.integrator);
    s.auto_step[body] =
        mDef.integrator == Integrator::xpbd ? step(Integrator::symplectic_euler) : s.stable_step[body];
}

int WorldState::stable_substeps(double step) const
{
    if (!(mStability.shortest_auto_step < unbounded)) return 1;
    const double allowed = substep_margin * mStability.shortest_auto_step;
    const double needed = std::ceil(step / allowed);
    return needed > static_cast<double>(max_auto_substeps) ? max_auto_substeps + 1
                                                           : std::max(1, static_cast<int>(needed));
}

void WorldState::choose_substeps()
{
    mStability.shortest_stable_step = mStability.shortest_auto_step = unbounded;
    for (const double h : mStability.stable_step)
        mStability.shortest_stable_step = std::min(mStability.shortest_stable_step, h);
    // xpbd's bodies hold their shape at the explicit resolution: Macklin et al.'s small steps.
    for (const double h : mStability.auto_step)
        mStability.shortest_auto_step = std::min(mStability.shortest_auto_step, h);
    if (mDef.substeps != auto_substeps) {
        mSubsteps = mDef.substeps;
        return;
    }
    mSubsteps = std::min(stable_substeps(mDef.dt), max_auto_substeps);
}

std::optional<StabilityWarning> WorldState::stability_warning() const
{
    const double step = mDef.dt / mSubsteps;
    if (!(mStability.shortest_stable_step < step)) return std::nullopt;
    const auto shortest = std::min_element(mStability.stable_step.begin(), mStability.stable_step.end());
    StabilityWarning warning;
    warning.body = mBodies[static_cast<std::size_t>(shortest - mStability.stable_step.begin())].id;
    warning.stable_step = *shortest;
    warning.step = step;
    warning.substeps_needed = stable_substeps(mDef.dt);
    return warning;
}

} // namespace meko
