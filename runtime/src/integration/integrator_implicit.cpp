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
// solved in parallel, each by one thread, so results do not depend on the workers. Bodies joined by
// attachments are solved together, as one system with the attachments' blocks (an attachment is a
// spring between two weighted sums of particles). A pinned particle's velocity is given (its pin's):
// its rows are filtered out of the solve (Baraff and Witkin's constrained CG: a zero preconditioner
// block keeps its dv at 0). Nothing is allocated here: the scratch arrays are sized when bodies or
// attachments are added.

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

// Calls f(p) for every particle of the group's bodies.
template <class F>
void for_group_particles(const std::vector<Body>& bodies, WorldState::ImplicitGroup group, F&& f)
{
    for (const std::uint32_t b : group.bodies) {
        const Body& body = bodies[b];
        for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count; ++p) f(p);
    }
}

// An attachment's relative value sum w_a f[a] - sum w_b f[b] of a field (x and y arrays, stride).
Vec2 relative(const Attachment& a, const double* xs, const double* ys, std::size_t stride)
{
    Vec2 r;
    for (std::uint32_t k = 0; k < a.a.count; ++k)
        r += Vec2{xs[stride * a.a.particle[k]], ys[stride * a.a.particle[k]]} * a.a.weight[k];
    for (std::uint32_t k = 0; k < a.b.count; ++k)
        r -= Vec2{xs[stride * a.b.particle[k]], ys[stride * a.b.particle[k]]} * a.b.weight[k];
    return r;
}

// Adds w f to a's rows and -w f to b's (stride `stride`, offset `out`).
void spread(const Attachment& a, double fx, double fy, double* field, std::size_t stride, std::size_t out)
{
    for (std::uint32_t k = 0; k < a.a.count; ++k) {
        field[stride * a.a.particle[k] + out] += a.a.weight[k] * fx;
        field[stride * a.a.particle[k] + out + 1] += a.a.weight[k] * fy;
    }
    for (std::uint32_t k = 0; k < a.b.count; ++k) {
        field[stride * a.b.particle[k] + out] -= a.b.weight[k] * fx;
        field[stride * a.b.particle[k] + out + 1] -= a.b.weight[k] * fy;
    }
}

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

// Each attachment's block of the group and its part of the right-hand side, as a spring's (a slack
// rope's, and a drag's whose force is at its cap, are zero: their force stays explicit).
void WorldState::assemble_implicit_attachments(ImplicitGroup group, double h)
{
    auto* blocks = reinterpret_cast<SpringBlock*>(mJoints.implicit_blocks.data());
    double* bx = mScratch.cg.data();
    for (const std::uint32_t k : group.attachments) {
        const Attachment& a = mJoints.attachments[k];
        SpringBlock& b = blocks[k];
        b = SpringBlock{};
        const Vec2 d = end_position(a.a) - end_position(a.b);
        const double len = length(d);
        if (!(len > 0.0) || (a.kind == AttachmentKind::rope && len <= a.rest)) continue;
        if (a.capped && attachment_force_now(a) >= a.max_force) continue;
        const double transverse = a.stiffness * std::max(0.0, 1.0 - a.rest / len);
        b.ux = d.x / len;
        b.uy = d.y / len;
        const Vec2 v = relative(a, mVX.data(), mVY.data(), 1);
        const SpringBlock stiffness{b.ux, b.uy, h * h * a.stiffness, h * h * transverse};
        double kx = 0.0, ky = 0.0;
        stiffness.apply(v.x, v.y, kx, ky);
        spread(a, -kx, -ky, bx, 6, 0);
        b.alpha = h * a.damping + h * h * a.stiffness;
        b.beta = h * h * transverse;
    }
}

// out = A d over one group's particles (d and out are particle-strided views into mScratch.cg).
void WorldState::apply_implicit_matrix(ImplicitGroup group, std::size_t d, std::size_t out)
{
    for (const std::uint32_t b : group.bodies) apply_implicit_body(mBodies[b], d, out);
    const auto* blocks = reinterpret_cast<const SpringBlock*>(mJoints.implicit_blocks.data());
    double* cg = mScratch.cg.data();
    for (const std::uint32_t k : group.attachments) {
        const Attachment& a = mJoints.attachments[k];
        const Vec2 r = relative(a, cg + d, cg + d + 1, 6);
        double fx = 0.0, fy = 0.0;
        blocks[k].apply(r.x, r.y, fx, fy);
        spread(a, fx, fy, cg, 6, out);
    }
}

void WorldState::apply_implicit_body(const Body& body, std::size_t d, std::size_t out)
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

// The inverse of each particle's 2x2 diagonal block, m I + sum of its springs' (and attachments',
// times w^2) blocks; zero for a pinned particle, whose dv stays 0 (filtered out of the solve).
void WorldState::invert_implicit_diagonal(ImplicitGroup group)
{
    const auto* blocks = reinterpret_cast<const SpringBlock*>(mScratch.spring_blocks.data());
    double* inv = mScratch.cg_diagonal.data();
    for_group_particles(mBodies, group, [&](std::uint32_t p) {
        inv[3 * p] = mMass[p];
        inv[3 * p + 1] = 0.0;
        inv[3 * p + 2] = mMass[p];
    });
    for (const std::uint32_t index : group.bodies) {
        const Body& body = mBodies[index];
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
    }
    const auto* joint_blocks = reinterpret_cast<const SpringBlock*>(mJoints.implicit_blocks.data());
    for (const std::uint32_t k : group.attachments) {
        const Attachment& a = mJoints.attachments[k];
        const SpringBlock& b = joint_blocks[k];
        for (const JointEnd* end : {&a.a, &a.b}) {
            for (std::uint32_t e = 0; e < end->count; ++e) {
                const std::uint32_t p = end->particle[e];
                const double w2 = end->weight[e] * end->weight[e];
                inv[3 * p] += w2 * (b.beta + (b.alpha - b.beta) * b.ux * b.ux);
                inv[3 * p + 1] += w2 * (b.alpha - b.beta) * b.ux * b.uy;
                inv[3 * p + 2] += w2 * (b.beta + (b.alpha - b.beta) * b.uy * b.uy);
            }
        }
    }
    for_group_particles(mBodies, group, [&](std::uint32_t p) {
        const double a = inv[3 * p], b = inv[3 * p + 1], c = inv[3 * p + 2];
        const double det = a * c - b * b;                  // > 0: the block is positive definite
        const double free = mInvMass[p] > 0.0 ? 1.0 : 0.0; // 0: pinned
        inv[3 * p] = free * c / det;
        inv[3 * p + 1] = -free * b / det;
        inv[3 * p + 2] = free * a / det;
    });
}

// Preconditioned conjugate gradients on one group. mScratch.cg holds, per particle, six doubles:
// the right-hand side then residual r (0, 1), the search direction (2, 3), and A times it, then the
// preconditioned residual z (4, 5); mScratch.dvx/mScratch.dvy hold dv, the starting guess on entry.
void WorldState::solve_implicit_group(ImplicitGroup group)
{
    double* cg = mScratch.cg.data();
    const double* inv = mScratch.cg_diagonal.data();
    const auto each = [&](auto&& f) { for_group_particles(mBodies, group, f); };
    const auto precondition = [&](std::uint32_t p, double& zx, double& zy) {
        zx = inv[3 * p] * cg[6 * p] + inv[3 * p + 1] * cg[6 * p + 1];
        zy = inv[3 * p + 1] * cg[6 * p] + inv[3 * p + 2] * cg[6 * p + 1];
    };
    // r = b - A dv, with dv in the direction slots for one product (a pinned particle's dv is 0:
    // begin_pin_substep sets it, and the solve never moves it).
    double rhs_norm = 0.0;
    each([&](std::uint32_t p) {
        double zx = 0.0, zy = 0.0;
        precondition(p, zx, zy);
        rhs_norm += zx * cg[6 * p] + zy * cg[6 * p + 1];
        cg[6 * p + 2] = mScratch.dvx[p];
        cg[6 * p + 3] = mScratch.dvy[p];
    });
    std::uint32_t particles = 0;
    for (const std::uint32_t b : group.bodies) particles += mBodies[b].particle_count;
    if (!(rhs_norm > 0.0)) {
        each([&](std::uint32_t p) { mScratch.dvx[p] = mScratch.dvy[p] = 0.0; });
        return;
    }
    apply_implicit_matrix(group, 2, 4);
    double rz = 0.0;
    each([&](std::uint32_t p) {
        cg[6 * p] -= cg[6 * p + 4];
        cg[6 * p + 1] -= cg[6 * p + 5];
        double zx = 0.0, zy = 0.0;
        precondition(p, zx, zy);
        cg[6 * p + 2] = zx;
        cg[6 * p + 3] = zy;
        rz += zx * cg[6 * p] + zy * cg[6 * p + 1];
    });
    // Relative to the larger of the right-hand side and the first residual: a warm start far from a
    // small answer must not ask for more digits than the arithmetic holds. In exact arithmetic CG
    // ends within 2n iterations (n particles).
    const double stop = relative_tolerance * relative_tolerance * std::max(rhs_norm, rz);
    const int iterations = std::min(max_iterations, static_cast<int>(4 * particles));
    for (int it = 0; it < iterations && rz > stop; ++it) {
        apply_implicit_matrix(group, 2, 4);
        double pap = 0.0;
        each([&](std::uint32_t p) { pap += cg[6 * p + 2] * cg[6 * p + 4] + cg[6 * p + 3] * cg[6 * p + 5]; });
        if (!(pap > 0.0)) break;
        const double alpha = rz / pap;
        double next_rz = 0.0;
        each([&](std::uint32_t p) {
            mScratch.dvx[p] += alpha * cg[6 * p + 2];
            mScratch.dvy[p] += alpha * cg[6 * p + 3];
            cg[6 * p] -= alpha * cg[6 * p + 4];
            cg[6 * p + 1] -= alpha * cg[6 * p + 5];
            double zx = 0.0, zy = 0.0;
            precondition(p, zx, zy);
            next_rz += zx * cg[6 * p] + zy * cg[6 * p + 1];
            cg[6 * p + 4] = zx; // A p is used up: its slots keep z for the direction update
            cg[6 * p + 5] = zy;
        });
        const double beta = next_rz / rz;
        rz = next_rz;
        each([&](std::uint32_t p) {
            cg[6 * p + 2] = cg[6 * p + 4] + beta * cg[6 * p + 2];
            cg[6 * p + 3] = cg[6 * p + 5] + beta * cg[6 * p + 3];
        });
    }
    if (!group.attachments.empty()) keep_momentum(group);
}

// The solve stops at a tolerance, and its residual r = b - A dv need not sum to zero: the momentum
// change would then differ from h sum f. A uniform dv change c has A c = M c (springs, gas and
// attachments only resist relative motion), so adding c = sum r / sum m makes the residual sum
// vanish, and momentum change is h times the net force to rounding. Not with a pinned particle,
// whose dv is given. Done for joined bodies, whose attachments' momentum exchange it keeps exact (a
// lone body's solve is what it was before attachments: its cost unchanged).
void WorldState::keep_momentum(ImplicitGroup group)
{
    const double* cg = mScratch.cg.data();
    double rx = 0.0, ry = 0.0, mass = 0.0;
    bool pinned = false;
    for_group_particles(mBodies, group, [&](std::uint32_t p) {
        rx += cg[6 * p];
        ry += cg[6 * p + 1];
        mass += mMass[p];
        pinned = pinned || !(mInvMass[p] > 0.0);
    });
    if (pinned || !(mass > 0.0)) return;
    const double cx = rx / mass, cy = ry / mass;
    for_group_particles(mBodies, group, [&](std::uint32_t p) {
        mScratch.dvx[p] += cx;
        mScratch.dvy[p] += cy;
    });
}

void WorldState::integrate_implicit_group(ImplicitGroup group, double h)
{
    for (const std::uint32_t b : group.bodies) {
        assemble_implicit(mBodies[b], h);
        if (mBodies[b].model.pressure > 0.0) assemble_implicit_pressure(b, h);
    }
    if (!group.attachments.empty()) assemble_implicit_attachments(group, h);
    invert_implicit_diagonal(group);
    solve_implicit_group(group);
    for_group_particles(mBodies, group, [&](std::uint32_t p) {
        mScratch.x0[p] = mX[p];
        mScratch.y0[p] = mY[p];
        mVX[p] += mScratch.dvx[p];
        mVY[p] += mScratch.dvy[p];
        mX[p] += h * mVX[p];
        mY[p] += h * mVY[p];
    });
}

// Each group by one thread: every body alone without attachments, else the joined groups.
void WorldState::integrate_implicit_euler(double h)
{
    evaluate(mX.data(), mY.data(), mVX.data(),
             mVY.data()); // f at the step's start, into mScratch.ax, mScratch.ay
    if (mJoints.attachments.empty()) {
        mPool->parallel_for(mBodies.size(), 1, [&](std::size_t begin, std::size_t end, unsigned) {
            for (std::size_t b = begin; b < end; ++b) {
                if (mSleep.asleep[b]) continue;
                const auto index = static_cast<std::uint32_t>(b);
                integrate_implicit_group({std::span(&index, 1), {}}, h);
            }
        });
        return;
    }
    if (mJoints.groups_stale) group_joined_bodies();
    const JointState& j = mJoints;
    mPool->parallel_for(j.group_start.size() - 1, 1, [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t g = begin; g < end; ++g) {
            const std::span<const std::uint32_t> bodies(j.group_bodies.data() + j.group_start[g],
                                                        j.group_start[g + 1] - j.group_start[g]);
            if (mSleep.asleep[bodies.front()]) continue; // joined bodies sleep together
            const std::span<const std::uint32_t> attachments(
                j.group_attachments.data() + j.attachment_start[g],
                j.attachment_start[g + 1] - j.attachment_start[g]);
            integrate_implicit_group({bodies, attachments}, h);
        }
    });
}

} // namespace meko
