// Attachment forces (added to the spring forces in every evaluation, so that every explicit
// integrator and implicit-euler's right-hand side see them), breaking, what attachments add to each
// body's stable step, and the joined bodies' sleep islands.
//
// An attachment between ends a and b, each a weighted sum of particles (or a world point), pulls
// along u = (p_a - p_b) / |p_a - p_b| with f = -k (L - rest) - c (v_a - v_b).u (0 for a slack
// rope; capped at max_force for a drag), f w_k u on each particle of a, -f w_k u on each of b.
// Serial, in attachment order after the parallel force passes: results do not depend on workers.

#include <algorithm>
#include <cmath>

#include "world/world_state.hpp"

namespace meko {
namespace {

struct EndMotion {
    Vec2 p, v;
};

EndMotion end_motion(const JointEnd& end, const double* x, const double* y, const double* vx,
                     const double* vy)
{
    if (end.count == 0) return {end.point, {}};
    EndMotion m;
    for (std::uint32_t k = 0; k < end.count; ++k) {
        const std::uint32_t p = end.particle[k];
        const double w = end.weight[k];
        m.p += Vec2{x[p], y[p]} * w;
        m.v += Vec2{vx[p], vy[p]} * w;
    }
    return m;
}

// The force along u on end a (positive: pushes the ends apart), and u.
double attachment_pull(const Attachment& a, const EndMotion& ea, const EndMotion& eb, Vec2& u)
{
    const Vec2 d = ea.p - eb.p;
    const double len = length(d);
    u = {};
    if (!(len > 0.0)) return 0.0;
    if (a.kind == AttachmentKind::rope && len <= a.rest) return 0.0;
    u = d / len;
    const double f = -a.stiffness * (len - a.rest) - a.damping * dot(ea.v - eb.v, u);
    return a.capped ? std::clamp(f, -a.max_force, a.max_force) : f;
}

// sum w^2 / m over an end's particles: its inverse mass as seen along the attachment.
double end_inverse_mass(const JointEnd& end, const std::vector<double>& mass)
{
    double w = 0.0;
    for (std::uint32_t k = 0; k < end.count; ++k) w += end.weight[k] * end.weight[k] / mass[end.particle[k]];
    return w;
}

} // namespace

void WorldState::add_attachment_forces(const double* x, const double* y, const double* vx, const double* vy)
{
    double* ax = mScratch.ax.data();
    double* ay = mScratch.ay.data();
    const auto push = [&](const JointEnd& end, Vec2 force) {
        for (std::uint32_t k = 0; k < end.count; ++k) {
            const std::uint32_t p = end.particle[k];
            const Vec2 f = force * end.weight[k];
            mFX[p] += f.x;
            mFY[p] += f.y;
            ax[p] += f.x * mInvMass[p];
            ay[p] += f.y * mInvMass[p];
        }
    };
    for (const Attachment& a : mJoints.attachments) {
        Vec2 u;
        const double f = attachment_pull(a, end_motion(a.a, x, y, vx, vy), end_motion(a.b, x, y, vx, vy), u);
        push(a.a, u * f);
        push(a.b, u * -f);
    }
    for (const Pin& pin : mJoints.pins) { // no gravity either: it moves at its pin's velocity
        ax[pin.particle] = 0.0;
        ay[pin.particle] = 0.0;
    }
}

double WorldState::attachment_force_now(const Attachment& a) const
{
    Vec2 u;
    const EndMotion ea = end_motion(a.a, mX.data(), mY.data(), mVX.data(), mVY.data());
    const EndMotion eb = end_motion(a.b, mX.data(), mY.data(), mVX.data(), mVY.data());
    return std::abs(attachment_pull(a, ea, eb, u));
}

// After an integrator step: each attachment's force at the new state; those above their maximum
// break (drags are capped instead).
void WorldState::break_attachments()
{
    for (std::size_t k = mJoints.attachments.size(); k-- > 0;) {
        Attachment& a = mJoints.attachments[k];
        a.force = attachment_force_now(a);
        if (a.capped || !(a.force > a.max_force)) continue;
        mJoints.broken.push_back({a.id, a.force});
        destroy_attachment(static_cast<std::uint32_t>(k));
    }
}

// Block Gershgorin on M^-1/2 K M^-1/2 with the bodies as blocks: an attachment adds at most
// k (W_a + sqrt(W_a W_b)) to the largest eigenvalue of body a's block row (W: an end's sum w^2/m),
// and the same with c to its damping (docs/runtime.md, "Stable steps").
void WorldState::count_attachment_stiffness()
{
    StabilityState& s = mStability;
    std::fill(s.joint_omega2.begin(), s.joint_omega2.end(), 0.0);
    std::fill(s.joint_damping.begin(), s.joint_damping.end(), 0.0);
    for (const Attachment& a : mJoints.attachments) {
        const double wa = end_inverse_mass(a.a, mMass), wb = end_inverse_mass(a.b, mMass);
        const double shared = std::sqrt(wa * wb);
        if (a.a.count > 0) {
            s.joint_omega2[a.a.body] += a.stiffness * (wa + shared);
            s.joint_damping[a.a.body] += a.damping * (wa + shared);
        }
        if (a.b.count > 0) {
            s.joint_omega2[a.b.body] += a.stiffness * (wb + shared);
            s.joint_damping[a.b.body] += a.damping * (wb + shared);
        }
    }
    for (std::uint32_t b = 0; b < mBodies.size(); ++b) set_stable_steps(b);
}

// Sleep islands: bodies joined by an attachment sleep and wake together.
void WorldState::wake_attached_bodies()
{
    for (const Attachment& a : mJoints.attachments) {
        if (a.a.count == 0 || a.b.count == 0) continue;
        const std::uint32_t ba = a.a.body, bb = a.b.body;
        if (mSleep.asleep[ba] != mSleep.asleep[bb]) wake_island(mSleep.asleep[ba] ? ba : bb);
        const std::uint32_t ra = island_root(ba), rb = island_root(bb);
        if (ra != rb) mSleep.island[std::max(ra, rb)] = std::min(ra, rb);
    }
}

// What the joints do once an integrator step and its contacts are done.
void WorldState::after_joint_step(double h)
{
    if (!mJoints.pins.empty()) hold_pins();
    if (!mJoints.attachments.empty()) break_attachments();
    for (const std::uint32_t body : mJoints.tearing_bodies) {
        if (!mSleep.asleep[body]) tear_body(body);
    }
    for (const PlasticBody& plastic : mJoints.plastic_bodies) {
        if (!mSleep.asleep[plastic.body]) yield_body(plastic, h);
    }
}

} // namespace meko
