#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/exact_sums.hpp"
#include "contact/orientation_filter.hpp"
#include "meko/internal/collision.hpp"

// Exact orientation for double inputs: a floating-point filter with Shewchuk's error bound, and an
// exact expansion sum when the filter cannot decide. Exact signs make every collision decision
// consistent: a particle is on one side of a segment's line, on it, or on the other side, never
// "both" through rounding. Requires IEEE doubles without fused contraction (-ffp-contract=off).
// Only double arithmetic is used (two-sum, two-product by fma), so the sign is exact on every
// platform, whatever long double is; docs/reliability.md has the argument.

namespace meko {
namespace {

using predicates::two_diff;
using predicates::two_product;
using predicates::two_sum;

// At most 16 terms: 4 products of two-term differences, each an exact two-term product.
constexpr int max_terms = 16;

// Sums `count` doubles exactly into a non-overlapping expansion (Shewchuk's Grow-Expansion, exact
// while no sum overflows); returns its size. The largest component comes last.
int grow_expansion(const double* terms, int count, double* expansion)
{
    int size = 0;
    for (int t = 0; t < count; ++t) {
        double q = terms[t];
        for (int k = 0; k < size; ++k) {
            double sum = 0.0;
            double error = 0.0;
            two_sum(q, expansion[k], sum, error);
            expansion[k] = error;
            q = sum;
        }
        expansion[size++] = q;
    }
    return size;
}

// The sign of a non-overlapping expansion: that of its largest non-zero component.
int sign_of_expansion(const double* expansion, int size)
{
    for (int k = size - 1; k >= 0; --k) {
        if (expansion[k] > 0.0) return 1;
        if (expansion[k] < 0.0) return -1;
    }
    return 0;
}

// det = acx * bcy - acy * bcx from exact two-term differences, as 16 exact product terms.
int determinant_terms(const double (&acx)[2], const double (&acy)[2], const double (&bcx)[2],
                      const double (&bcy)[2], double* terms)
{
    int n = 0;
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            two_product(acx[i], bcy[j], terms[n], terms[n + 1]);
            n += 2;
            two_product(-acy[i], bcx[j], terms[n], terms[n + 1]);
            n += 2;
        }
    }
    return n;
}

// Every non-zero coordinate in [2^-400, 2^500]: the inputs are multiples of 2^-452, so every
// difference, product and error term is a multiple of 2^-904 (representable, no underflow), and no
// product exceeds 2^1002 (no overflow): plain doubles evaluate the sign exactly.
bool in_plain_range(Vec2 a, Vec2 b, Vec2 c)
{
    for (double v : {a.x, a.y, b.x, b.y, c.x, c.y}) {
        const double m = std::abs(v);
        if (m != 0.0 && (m < 0x1p-400 || m > 0x1p500)) return false;
    }
    return true;
}

int plain_exact_orientation(Vec2 a, Vec2 b, Vec2 c)
{
    double acx[2], acy[2], bcx[2], bcy[2];
    two_diff(a.x, c.x, acx[1], acx[0]);
    two_diff(a.y, c.y, acy[1], acy[0]);
    two_diff(b.x, c.x, bcx[1], bcx[0]);
    two_diff(b.y, c.y, bcy[1], bcy[0]);
    double terms[max_terms];
    double expansion[max_terms];
    const int n = determinant_terms(acx, acy, bcx, bcy, terms);
    return sign_of_expansion(expansion, grow_expansion(terms, n, expansion));
}

// A double times a power of two kept apart (d * 2^e), so that exact products and sums can range
// beyond the double exponent range.
struct Scaled {
    double mantissa = 0.0; // 0 or in [0.5, 1) in magnitude
    int exponent = 0;
};

Scaled split(double v)
{
    Scaled s;
    s.mantissa = std::frexp(v, &s.exponent);
    return s;
}

// a - b exactly, as two scaled components, for any finite a and b. The difference can overflow only
// when one of them is at least 2^1022; both are halved then, which is exact unless one is below
// 2^-1021, and then the difference cannot overflow (it rounds to at most the largest double).
void scaled_diff(double a, double b, Scaled (&out)[2])
{
    const auto halves_exactly = [](double v) { return v == 0.0 || std::abs(v) >= 0x1p-1021; };
    int shift = 0;
    if (std::max(std::abs(a), std::abs(b)) >= 0x1p1022 && halves_exactly(a) && halves_exactly(b)) {
        a *= 0.5;
        b *= 0.5;
        shift = 1;
    }
    double diff = 0.0;
    double error = 0.0;
    two_diff(a, b, diff, error);
    out[0] = split(diff);
    out[1] = split(error);
    out[0].exponent += shift;
    out[1].exponent += shift;
}

// The binary exponent of a scaled term's magnitude (its value is in [2^(e-1), 2^e)).
int magnitude_exponent(const Scaled& s)
{
    return s.exponent;
}

// The sign of a sum of scaled terms, exactly. The terms within 1900 binades of the largest are
// brought to a common scale (the largest near 2^900, the smallest still above 2^-1000 with all
// 53 bits, so scaling is exact) and summed exactly; the rest total less than 2^-995 there. A
// partial sum of at least 2^-990 decides the sign; a smaller one replaces its terms by its
// components and the sum is taken again, some 1890 binades lower (at most three rounds for sums of
// products of doubles).
int sign_of_scaled_sum(Scaled* terms, int count)
{
    for (;;) {
        int top = std::numeric_limits<int>::min();
        for (int t = 0; t < count; ++t)
            if (terms[t].mantissa != 0.0) top = std::max(top, magnitude_exponent(terms[t]));
        if (top == std::numeric_limits<int>::min()) return 0;
        const int shift = 900 - top;
        double in[max_terms];
        Scaled out[max_terms];
        int in_count = 0;
        int out_count = 0;
        for (int t = 0; t < count; ++t) {
            if (terms[t].mantissa == 0.0) continue;
            if (magnitude_exponent(terms[t]) + shift >= -1000)
                in[in_count++] = std::ldexp(terms[t].mantissa, terms[t].exponent + shift);
            else
                out[out_count++] = terms[t];
        }
        double expansion[max_terms];
        const int size = grow_expansion(in, in_count, expansion);
        double largest = 0.0;
        for (int k = 0; k < size; ++k) largest = std::max(largest, std::abs(expansion[k]));
        if (largest >= 0x1p-990 || out_count == 0) return sign_of_expansion(expansion, size);
        count = 0;
        for (int k = 0; k < size; ++k) {
            if (expansion[k] == 0.0) continue;
            Scaled s = split(expansion[k]);
            s.exponent -= shift;
            terms[count++] = s;
        }
        for (int t = 0; t < out_count; ++t) terms[count++] = out[t];
    }
}

// Any finite coordinates: differences, products and sums carry their exponents apart.
int scaled_exact_orientation(Vec2 a, Vec2 b, Vec2 c)
{
    Scaled acx[2], acy[2], bcx[2], bcy[2];
    scaled_diff(a.x, c.x, acx);
    scaled_diff(a.y, c.y, acy);
    scaled_diff(b.x, c.x, bcx);
    scaled_diff(b.y, c.y, bcy);
    Scaled terms[max_terms];
    int n = 0;
    // Mantissas in [0.5, 1): their products and error terms never underflow.
    const auto add_product = [&](const Scaled& p, const Scaled& q, bool negate) {
        double product = 0.0;
        double error = 0.0;
        two_product(negate ? -p.mantissa : p.mantissa, q.mantissa, product, error);
        terms[n++] = {product, p.exponent + q.exponent};
        terms[n++] = {error, p.exponent + q.exponent};
    };
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            add_product(acx[i], bcy[j], false);
            add_product(acy[i], bcx[j], true);
        }
    }
    // The split of each term puts its mantissa back in [0.5, 1), as magnitude_exponent expects.
    for (int t = 0; t < n; ++t) {
        const Scaled s = split(terms[t].mantissa);
        terms[t] = {s.mantissa, s.exponent + terms[t].exponent};
    }
    return sign_of_scaled_sum(terms, n);
}

} // namespace

int predicates::exact_orientation(Vec2 a, Vec2 b, Vec2 c)
{
    if (in_plain_range(a, b, c)) return plain_exact_orientation(a, b, c);
    return scaled_exact_orientation(a, b, c);
}

int orientation(Vec2 a, Vec2 b, Vec2 c)
{
    return predicates::orientation(a, b, c);
}

bool segments_touch(Vec2 p, Vec2 q, Vec2 a, Vec2 b)
{
    return predicates::segments_touch(p, q, a, b);
}

bool point_on_segment(Vec2 p, Vec2 a, Vec2 b)
{
    return predicates::point_on_segment(p, a, b);
}

bool enters_segment(const Segment& s, Vec2 p, Vec2 to, Vec2 reference)
{
    if (to == p) return false;
    const bool at_a = p == s.a;
    const bool at_b = p == s.b;
    const Vec2 end = at_a ? s.a : s.b;
    const Vec2 other = at_a ? s.b : s.a;
    const int to_side = predicates::orientation(s.a, s.b, to);
    if (to_side == 0) {
        if (!at_a && !at_b) return true; // along the line from inside the segment: over it
        // Collinear, so the signs of the differences on an axis the segment spans (exact) say
        // whether `to` lies past the end point or toward the other end.
        const bool use_x = other.x != end.x;
        const double ahead = use_x ? to.x - end.x : to.y - end.y;
        const double inward = use_x ? other.x - end.x : other.y - end.y;
        return (ahead > 0.0) == (inward > 0.0);
    }
    const int side = predicates::orientation(s.a, s.b, reference);
    if (side == 0 || to_side == side) return false;
    if (!at_a && !at_b) return true; // across the segment from inside it
    // From an end point to the far side: the start moved infinitesimally toward the reference
    // crosses the segment exactly when `to` lies on the other end's side of the line through the
    // end point and the reference (or on that line, through the end point itself).
    const int o = predicates::orientation(end, reference, to);
    return o == 0 || o == predicates::orientation(end, reference, other);
}

bool path_is_clear(const Obstacles& obstacles, Vec2 from, Vec2 to, Vec2 reference)
{
    const auto segments = obstacles.segments();
    bool clear = true;
    obstacles.visit_near({std::min(from.x, to.x), std::min(from.y, to.y)},
                         {std::max(from.x, to.x), std::max(from.y, to.y)}, [&](std::uint32_t k) {
                             const Segment& s = segments[k];
                             if (!predicates::segments_touch(from, to, s.a, s.b)) return true;
                             // Leaving a segment the particle sits on touches it only at the start.
                             if (predicates::point_on_segment(from, s.a, s.b) &&
                                 !enters_segment(s, from, to, reference))
                                 return true;
                             clear = false;
                             return false;
                         });
    return clear;
}

} // namespace meko
