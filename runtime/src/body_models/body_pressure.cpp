// Gas pressure inside a body's hull (BodyModel::pressure, P0 below).
//
// The gas fills the hull polygon, area A, and is at P0 when A is the rest area A0, as is the air
// outside. Isothermal (P A constant), its pressure above the outside's is
//
//   p(A) = P0 (A0 / A - 1),
//
// and the force on hull particle i is p(A) dA/dx_i, with dA/dx_i = (y_{i+1} - y_{i-1},
// x_{i-1} - x_{i+1}) / 2 for a counter-clockwise hull: half the outward normals of its two edges,
// each as long as its edge, so every edge is pushed out by p times its length. The force is the
// gradient of the energy U(A) = P0 (A - A0 - A0 ln(A / A0)) >= 0, zero at rest: the rest shape is
// the equilibrium and small area changes cost P0 (A - A0)^2 / (2 A0), a 2D bulk modulus of P0.
//
// Below linear_fraction of the rest area (squeezed hard) the law goes on as its tangent there,
// p(A) = p(As) + p'(As) (A - As), down to A = 0; a flat or inverted hull (A < 0) keeps p(0) =
// P0 (2 A0 / As - 1), about 1.9 P0. So the gas never gets stiffer than at As, (A0 / As)^2 ~ 2 times
// its stiffness at rest, its pressure never exceeds p(0), and the stable step counts the gas as at As;
// the energy continues as the matching quadratic, then linear. A hull collapsed to a point has no
// edge length, hence no force. Areas are taken about the first hull particle, so they keep their
// digits far from the origin.

#include <algorithm>
#include <cmath>

#include "body_models/body_models.hpp"
#include "world/task_pool.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

constexpr double linear_fraction = 0.7;

// Signed area of the hull loop hull[0..count) at positions (x, y), about its first particle.
double loop_area(const std::uint32_t* hull, std::uint32_t count, const double* x, const double* y)
{
    const double ox = x[hull[0]], oy = y[hull[0]];
    double twice = 0.0;
    for (std::uint32_t k = 1; k + 1 < count; ++k) {
        const std::uint32_t a = hull[k], b = hull[k + 1];
        twice += (x[a] - ox) * (y[b] - oy) - (x[b] - ox) * (y[a] - oy);
    }
    return 0.5 * twice;
}

// The gas's pressure above the outside's at hull area `area`.
double gauge_pressure(const Body& body, double area)
{
    const double a0 = body.rest_area, as = linear_fraction * a0, p0 = body.model.pressure;
    if (area >= as) return p0 * (a0 / area - 1.0);
    return p0 * (a0 / as - 1.0) - p0 * a0 / (as * as) * (std::max(area, 0.0) - as);
}

// The gas's stiffness -dp/dA at hull area `area`.
double gas_stiffness(const Body& body, double area)
{
    if (area < 0.0) return 0.0;
    const double a = std::max(area, linear_fraction * body.rest_area);
    return body.model.pressure * body.rest_area / (a * a);
}

} // namespace

double pressure_omega2(const Asset& asset, double scale, double pressure)
{
    if (!(pressure > 0.0)) return 0.0;
    const std::size_t n = asset.hull.size();
    double area = 0.0, gradient = 0.0, lightest = asset.masses[asset.hull[0]];
    for (std::size_t k = 0; k < n; ++k) {
        const Vec2 prev = asset.positions[asset.hull[(k + n - 1) % n]] * scale;
        const Vec2 here = asset.positions[asset.hull[k]] * scale;
        const Vec2 next = asset.positions[asset.hull[(k + 1) % n]] * scale;
        area += 0.5 * cross(here, next);
        gradient += 0.25 * length_squared(next - prev) / asset.masses[asset.hull[k]]; // |dA/dx|^2 / m
        lightest = std::min(lightest, asset.masses[asset.hull[k]]);
    }
    if (!(area > 0.0)) return 0.0;
    // The gas's stiffness is K = k g g^T + p H: the rank-one k = P0 A0 / A^2 (top eigenvalue over M
    // k g^T M^-1 g, largest at As) plus the pressure times the area's Hessian H (row sums 1 in
    // norm, so at most p / m of the lightest hull particle), counted at p(As): a body squeezed
    // below 70% of its area may briefly exceed it, with bounded forces (the tests crush bodies
    // flat and invert them with every integrator).
    const double rank_one = pressure / (linear_fraction * linear_fraction) / area * gradient;
    const double geometric = pressure * (1.0 / linear_fraction - 1.0) / lightest;
    return rank_one + geometric;
}

void WorldState::add_body_pressure(const Body& body, const double* x, const double* y)
{
    const std::uint32_t* hull = mHull.data() + body.first_hull;
    const std::uint32_t n = body.hull_count;
    const double half_p = 0.5 * gauge_pressure(body, loop_area(hull, n, x, y));
    for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t prev = hull[(k + n - 1) % n], here = hull[k], next = hull[(k + 1) % n];
        const double fx = half_p * (y[next] - y[prev]);
        const double fy = half_p * (x[prev] - x[next]);
        mFX[here] += fx;
        mFY[here] += fy;
        mScratch.ax[here] += fx * mInvMass[here];
        mScratch.ay[here] += fy * mInvMass[here];
    }
}

void WorldState::add_pressure_forces(const double* x, const double* y)
{
    mPool->parallel_for(mModels.pressure_bodies.size(), 1, [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t k = begin; k < end; ++k) {
            const std::uint32_t b = mModels.pressure_bodies[k];
            if (!mSleep.asleep[b]) add_body_pressure(mBodies[b], x, y);
        }
    });
}

// xpbd: one implicit (Newton) step on the area mode, over the displacements dp in mScratch.sx, mScratch.sy:
// the gas's impulse h^2 p(A) moves the hull along the area gradient g by
//   dlambda = h^2 p / (1 + h^2 k sum w |g|^2),   dp_i += w_i dlambda g_i,   k = P0 A0 / A^2,
// which is the explicit impulse for a soft gas and the step to the gas's equilibrium area for a
// stiff one (XPBD with the gas law linearised about the current area).
void WorldState::project_xpbd_pressure(const Body& body, double h)
{
    const std::uint32_t* hull = mHull.data() + body.first_hull;
    const std::uint32_t n = body.hull_count;
    double* gx = mModels.area_grad_x.data() + body.first_hull;
    double* gy = mModels.area_grad_y.data() + body.first_hull;
    const auto px = [&](std::uint32_t p) { return mX[p] + mScratch.sx[p]; };
    const auto py = [&](std::uint32_t p) { return mY[p] + mScratch.sy[p]; };
    const double ox = px(hull[0]), oy = py(hull[0]);
    double twice = 0.0, gradient = 0.0;
    for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t prev = hull[(k + n - 1) % n], here = hull[k], next = hull[(k + 1) % n];
        twice += (px(here) - ox) * (py(next) - oy) - (px(next) - ox) * (py(here) - oy);
        gx[k] = 0.5 * (py(next) - py(prev));
        gy[k] = 0.5 * (px(prev) - px(next));
        gradient += mInvMass[here] * (gx[k] * gx[k] + gy[k] * gy[k]);
    }
    const double stiffness = gas_stiffness(body, 0.5 * twice);
    const double dlambda = h * h * gauge_pressure(body, 0.5 * twice) / (1.0 + h * h * stiffness * gradient);
    for (std::uint32_t k = 0; k < n; ++k) {
        mScratch.sx[hull[k]] += mInvMass[hull[k]] * dlambda * gx[k];
        mScratch.sy[hull[k]] += mInvMass[hull[k]] * dlambda * gy[k];
    }
}

// implicit-euler: the gas's tangent stiffness, K = k g g^T with k = P0 A0 / A^2 (the pressure at
// rest being zero, no other term is kept), joins the system as h^2 k g (g . d); here its right-hand
// side part -h^2 K v and the gradient the matrix products use.
void WorldState::assemble_implicit_pressure(std::uint32_t b, double h)
{
    const Body& body = mBodies[b];
    const std::uint32_t* hull = mHull.data() + body.first_hull;
    const std::uint32_t n = body.hull_count;
    mModels.gas_stiffness[b] = h * h * gas_stiffness(body, loop_area(hull, n, mX.data(), mY.data()));
    double gv = 0.0;
    for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t prev = hull[(k + n - 1) % n], here = hull[k], next = hull[(k + 1) % n];
        const double gx = 0.5 * (mY[next] - mY[prev]), gy = 0.5 * (mX[prev] - mX[next]);
        mModels.area_grad_x[body.first_hull + k] = gx;
        mModels.area_grad_y[body.first_hull + k] = gy;
        gv += gx * mVX[here] + gy * mVY[here];
    }
    double* bx = mScratch.cg.data();
    for (std::uint32_t k = 0; k < n; ++k) {
        bx[6 * hull[k]] -= mModels.gas_stiffness[b] * gv * mModels.area_grad_x[body.first_hull + k];
        bx[6 * hull[k] + 1] -= mModels.gas_stiffness[b] * gv * mModels.area_grad_y[body.first_hull + k];
    }
}

void WorldState::apply_implicit_pressure(std::uint32_t b, std::size_t d, std::size_t out)
{
    const Body& body = mBodies[b];
    const std::uint32_t* hull = mHull.data() + body.first_hull;
    const double* gx = mModels.area_grad_x.data() + body.first_hull;
    const double* gy = mModels.area_grad_y.data() + body.first_hull;
    double* cg = mScratch.cg.data();
    double gd = 0.0;
    for (std::uint32_t k = 0; k < body.hull_count; ++k)
        gd += gx[k] * cg[6 * hull[k] + d] + gy[k] * cg[6 * hull[k] + d + 1];
    const double scaled = mModels.gas_stiffness[b] * gd;
    for (std::uint32_t k = 0; k < body.hull_count; ++k) {
        cg[6 * hull[k] + out] += scaled * gx[k];
        cg[6 * hull[k] + out + 1] += scaled * gy[k];
    }
}

// U(A) = P0 (A - A0 - A0 ln(A / A0)) down to As, then the quadratic whose slope is -p(A) down to 0,
// then linear.
double WorldState::gas_energy() const
{
    double sum = 0.0;
    for (const std::uint32_t b : mModels.pressure_bodies) {
        const Body& body = mBodies[b];
        const double area = loop_area(mHull.data() + body.first_hull, body.hull_count, mX.data(), mY.data());
        const double a0 = body.rest_area, as = linear_fraction * a0;
        const double log_part = std::max(area, as), quadratic_part = std::clamp(area, 0.0, as);
        sum += body.model.pressure * (log_part - a0 - a0 * std::log(log_part / a0));
        const double squeezed = quadratic_part - as; // <= 0
        sum -= gauge_pressure(body, as) * squeezed - 0.5 * gas_stiffness(body, as) * squeezed * squeezed;
        sum -= gauge_pressure(body, 0.0) * std::min(area, 0.0);
    }
    return sum;
}

} // namespace meko
