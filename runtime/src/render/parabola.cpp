#include "meko/internal/parabola.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meko {
namespace {

constexpr double epsilon = std::numeric_limits<double>::epsilon();

// Below this excess d/2b - 1 the inverted series is exact to rounding (its first dropped term is
// of relative order excess^3), and a bracketing search would only fight rounding.
constexpr double series_excess_limit = 1e-6;
// Above this excess the spring is a spike: the height is d/2 to far better than double precision.
constexpr double spike_excess_limit = 1e15;

// The end slope t = 2ab of the parabola with excess e, by inverting
// e = t^2/6 - t^4/40 + t^6/112 - ... to third order in e.
double end_slope_from_series(double excess)
{
    const double e = excess;
    const double t2 = 6.0 * e + (27.0 / 5.0) * e * e - (324.0 / 175.0) * e * e * e;
    return std::sqrt(t2);
}

// Brent's method (inverse quadratic interpolation guarded by bisection) on a bracket [lo, hi]
// where f(lo) and f(hi) have opposite signs; returns t with |t - root| within a few ulps.
template <class F>
double find_root(F f, double lo, double hi, double f_lo, double f_hi)
{
    double a = lo, b = hi, fa = f_lo, fb = f_hi;
    double c = a, fc = fa;
    double step = b - a, previous_step = step;
    for (int iteration = 0; iteration < 200; ++iteration) {
        if ((fb > 0.0) == (fc > 0.0)) {
            c = a;
            fc = fa;
            step = previous_step = b - a;
        }
        if (std::fabs(fc) < std::fabs(fb)) {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        const double tolerance = 2.0 * epsilon * std::fabs(b) + std::numeric_limits<double>::min();
        const double half_interval = 0.5 * (c - b);
        if (std::fabs(half_interval) <= tolerance || fb == 0.0) return b;
        bool bisect = true;
        if (std::fabs(previous_step) >= tolerance && std::fabs(fa) > std::fabs(fb)) {
            const double s = fb / fa;
            double p = 0.0;
            double q = 0.0;
            if (a == c) {
                p = 2.0 * half_interval * s;
                q = 1.0 - s;
            } else {
                const double qa = fa / fc;
                const double r = fb / fc;
                p = s * (2.0 * half_interval * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if (p > 0.0) q = -q;
            p = std::fabs(p);
            // Accept interpolation only when it lands well inside the bracket and shrinks fast enough.
            if (2.0 * p <
                std::min(3.0 * half_interval * q - std::fabs(tolerance * q), std::fabs(previous_step * q))) {
                previous_step = step;
                step = p / q;
                bisect = false;
            }
        }
        if (bisect) {
            step = half_interval;
            previous_step = half_interval;
        }
        a = b;
        fa = fb;
        b += std::fabs(step) > tolerance ? step : (half_interval > 0.0 ? tolerance : -tolerance);
        fb = f(b);
    }
    return b;
}

// End slope for a moderate excess: bracket from bounds on the excess function, then Brent.
double end_slope_from_root(double excess)
{
    const auto residual = [excess](double t) { return parabola_arc_excess(t) - excess; };
    // excess(t) <= t^2/6 and <= t/2 give lower bounds; excess(t) >= t/2 - 1 and, for t <= 1,
    // >= 0.85 t^2/6 give upper bounds.
    double lo = std::max(std::sqrt(6.0 * excess), 2.0 * excess);
    double hi = 2.0 * (excess + 1.0);
    if (6.0 * excess / 0.85 <= 1.0) hi = std::min(hi, std::sqrt(6.0 * excess / 0.85));
    double f_lo = residual(lo);
    double f_hi = residual(hi);
    // Rounding in the bounds themselves can put an end a hair on the wrong side.
    while (f_lo > 0.0) {
        lo *= 0.5;
        f_lo = residual(lo);
    }
    while (f_hi < 0.0) {
        hi *= 2.0;
        f_hi = residual(hi);
    }
    if (f_lo == 0.0) return lo;
    if (f_hi == 0.0) return hi;
    return find_root(residual, lo, hi, f_lo, f_hi);
}

} // namespace

double parabola_arc_excess(double end_slope)
{
    const double t = std::fabs(end_slope);
    if (t < 0.25) {
        // (1/t) Integral_0^t sqrt(1+s^2) ds = sum_n binom(1/2, n) t^(2n) / (2n + 1); summing from
        // n = 1 avoids the cancellation of the closed form near t = 0.
        const double t2 = t * t;
        double binomial = 1.0;
        double power = 1.0;
        double sum = 0.0;
        for (int n = 1; n < 40; ++n) {
            binomial *= (0.5 - (n - 1)) / n;
            power *= t2;
            const double term = binomial * power / (2 * n + 1);
            sum += term;
            if (std::fabs(term) <= 1e-18 * std::fabs(sum)) break;
        }
        return sum;
    }
    // Closed form of the source paper's eq. (2) (docs/paper.md, section 6) divided by 2b, written
    // with hypot so that it cannot overflow.
    return 0.5 * std::hypot(1.0, t) + std::asinh(t) / (2.0 * t) - 1.0;
}

ParabolaBend parabola_for_arc_length(double chord, double arc_length)
{
    if (!std::isfinite(chord) || !std::isfinite(arc_length) || chord < 0.0 || arc_length <= chord) return {};
    if (chord == 0.0) return {std::numeric_limits<double>::infinity(), 0.5 * arc_length};
    // d - 2b is exact when they are close (Sterbenz), so tiny excesses keep their digits.
    const double excess = (arc_length - chord) / chord;
    if (excess > spike_excess_limit) {
        const double half = 0.5 * chord;
        const double height = 0.5 * arc_length;
        return {height / (half * half), height};
    }
    const double end_slope =
        excess < series_excess_limit ? end_slope_from_series(excess) : end_slope_from_root(excess);
    // t = 2ab, so a = t / chord and height = a b^2 = t * chord / 4.
    return {end_slope / chord, 0.25 * end_slope * chord};
}

} // namespace meko
