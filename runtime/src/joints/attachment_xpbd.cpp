// xpbd: attachments as constraints, after each body's springs (integrator_xpbd.cpp), with the same
// update as a spring: for ends a and b (weights w, inverse masses 1/m, so W = sum w^2 / m),
//
//   dlambda = -(k h^2 C + c h u.(dp_a - dp_b)) / ((k h^2 + c h) W + 1),
//   dp_i += w_i dlambda u / m_i on a's particles, -= on b's,
//
// C = L - rest (a slack rope is skipped), a drag's impulse capped at max_force h^2. Pinned particles
// have 1/m = 0 and are not moved. Serial, in attachment order.

#include <algorithm>
#include <cmath>

#include "world/world_state.hpp"

namespace meko {

void WorldState::project_xpbd_attachments(double h)
{
    double* dx = mScratch.sx.data();
    double* dy = mScratch.sy.data();
    const auto predicted = [&](const JointEnd& end, Vec2& position, Vec2& moved, double& inverse_mass) {
        position = end.point;
        moved = {};
        inverse_mass = 0.0;
        if (end.count > 0) position = {};
        for (std::uint32_t k = 0; k < end.count; ++k) {
            const std::uint32_t p = end.particle[k];
            const double w = end.weight[k];
            position += Vec2{mX[p] + dx[p], mY[p] + dy[p]} * w;
            moved += Vec2{dx[p], dy[p]} * w;
            inverse_mass += w * w * mInvMass[p];
        }
    };
    const auto shift = [&](const JointEnd& end, Vec2 impulse) {
        for (std::uint32_t k = 0; k < end.count; ++k) {
            const std::uint32_t p = end.particle[k];
            dx[p] += end.weight[k] * mInvMass[p] * impulse.x;
            dy[p] += end.weight[k] * mInvMass[p] * impulse.y;
        }
    };
    for (const Attachment& a : mJoints.attachments) {
        const JointEnd& body_end = a.a.count > 0 ? a.a : a.b;
        if (mSleep.asleep[body_end.body]) continue;
        Vec2 pa, pb, ma, mb;
        double wa = 0.0, wb = 0.0;
        predicted(a.a, pa, ma, wa);
        predicted(a.b, pb, mb, wb);
        const Vec2 d = pa - pb;
        const double len = length(d), weight = wa + wb;
        if (!(len > 0.0) || !(weight > 0.0)) continue;
        const double stretch = len - a.rest;
        if (a.kind == AttachmentKind::rope && stretch <= 0.0) continue;
        const Vec2 u = d / len;
        const double kh2 = a.stiffness * h * h, ch = a.damping * h;
        double dlambda = -(kh2 * stretch + ch * dot(u, ma - mb)) / ((kh2 + ch) * weight + 1.0);
        if (a.capped) dlambda = std::clamp(dlambda, -a.max_force * h * h, a.max_force * h * h);
        shift(a.a, u * dlambda);
        shift(a.b, u * -dlambda);
    }
}

} // namespace meko
