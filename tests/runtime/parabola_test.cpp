#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include "meko/internal/parabola.hpp"

namespace {

// Adaptive Simpson quadrature: an oracle independent of the closed form that the runtime solves, the
// source paper's eq. (2) (docs/paper.md, section 6).
double simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb,
               double whole, double tolerance, int depth)
{
    const double m = 0.5 * (a + b);
    const double lm = 0.5 * (a + m);
    const double rm = 0.5 * (m + b);
    const double flm = f(lm);
    const double frm = f(rm);
    const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
    const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    if (depth <= 0 || std::fabs(left + right - whole) <= 15.0 * tolerance)
        return left + right + (left + right - whole) / 15.0;
    return simpson(f, a, m, fa, flm, fm, left, 0.5 * tolerance, depth - 1) +
           simpson(f, m, b, fm, frm, fb, right, 0.5 * tolerance, depth - 1);
}

double integrate(const std::function<double(double)>& f, double a, double b, double tolerance)
{
    const double fa = f(a);
    const double fm = f(0.5 * (a + b));
    const double fb = f(b);
    return simpson(f, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), tolerance, 50);
}

// Arc length minus chord of y = a (b^2 - x^2) over [-b, b], by quadrature of
// sqrt(1 + y'^2) - 1 = y'^2 / (sqrt(1 + y'^2) + 1), which keeps its digits for tiny bends.
double quadrature_arc_excess(double a, double b)
{
    const auto integrand = [a](double x) {
        const double slope = 2.0 * a * x;
        return slope * slope / (std::sqrt(1.0 + slope * slope) + 1.0);
    };
    const double rough = integrate(integrand, 0.0, b, 1e-3 * b);
    return 2.0 * integrate(integrand, 0.0, b, 1e-13 * std::max(rough, 1e-300));
}

// Reference a by plain bisection on eq. (2) in long double (a different method at higher precision).
long double reference_a(long double chord, long double arc)
{
    const long double b = chord / 2;
    const auto arc_of = [b](long double a) {
        const long double u = 2 * a * b;
        return (u * std::sqrt(1 + u * u) + std::asinh(u)) / (2 * a);
    };
    long double lo = 0;
    long double hi = 1;
    while (arc_of(hi) < arc) hi *= 2;
    for (int i = 0; i < 200; ++i) {
        const long double mid = 0.5L * (lo + hi);
        if (mid == lo || mid == hi) break;
        (arc_of(mid) < arc ? lo : hi) = mid;
    }
    return 0.5L * (lo + hi);
}

struct Bend {
    double excess; // d / 2b - 1
    double chord;  // 2b
};

class ParabolaBends : public ::testing::TestWithParam<Bend> {};

TEST_P(ParabolaBends, ArcLengthEqualsRestLengthByQuadrature)
{
    const auto [excess, chord] = GetParam();
    const double arc = chord * (1.0 + excess);
    const meko::ParabolaBend bend = meko::parabola_for_arc_length(chord, arc);
    ASSERT_TRUE(std::isfinite(bend.a));
    ASSERT_TRUE(std::isfinite(bend.height));
    EXPECT_GT(bend.height, 0.0);
    EXPECT_NEAR(bend.height, bend.a * chord * chord / 4.0, 1e-12 * bend.height);
    const double b = 0.5 * chord;
    const double measured_excess = quadrature_arc_excess(bend.a, b);
    const double wanted_excess = arc - chord; // exact in doubles for these inputs up to rounding of arc
    // The arc length itself within 1e-6 relative, and the (much smaller) excess within 1e-6 too.
    EXPECT_NEAR(chord + measured_excess, arc, 1e-6 * arc);
    EXPECT_NEAR(measured_excess, wanted_excess, 1e-6 * wanted_excess) << "excess " << excess;
}

TEST_P(ParabolaBends, CoefficientMatchesLongDoubleBisection)
{
    const auto [excess, chord] = GetParam();
    // Below 1e-6 the long double closed form itself has lost too many digits to be a reference.
    if (excess < 1e-6) GTEST_SKIP() << "covered by the quadrature test";
    const double arc = chord * (1.0 + excess);
    const double a = meko::parabola_for_arc_length(chord, arc).a;
    const long double reference = reference_a(chord, arc);
    EXPECT_NEAR(a, static_cast<double>(reference), 1e-9 * static_cast<double>(reference))
        << "excess " << excess;
}

INSTANTIATE_TEST_SUITE_P(TinyToExtreme, ParabolaBends,
                         ::testing::Values(Bend{1e-14, 1.0}, Bend{1e-12, 1.0}, Bend{1e-12, 3e-3},
                                           Bend{1e-10, 7.0}, Bend{1e-8, 1.0}, Bend{9.99e-7, 1.0},
                                           Bend{1.001e-6, 1.0}, Bend{1e-5, 0.25}, Bend{1e-3, 1.0},
                                           Bend{0.01, 2.0}, Bend{0.0104, 1.0}, Bend{0.1, 1.0},
                                           Bend{0.5, 1e-3}, Bend{1.0, 1.0}, Bend{3.0, 1.0}, Bend{10.0, 5.0},
                                           Bend{1e3, 1.0}, Bend{1e6, 1e-2}, Bend{1e9, 1e-6}),
                         [](const ::testing::TestParamInfo<Bend>& param_info) {
                             // Readable test names, e.g. excess_1em12_chord_3em03.
                             char text[64];
                             std::snprintf(text, sizeof text, "excess_%.3g_chord_%.3g",
                                           param_info.param.excess, param_info.param.chord);
                             std::string name(text);
                             for (char& c : name) {
                                 if (c == '-') c = 'm';
                                 if (c == '+') c = 'p';
                                 if (c == '.') c = 'd';
                             }
                             return name;
                         });

TEST(Parabola, StraightWhenNotShortened)
{
    EXPECT_EQ(meko::parabola_for_arc_length(1.0, 1.0).height, 0.0);
    EXPECT_EQ(meko::parabola_for_arc_length(2.0, 1.0).height, 0.0);
    EXPECT_EQ(meko::parabola_for_arc_length(std::nan(""), 1.0).height, 0.0);
    EXPECT_EQ(meko::parabola_for_arc_length(1.0, std::numeric_limits<double>::infinity()).height, 0.0);
    EXPECT_EQ(meko::parabola_for_arc_length(-1.0, 1.0).height, 0.0);
}

TEST(Parabola, ZeroChordIsASpikeOfHalfTheRestLength)
{
    const meko::ParabolaBend spike = meko::parabola_for_arc_length(0.0, 2.0);
    EXPECT_EQ(spike.height, 1.0);
    EXPECT_TRUE(std::isinf(spike.a));
    // A vanishing chord approaches the same spike continuously.
    EXPECT_NEAR(meko::parabola_for_arc_length(1e-200, 2.0).height, 1.0, 1e-12);
    EXPECT_NEAR(meko::parabola_for_arc_length(1e-8, 2.0).height, 1.0, 1e-6);
}

TEST(Parabola, HeightGrowsWithTheRestLength)
{
    double previous = 0.0;
    for (double excess = 1e-13; excess < 1e8; excess *= 1.7) {
        const double height = meko::parabola_for_arc_length(1.0, 1.0 + excess).height;
        EXPECT_GT(height, previous) << "excess " << excess;
        previous = height;
    }
}

TEST(Parabola, ArcExcessSeriesAndClosedFormAgreeWhereTheyMeet)
{
    // Both branches of parabola_arc_excess at t = 0.25, against the quadrature oracle.
    for (const double t : {0.2499999, 0.25, 0.2500001, 1e-4, 3.0}) {
        const double oracle = quadrature_arc_excess(t / 2.0, 1.0) / 2.0;
        EXPECT_NEAR(meko::parabola_arc_excess(t), oracle, 1e-11 * oracle) << "t " << t;
    }
}

TEST(Parabola, AreaAndHeightAreInverse)
{
    const double chord = 0.7;
    const double height = 0.13;
    // The area under y = a (b^2 - x^2) by quadrature.
    const double b = chord / 2.0;
    const double a = height / (b * b);
    const double area = integrate([a, b](double x) { return a * (b * b - x * x); }, -b, b, 1e-15);
    EXPECT_NEAR(meko::parabola_area(chord, height), area, 1e-12);
    EXPECT_NEAR(meko::parabola_height_for_area(chord, area), height, 1e-12);
    EXPECT_EQ(meko::parabola_height_for_area(0.0, 1.0), 0.0);
}

} // namespace
