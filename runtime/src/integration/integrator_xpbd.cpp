// xpbd: extended position-based dynamics with one iteration per substep (Macklin, Storey, Lu,
// Terdiman, Chentanez, Jeschke, Mueller, "Small Steps in Physics Simulation", 2019). Each
// integrator step of h: predict the displacement dp = h v + h^2 a (gravity and external forces),
// then once over the body's springs in order (Gauss-Seidel) move both ends along the spring u by
//
//   dlambda = -(k h^2 C + c h u.(dp_i - dp_j)) / ((k h^2 + c h)(w_i + w_j) + 1),
//   dp_i += w_i dlambda u,  dp_j -= w_j dlambda u,
//
// the XPBD update with compliance 1/k and damping c (multiplied through by k h^2, so that a spring
// with no stiffness is a pure damper), C = |p_i - p_j| - L the spring's stretch, w = 1/m. Finally
// x += dp and v = dp / h. The solve works on the displacements dp, not on absolute positions:
// velocities come out of dp without the cancellation of (x_new - x_old) / h far from the origin
// (Catto's "solve on deltas" in Solver2D). Bodies are solved in parallel, each by one thread.

#include <cmath>

#include "world/task_pool.hpp"
#include "world/world_state.hpp"

namespace meko {

void WorldState::project_xpbd_springs(const Body& body, double h)
{
    double* dx = mScratch.sx.data();
    double* dy = mScratch.sy.data();
    for (std::uint32_t s = body.first_spring; s < body.first_spring + body.spring_count; ++s) {
        const std::uint32_t i = mSpringI[s], j = mSpringJ[s];
        const double ddx = dx[i] - dx[j], ddy = dy[i] - dy[j];
        const double ex = (mX[i] - mX[j]) + ddx, ey = (mY[i] - mY[j]) + ddy;
        const double len = std::sqrt(ex * ex + ey * ey);
        if (!(len > 0.0)) continue;
        const double ux = ex / len, uy = ey / len;
        const double stretch = len - mRest[s];
        const bool stretched = body.stretch_limit && stretch > 0.0;
        const std::uint32_t limited = body.first_stretch + (s - body.first_spring);
        const double k = stretched ? mStretchStiffness[limited] : mStiffness[s];
        const double c = stretched ? mStretchDamping[limited] : mDamping[s];
        const double wi = mInvMass[i], wj = mInvMass[j];
        const double kh2 = k * h * h, ch = c * h;
        const double dlambda = -(kh2 * stretch + ch * (ux * ddx + uy * ddy)) / ((kh2 + ch) * (wi + wj) + 1.0);
        dx[i] += wi * dlambda * ux;
        dy[i] += wi * dlambda * uy;
        dx[j] -= wj * dlambda * ux;
        dy[j] -= wj * dlambda * uy;
    }
}

// The predicted displacement of a body's particles: h (v + h a), a = gravity + external / m.
void WorldState::predict_xpbd(const Body& body, double h)
{
    const double gx = mDef.gravity.x, gy = mDef.gravity.y;
    const bool external = !mForcedParticles.empty();
    const std::uint32_t first = body.first_particle, last = first + body.particle_count;
    for (std::uint32_t p = first; p < last; ++p) {
        const double ax = gx + (external ? mExtFX[p] * mInvMass[p] : 0.0);
        const double ay = gy + (external ? mExtFY[p] * mInvMass[p] : 0.0);
        mScratch.sx[p] = h * (mVX[p] + h * ax);
        mScratch.sy[p] = h * (mVY[p] + h * ay);
    }
}

void WorldState::project_xpbd_body(const Body& body, double h)
{
    project_xpbd_springs(body, h);
    if (body.model.pressure > 0.0) project_xpbd_pressure(body, h);
}

// x += dp, v = dp / h.
void WorldState::finish_xpbd(const Body& body, double h)
{
    const std::uint32_t first = body.first_particle, last = first + body.particle_count;
    for (std::uint32_t p = first; p < last; ++p) {
        mScratch.x0[p] = mX[p];
        mScratch.y0[p] = mY[p];
        mX[p] += mScratch.sx[p];
        mY[p] += mScratch.sy[p];
        mVX[p] = mScratch.sx[p] / h;
        mVY[p] = mScratch.sy[p] / h;
    }
}

template <class Pass>
void WorldState::for_awake_bodies(Pass&& pass)
{
    mPool->parallel_for(mBodies.size(), 1, [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t b = begin; b < end; ++b) {
            if (!mSleep.asleep[b]) pass(mBodies[b]);
        }
    });
}

// Each body by one thread. With attachments or pins, in three passes: predict and project each body,
// then (serially) pinned particles to their targets and the attachments as constraints, then finish.
void WorldState::integrate_xpbd(double h)
{
    if (!mJoints.any()) {
        for_awake_bodies([&](const Body& body) {
            predict_xpbd(body, h);
            project_xpbd_body(body, h);
            finish_xpbd(body, h);
        });
        return;
    }
    for_awake_bodies([&](const Body& body) { predict_xpbd(body, h); });
    for (const Pin& pin : mJoints.pins) { // moved by its velocity alone, which reaches the target
        mScratch.sx[pin.particle] = h * mVX[pin.particle];
        mScratch.sy[pin.particle] = h * mVY[pin.particle];
    }
    for_awake_bodies([&](const Body& body) { project_xpbd_body(body, h); });
    project_xpbd_attachments(h);
    for_awake_bodies([&](const Body& body) { finish_xpbd(body, h); });
}

} // namespace meko
