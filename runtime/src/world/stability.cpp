// The largest stable step of each integrator on one damped mode x'' = -omega2 x - rate x'.
//
// A body's springs, linearised at rest, decouple into modes; the mode that limits the step is found
// by meshgen (QualityMetrics::critical_omega2 and critical_damping). One integrator step maps the
// mode's state (x, v) linearly to the next: the step is stable while the spectral radius of that
// 2x2 amplification matrix stays at most 1. The matrix is built by running the integrator's own
// update formulas on the two unit states, so the analysis follows the code (docs/runtime.md,
// "Stable steps").

#include <cmath>
#include <limits>

#include "meko/world.hpp"

namespace meko {
namespace {

struct ModeState {
    double x = 0.0, v = 0.0;
};

struct Mode {
    double omega2 = 0.0, rate = 0.0;
    double acceleration(double x, double v) const { return -omega2 * x - rate * v; }
};

ModeState rk4_step(const Mode& m, ModeState s, double h)
{
    const double half = 0.5 * h;
    const double k1x = s.v, k1v = m.acceleration(s.x, s.v);
    const double k2x = s.v + half * k1v, k2v = m.acceleration(s.x + half * k1x, s.v + half * k1v);
    const double k3x = s.v + half * k2v, k3v = m.acceleration(s.x + half * k2x, s.v + half * k2v);
    const double k4x = s.v + h * k3v, k4v = m.acceleration(s.x + h * k3x, s.v + h * k3v);
    return {s.x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
            s.v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)};
}

// One step of h, as integrators.cpp takes it.
ModeState explicit_step(Integrator integrator, const Mode& m, ModeState s, double h)
{
    switch (integrator) {
    case Integrator::paper_euler: {
        const double v = s.v + h * m.acceleration(s.x, s.v);
        return {s.x + h * v, v};
    }
    case Integrator::euler: return {s.x + h * s.v, s.v + h * m.acceleration(s.x, s.v)};
    case Integrator::symplectic_euler: {
        const double x = s.x + h * s.v;
        return {x, s.v + h * m.acceleration(x, s.v)};
    }
    case Integrator::verlet: { // damping of the second half kick at the predicted end velocity
        const double a0 = m.acceleration(s.x, s.v);
        const double half_v = s.v + 0.5 * h * a0;
        const double x = s.x + h * half_v;
        return {x, half_v + 0.5 * h * m.acceleration(x, s.v + h * a0)};
    }
    case Integrator::rk2: {
        const double a0 = m.acceleration(s.x, s.v);
        const double mid_x = s.x + 0.5 * h * s.v, mid_v = s.v + 0.5 * h * a0;
        return {s.x + h * mid_v, s.v + h * m.acceleration(mid_x, mid_v)};
    }
    case Integrator::rk4: return rk4_step(m, s, h);
    case Integrator::implicit_euler:
    case Integrator::xpbd: break;
    }
    return s;
}

double spectral_radius(Integrator integrator, const Mode& m, double h)
{
    const ModeState c0 = explicit_step(integrator, m, {1.0, 0.0}, h);
    const ModeState c1 = explicit_step(integrator, m, {0.0, 1.0}, h);
    const double trace = c0.x + c1.v;
    const double det = c0.x * c1.v - c1.x * c0.v;
    const double disc = 0.25 * trace * trace - det;
    if (disc < 0.0) return std::sqrt(det); // a complex pair: |z|^2 = det
    const double root = std::sqrt(disc);
    return std::max(std::abs(0.5 * trace + root), std::abs(0.5 * trace - root));
}

constexpr double growth_tolerance = 1e-12;

bool stable_at(Integrator integrator, const Mode& m, double h)
{
    return spectral_radius(integrator, m, h) <= 1.0 + growth_tolerance;
}

} // namespace

bool is_unconditionally_stable(Integrator integrator)
{
    return integrator == Integrator::implicit_euler || integrator == Integrator::xpbd;
}

double stable_step(Integrator integrator, double omega2, double rate)
{
    constexpr double unbounded = std::numeric_limits<double>::infinity();
    if (is_unconditionally_stable(integrator) || !(omega2 > 0.0 || rate > 0.0)) return unbounded;
    const Mode mode{std::max(omega2, 0.0), std::max(rate, 0.0)};
    // Scan up from 0 in small steps of a reference step to the first unstable one, then bisect:
    // stability regions are not all star-shaped, so the first crossing is the one that counts.
    const double reference = 2.0 / (std::sqrt(mode.omega2) + mode.rate);
    constexpr int scan_steps = 1024, scan_per_reference = 256;
    double stable = 0.0;
    double unstable = 0.0;
    for (int k = 1; k <= scan_steps; ++k) {
        const double h = reference * k / scan_per_reference;
        if (!stable_at(integrator, mode, h)) {
            unstable = h;
            break;
        }
        stable = h;
    }
    if (unstable == 0.0) return unbounded; // stable up to 4x the reference (no integrator here is)
    for (int k = 0; k < 48; ++k) {
        const double mid = 0.5 * (stable + unstable);
        (stable_at(integrator, mode, mid) ? stable : unstable) = mid;
    }
    return stable;
}

} // namespace meko
