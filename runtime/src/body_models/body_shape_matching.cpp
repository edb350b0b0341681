// Shape matching (Mueller, Heidelberger, Teschner, Gross, "Meshless Deformations Based on Shape
// Matching", SIGGRAPH 2005), after the integrator's step and before contacts.
//
// With rest offsets q_i (rest positions about the rest centre of mass) and current positions x_i,
// centre c = sum m x / M, the moment matrix A_pq = sum m_i (x_i - c) q_i^T. Its rotation part R,
// the rotation closest to A_pq, is in 2D the rotation by atan2(A_yx - A_xy, A_xx + A_yy): exact,
// and defined for a collapsed or inverted body (a reflection is never chosen, so an inverted body
// is pulled back the right way out). The linear fit A = A_pq A_qq^-1, A_qq = sum m q q^T, scaled to
// determinant 1 so that it keeps the area, blends in for squash and stretch (Mueller's beta):
//
//   T = beta A + (1 - beta) R,   goal g_i = c + T q_i,   x_i += alpha (g_i - x_i),
//   v_i += alpha (g_i - x_i) / h.
//
// alpha is the fraction of the way to the goal per step. Mueller's alpha at 60 Hz is
// BodyModel::shape_stiffness s; at other steps h the pull keeps the same stiffness per kilogram,
// k = s / ((1 - s) h60^2), through XPBD's compliance (Macklin et al. 2016):
// alpha = k h^2 / (1 + k h^2). So a body oscillates about its goal at omega^2 = k whatever the
// substep count (a fixed alpha per step would make it stiffer the smaller the step), alpha never
// exceeds 1, and s = 1 snaps to the goal at every step. Goals move particles only toward a fitted
// copy of the rest shape, so the method is stable at any step (Mueller's result), and the momentum
// of the body is kept (sum m (g - x) = 0: the goal's centre is the particles' centre).

#include <algorithm>
#include <cmath>

#include "body_models/body_models.hpp"
#include "world/task_pool.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

constexpr double reference_step = 1.0 / 60.0; // s: shape_stiffness is the pull per step this long

struct Matrix2 {
    double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;
};

Matrix2 rotation_of(const Matrix2& apq)
{
    const double angle = std::atan2(apq.yx - apq.xy, apq.xx + apq.yy);
    const double c = std::cos(angle), s = std::sin(angle);
    return {c, -s, s, c};
}

// The goal's linear map: the rotation of A_pq, blended with its area-keeping linear fit by beta.
Matrix2 goal_map(const Matrix2& apq, double aqq_xx, double aqq_xy, double aqq_yy, double beta)
{
    const Matrix2 rotation = rotation_of(apq);
    if (!(beta > 0.0)) return rotation;
    const Matrix2 linear{apq.xx * aqq_xx + apq.xy * aqq_xy, apq.xx * aqq_xy + apq.xy * aqq_yy,
                         apq.yx * aqq_xx + apq.yy * aqq_xy, apq.yx * aqq_xy + apq.yy * aqq_yy};
    const double det = linear.xx * linear.yy - linear.xy * linear.yx;
    // An inverted or flattened fit has no area-keeping scale: the rotation alone is the goal.
    if (!(det > 1e-12)) return rotation;
    const double keep = beta / std::sqrt(det);
    return {keep * linear.xx + (1.0 - beta) * rotation.xx, keep * linear.xy + (1.0 - beta) * rotation.xy,
            keep * linear.yx + (1.0 - beta) * rotation.yx, keep * linear.yy + (1.0 - beta) * rotation.yy};
}

} // namespace

double shape_pull_per_step(double shape_stiffness, double h)
{
    if (!(shape_stiffness > 0.0)) return 0.0;
    if (shape_stiffness >= 1.0) return 1.0;
    const double s = shape_stiffness, h2 = h * h;
    return s * h2 / ((1.0 - s) * reference_step * reference_step + s * h2);
}

void WorldState::add_body_models(std::span<const Vec2> rest)
{
    const auto index = static_cast<std::uint32_t>(mBodies.size() - 1);
    const Body& body = mBodies.back();
    if (body.model.pressure > 0.0) mModels.pressure_bodies.push_back(index);
    if (!(body.model.shape_stiffness > 0.0)) return;
    ShapeMatch match;
    match.body = index;
    match.first_rest = static_cast<std::uint32_t>(mModels.shape_rest_x.size());
    double xx = 0.0, xy = 0.0, yy = 0.0;
    for (std::uint32_t k = 0; k < body.particle_count; ++k) {
        const double m = mMass[body.first_particle + k];
        mModels.shape_rest_x.push_back(rest[k].x);
        mModels.shape_rest_y.push_back(rest[k].y);
        xx += m * rest[k].x * rest[k].x;
        xy += m * rest[k].x * rest[k].y;
        yy += m * rest[k].y * rest[k].y;
    }
    const double det = xx * yy - xy * xy; // > 0: a valid asset's hull has area
    match.aqq_xx = yy / det;
    match.aqq_xy = -xy / det;
    match.aqq_yy = xx / det;
    mModels.shape_matches.push_back(match);
}

void WorldState::match_shape(const ShapeMatch& match, double h)
{
    const Body& body = mBodies[match.body];
    const std::uint32_t n = body.particle_count;
    const double* __restrict mass = mMass.data() + body.first_particle;
    double* __restrict x = mX.data() + body.first_particle;
    double* __restrict y = mY.data() + body.first_particle;
    double* __restrict vx = mVX.data() + body.first_particle;
    double* __restrict vy = mVY.data() + body.first_particle;
    const double* __restrict qx = mModels.shape_rest_x.data() + match.first_rest;
    const double* __restrict qy = mModels.shape_rest_y.data() + match.first_rest;
    // One pass for the centre and the moment matrix. As sum m q = 0, A_pq = sum m (x - o) q^T for any
    // origin o: the first particle, so that far from the origin no digits are lost.
    const double ox = x[0], oy = y[0];
    double sx = 0.0, sy = 0.0;
    Matrix2 apq;
    for (std::uint32_t k = 0; k < n; ++k) {
        const double rx = x[k] - ox, ry = y[k] - oy, mqx = mass[k] * qx[k], mqy = mass[k] * qy[k];
        sx += mass[k] * rx;
        sy += mass[k] * ry;
        apq.xx += rx * mqx;
        apq.xy += rx * mqy;
        apq.yx += ry * mqx;
        apq.yy += ry * mqy;
    }
    const Matrix2 goal = goal_map(apq, match.aqq_xx, match.aqq_xy, match.aqq_yy, body.model.shape_linear);
    const double alpha = shape_pull_per_step(body.model.shape_stiffness, h), per_h = 1.0 / h;
    const double cx = sx / body.mass, cy = sy / body.mass; // the centre, about o
    for (std::uint32_t k = 0; k < n; ++k) {
        const double dx = alpha * (cx + goal.xx * qx[k] + goal.xy * qy[k] - (x[k] - ox));
        const double dy = alpha * (cy + goal.yx * qx[k] + goal.yy * qy[k] - (y[k] - oy));
        x[k] += dx;
        y[k] += dy;
        vx[k] += dx * per_h;
        vy[k] += dy * per_h;
    }
}

// Plasticity (joints/plasticity.cpp) on a matched body: each rest offset q_i moves toward where its
// particle is in the body's frame, p_i = R^T (x_i - c), by the part of |p_i - q_i| beyond the yield
// (measured against the body's size, sqrt of its rest area), at most `limit` times that size from
// where it started; then the offsets are centred again and A_qq^-1 follows.
void WorldState::yield_shape(const PlasticBody& plastic, double h)
{
    const auto match = std::find_if(mModels.shape_matches.begin(), mModels.shape_matches.end(),
                                    [&](const ShapeMatch& m) { return m.body == plastic.body; });
    if (match == mModels.shape_matches.end()) return;
    const Body& body = mBodies[plastic.body];
    const Plasticity& rule = body.plasticity;
    const std::uint32_t n = body.particle_count, first = body.first_particle;
    double* qx = mModels.shape_rest_x.data() + match->first_rest;
    double* qy = mModels.shape_rest_y.data() + match->first_rest;
    const double* q0x = mJoints.shape_rest0_x.data() + plastic.first_shape;
    const double* q0y = mJoints.shape_rest0_y.data() + plastic.first_shape;
    const Vec2 c = center_of_mass(plastic.body);
    Matrix2 apq;
    for (std::uint32_t k = 0; k < n; ++k) {
        const double rx = mX[first + k] - c.x, ry = mY[first + k] - c.y, m = mMass[first + k];
        apq.xx += m * rx * qx[k];
        apq.xy += m * rx * qy[k];
        apq.yx += m * ry * qx[k];
        apq.yy += m * ry * qy[k];
    }
    const Matrix2 r = rotation_of(apq);
    const double size = std::sqrt(std::abs(body.rest_area)), rate = std::min(1.0, rule.creep * h);
    bool moved = false;
    for (std::uint32_t k = 0; k < n; ++k) {
        const double rx = mX[first + k] - c.x, ry = mY[first + k] - c.y;
        const Vec2 d{r.xx * rx + r.yx * ry - qx[k], r.xy * rx + r.yy * ry - qy[k]}; // R^T (x - c) - q
        const double strain = length(d) / size;
        if (!(strain > rule.yield_strain)) continue;
        Vec2 q = Vec2{qx[k], qy[k]} + d * (rate * (1.0 - rule.yield_strain / strain));
        const Vec2 from{q0x[k], q0y[k]};
        const double travelled = length(q - from), most = rule.limit * size;
        if (travelled > most) q = from + (q - from) * (most / travelled);
        qx[k] = q.x;
        qy[k] = q.y;
        moved = true;
    }
    if (moved) set_shape_moments(*match);
}

// Centres a matched body's rest offsets on its centre of mass and sets A_qq^-1 from them.
void WorldState::set_shape_moments(ShapeMatch& match)
{
    const Body& body = mBodies[match.body];
    double* qx = mModels.shape_rest_x.data() + match.first_rest;
    double* qy = mModels.shape_rest_y.data() + match.first_rest;
    const double* mass = mMass.data() + body.first_particle;
    double cx = 0.0, cy = 0.0;
    for (std::uint32_t k = 0; k < body.particle_count; ++k) {
        cx += mass[k] * qx[k];
        cy += mass[k] * qy[k];
    }
    cx /= body.mass;
    cy /= body.mass;
    double xx = 0.0, xy = 0.0, yy = 0.0;
    for (std::uint32_t k = 0; k < body.particle_count; ++k) {
        qx[k] -= cx;
        qy[k] -= cy;
        xx += mass[k] * qx[k] * qx[k];
        xy += mass[k] * qx[k] * qy[k];
        yy += mass[k] * qy[k] * qy[k];
    }
    const double det = xx * yy - xy * xy;
    if (!(det > 0.0)) return; // a rest shape without area keeps its last moments
    match.aqq_xx = yy / det;
    match.aqq_xy = -xy / det;
    match.aqq_yy = xx / det;
}

void WorldState::match_shapes(double h)
{
    mPool->parallel_for(mModels.shape_matches.size(), 1, [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t k = begin; k < end; ++k) {
            if (!mSleep.asleep[mModels.shape_matches[k].body]) match_shape(mModels.shape_matches[k], h);
        }
    });
}

} // namespace meko
