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

#include <cmath>

#include "body_models.hpp"
#include "meko/world.hpp"
#include "task_pool.hpp"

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

} // namespace

double shape_pull_per_step(double shape_stiffness, double h)
{
    if (!(shape_stiffness > 0.0)) return 0.0;
    if (shape_stiffness >= 1.0) return 1.0;
    const double s = shape_stiffness, h2 = h * h;
    return s * h2 / ((1.0 - s) * reference_step * reference_step + s * h2);
}

void World::add_body_models(std::span<const Vec2> rest)
{
    const auto index = static_cast<std::uint32_t>(mBodies.size() - 1);
    const Body& body = mBodies.back();
    if (body.model.pressure > 0.0) mPressureBodies.push_back(index);
    mGasStiffness.resize(mBodies.size(), 0.0);
    mAreaGradX.resize(mHull.size(), 0.0);
    mAreaGradY.resize(mHull.size(), 0.0);
    if (!(body.model.shape_stiffness > 0.0)) return;
    ShapeMatch match;
    match.body = index;
    match.first_rest = static_cast<std::uint32_t>(mShapeRestX.size());
    double xx = 0.0, xy = 0.0, yy = 0.0;
    for (std::uint32_t k = 0; k < body.particle_count; ++k) {
        const double m = mMass[body.first_particle + k];
        mShapeRestX.push_back(rest[k].x);
        mShapeRestY.push_back(rest[k].y);
        xx += m * rest[k].x * rest[k].x;
        xy += m * rest[k].x * rest[k].y;
        yy += m * rest[k].y * rest[k].y;
    }
    const double det = xx * yy - xy * xy; // > 0: a valid asset's hull has area
    match.aqq_xx = yy / det;
    match.aqq_xy = -xy / det;
    match.aqq_yy = xx / det;
    mShapeMatches.push_back(match);
}

void World::match_shape(const ShapeMatch& match, double h)
{
    const Body& body = mBodies[match.body];
    const std::uint32_t first = body.first_particle, end = first + body.particle_count;
    const double* qx = mShapeRestX.data() + match.first_rest; // indexed by particle within the body
    const double* qy = mShapeRestY.data() + match.first_rest;
    double cx = 0.0, cy = 0.0;
    for (std::uint32_t p = first; p < end; ++p) {
        cx += mMass[p] * mX[p];
        cy += mMass[p] * mY[p];
    }
    cx /= body.mass;
    cy /= body.mass;
    Matrix2 apq;
    for (std::uint32_t p = first; p < end; ++p) {
        const double m = mMass[p], rx = mX[p] - cx, ry = mY[p] - cy;
        const double q_x = qx[p - first], q_y = qy[p - first];
        apq.xx += m * rx * q_x;
        apq.xy += m * rx * q_y;
        apq.yx += m * ry * q_x;
        apq.yy += m * ry * q_y;
    }
    Matrix2 goal = rotation_of(apq);
    const double beta = body.model.shape_linear;
    if (beta > 0.0) {
        const Matrix2 linear{
            apq.xx * match.aqq_xx + apq.xy * match.aqq_xy, apq.xx * match.aqq_xy + apq.xy * match.aqq_yy,
            apq.yx * match.aqq_xx + apq.yy * match.aqq_xy, apq.yx * match.aqq_xy + apq.yy * match.aqq_yy};
        const double det = linear.xx * linear.yy - linear.xy * linear.yx;
        // An inverted or flattened fit has no area-keeping scale: the rotation alone is the goal.
        if (det > 1e-12) {
            const double keep = beta / std::sqrt(det);
            goal = {keep * linear.xx + (1.0 - beta) * goal.xx, keep * linear.xy + (1.0 - beta) * goal.xy,
                    keep * linear.yx + (1.0 - beta) * goal.yx, keep * linear.yy + (1.0 - beta) * goal.yy};
        }
    }
    const double alpha = shape_pull_per_step(body.model.shape_stiffness, h);
    for (std::uint32_t p = first; p < end; ++p) {
        const double q_x = qx[p - first], q_y = qy[p - first];
        const double dx = alpha * (cx + goal.xx * q_x + goal.xy * q_y - mX[p]);
        const double dy = alpha * (cy + goal.yx * q_x + goal.yy * q_y - mY[p]);
        mX[p] += dx;
        mY[p] += dy;
        mVX[p] += dx / h;
        mVY[p] += dy / h;
    }
}

void World::match_shapes(double h)
{
    mPool->parallel_for(mShapeMatches.size(), 1, [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t k = begin; k < end; ++k) {
            if (!mAsleep[mShapeMatches[k].body]) match_shape(mShapeMatches[k], h);
        }
    });
}

} // namespace meko
