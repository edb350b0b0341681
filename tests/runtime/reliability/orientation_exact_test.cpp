// The exact orientation predicate against an exact rational oracle, over the whole double range:
// small integers scaled by powers of two from the subnormals to 2^1000 (where products underflow
// or overflow a double), and nearly collinear grids where the naive double determinant gets the
// sign wrong.

#include <gtest/gtest.h>

#include <CGAL/Exact_rational.h>

#include <cmath>
#include <random>

#include "meko/internal/collision.hpp"

namespace meko {
namespace {

using Rational = CGAL::Exact_rational;

// sign((a - c) x (b - c)) in exact rational arithmetic: an oracle independent of doubles.
int rational_orientation(Vec2 a, Vec2 b, Vec2 c)
{
    const Rational det = (Rational(a.x) - Rational(c.x)) * (Rational(b.y) - Rational(c.y)) -
                         (Rational(a.y) - Rational(c.y)) * (Rational(b.x) - Rational(c.x));
    return CGAL::sign(det);
}

int naive_orientation(Vec2 a, Vec2 b, Vec2 c)
{
    const double det = (a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x);
    return (det > 0.0) - (det < 0.0);
}

// m * 2^e for a small integer m.
double scaled(int m, int e)
{
    return std::ldexp(static_cast<double>(m), e);
}

TEST(ExactOrientation, SmallIntegersScaledAcrossTheWholeExponentRange)
{
    std::mt19937_64 rng(16);
    std::uniform_int_distribution<int> mantissa(-12, 12);
    std::uniform_int_distribution<int> base(-1074, 1010);
    std::uniform_int_distribution<int> spread(0, 8);
    std::uniform_int_distribution<int> wild(-1074, 1010);
    int mismatches = 0;
    for (int k = 0; k < 60000; ++k) {
        const int e = base(rng);
        // Mostly a shared exponent (many exact or near collinearities); sometimes any exponent.
        const auto exponent = [&] { return k % 7 == 0 ? wild(rng) : e + spread(rng); };
        const auto coordinate = [&] { return scaled(mantissa(rng), std::min(exponent(), 1010)); };
        const Vec2 a{coordinate(), coordinate()};
        const Vec2 b{coordinate(), coordinate()};
        const Vec2 c{coordinate(), coordinate()};
        const int expected = rational_orientation(a, b, c);
        if (orientation(a, b, c) != expected && ++mismatches <= 5) {
            ADD_FAILURE() << "a (" << a.x << ", " << a.y << ") b (" << b.x << ", " << b.y << ") c (" << c.x
                          << ", " << c.y << "): expected " << expected << ", got " << orientation(a, b, c);
        }
    }
    EXPECT_EQ(mismatches, 0);
}

// Shewchuk's example: c on a 2^-53 grid near the line through a and b. Scaled by 2^s for s that
// keep everything in the plain double range, underflow its products and overflow them.
TEST(ExactOrientation, NearlyCollinearGridsAtEveryScale)
{
    for (int s : {0, -1000, -1060, 900, 1000}) {
        int naive_wrong = 0;
        int mismatches = 0;
        const Vec2 a{scaled(12, s), scaled(12, s)};
        const Vec2 b{scaled(24, s), scaled(24, s)};
        for (int i = 0; i < 64; ++i) {
            for (int j = 0; j < 64; ++j) {
                const Vec2 c{std::ldexp(0.5 + std::ldexp(i, -53), s),
                             std::ldexp(0.5 + std::ldexp(j, -53), s)};
                const int expected = rational_orientation(a, b, c);
                mismatches += orientation(a, b, c) != expected;
                naive_wrong += naive_orientation(a, b, c) != expected;
            }
        }
        EXPECT_EQ(mismatches, 0) << "scale 2^" << s;
        if (s == 0) {
            EXPECT_GT(naive_wrong, 100) << "the grid must be hard for plain doubles";
        }
    }
}

TEST(ExactOrientation, ExtremeMagnitudesMixed)
{
    const double huge = 0x1.fffffffffffffp1023; // the largest double
    const double tiny = 0x1p-1074;              // the smallest subnormal
    const Vec2 cases[][3] = {
        {{huge, 0.0}, {0.0, huge}, {0.0, 0.0}},                     // products overflow: left
        {{0.0, huge}, {huge, 0.0}, {0.0, 0.0}},                     // right
        {{-huge, -huge}, {huge, huge}, {huge, huge}},               // differences overflow: collinear
        {{-huge, -huge}, {huge, huge}, {huge, -huge}},              // right
        {{tiny, 0.0}, {0.0, tiny}, {0.0, 0.0}},                     // products underflow: left
        {{tiny, tiny}, {2 * tiny, 2 * tiny}, {3 * tiny, 3 * tiny}}, // collinear
        {{tiny, 0.0}, {huge, 0.0}, {1.0, tiny}},                    // left by a subnormal
        {{tiny, 0.0}, {huge, 0.0}, {1.0, -tiny}},                   // right by a subnormal
        {{1.0, 1.0}, {huge, huge}, {0x1p-600, 0x1p-600}},           // collinear through 2^-600
        {{0.0, 0.0}, {0x1p1000, 0x1p-1000}, {0x1p500, tiny}},       // above a line of slope 2^-2000
    };
    for (const auto& c : cases) {
        EXPECT_EQ(orientation(c[0], c[1], c[2]), rational_orientation(c[0], c[1], c[2]))
            << "a (" << c[0].x << ", " << c[0].y << ") b (" << c[1].x << ", " << c[1].y << ") c (" << c[2].x
            << ", " << c[2].y << ")";
    }
}

// The predicate's defining symmetries on random inputs: swapping a and b flips the sign, rotating
// the arguments keeps it.
TEST(ExactOrientation, AntisymmetricAndCyclic)
{
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> mantissa(-8, 8);
    std::uniform_int_distribution<int> exponent(-1074, 1010);
    for (int k = 0; k < 20000; ++k) {
        const auto coordinate = [&] { return scaled(mantissa(rng), exponent(rng)); };
        const Vec2 a{coordinate(), coordinate()};
        const Vec2 b{coordinate(), coordinate()};
        const Vec2 c{coordinate(), coordinate()};
        const int o = orientation(a, b, c);
        ASSERT_EQ(orientation(b, a, c), -o);
        ASSERT_EQ(orientation(b, c, a), o);
    }
}

} // namespace
} // namespace meko
