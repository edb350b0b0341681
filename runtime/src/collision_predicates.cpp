#include <algorithm>
#include <cmath>

#include "meko/collision.hpp"

// Exact orientation for double inputs: a floating-point filter with Shewchuk's error bound, and an
// exact expansion sum when the filter cannot decide. Exact signs make every collision decision
// consistent: a particle is on one side of a segment's line, on it, or on the other side, never
// "both" through rounding. Requires IEEE doubles without fused contraction (-ffp-contract=off).

namespace meko {
namespace {

// (3 + 16 eps) eps with eps = 2^-53: the bound of Shewchuk's orient2d stage A.
constexpr double orientation_error_bound = 3.3306690738754716e-16;

template <class T>
void two_sum(T a, T b, T& sum, T& error)
{
    sum = a + b;
    const T b_virtual = sum - a;
    const T a_virtual = sum - b_virtual;
    error = (a - a_virtual) + (b - b_virtual);
}

template <class T>
void two_diff(T a, T b, T& diff, T& error)
{
    diff = a - b;
    const T b_virtual = a - diff;
    const T a_virtual = diff + b_virtual;
    error = (a - a_virtual) + (b_virtual - b);
}

template <class T>
void two_product(T a, T b, T& product, T& error)
{
    product = a * b;
    error = std::fma(a, b, -product);
}

// Sign of a sum of up to 16 numbers, summed into a non-overlapping expansion (Shewchuk's
// Grow-Expansion); the sign of the sum is the sign of its largest non-zero component, the last one.
template <class T>
int sign_of_exact_sum(const T* terms, int count)
{
    T expansion[17] = {};
    int size = 0;
    for (int t = 0; t < count; ++t) {
        T q = terms[t];
        for (int k = 0; k < size; ++k) {
            T sum = 0;
            T error = 0;
            two_sum(q, expansion[k], sum, error);
            expansion[k] = error;
            q = sum;
        }
        expansion[size++] = q;
    }
    for (int k = size - 1; k >= 0; --k) {
        if (expansion[k] > 0) return 1;
        if (expansion[k] < 0) return -1;
    }
    return 0;
}

template <class T>
int exact_orientation_in(T ax, T ay, T bx, T by, T cx, T cy)
{
    T acx[2], acy[2], bcx[2], bcy[2];
    two_diff(ax, cx, acx[1], acx[0]);
    two_diff(ay, cy, acy[1], acy[0]);
    two_diff(bx, cx, bcx[1], bcx[0]);
    two_diff(by, cy, bcy[1], bcy[0]);
    // det = acx * bcy - acy * bcx, each factor an exact two-term sum.
    T terms[16];
    int n = 0;
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            two_product(acx[i], bcy[j], terms[n], terms[n + 1]);
            n += 2;
            two_product(-acy[i], bcx[j], terms[n], terms[n + 1]);
            n += 2;
        }
    }
    return sign_of_exact_sum(terms, n);
}

// Error terms of products are exact only while they do not underflow: with a coordinate below
// 2^-400 the expansion runs in long double, whose wider exponent range holds them (x86-64).
int exact_orientation(Vec2 a, Vec2 b, Vec2 c)
{
    constexpr double tiny = 0x1p-400;
    bool has_tiny = false;
    for (double v : {a.x, a.y, b.x, b.y, c.x, c.y}) has_tiny = has_tiny || (v != 0.0 && std::abs(v) < tiny);
    if (has_tiny) {
        using L = long double;
        return exact_orientation_in<L>(a.x, a.y, b.x, b.y, c.x, c.y);
    }
    return exact_orientation_in(a.x, a.y, b.x, b.y, c.x, c.y);
}

bool boxes_overlap(Vec2 p, Vec2 q, Vec2 a, Vec2 b)
{
    return std::max(p.x, q.x) >= std::min(a.x, b.x) && std::max(a.x, b.x) >= std::min(p.x, q.x) &&
           std::max(p.y, q.y) >= std::min(a.y, b.y) && std::max(a.y, b.y) >= std::min(p.y, q.y);
}

} // namespace

int orientation(Vec2 a, Vec2 b, Vec2 c)
{
    const double left = (a.x - c.x) * (b.y - c.y);
    const double right = (a.y - c.y) * (b.x - c.x);
    const double det = left - right;
    const double magnitude = std::abs(left) + std::abs(right);
    const double bound = orientation_error_bound * magnitude;
    // The filter's bound assumes no underflow: products this small go to the exact path.
    if (magnitude > 0x1p-900) {
        if (det > bound) return 1;
        if (-det > bound) return -1;
    }
    return exact_orientation(a, b, c);
}

bool segments_touch(Vec2 p, Vec2 q, Vec2 a, Vec2 b)
{
    if (!boxes_overlap(p, q, a, b)) return false;
    const int o1 = orientation(a, b, p);
    const int o2 = orientation(a, b, q);
    if (o1 * o2 > 0) return false;
    const int o3 = orientation(p, q, a);
    const int o4 = orientation(p, q, b);
    if (o3 * o4 > 0) return false;
    // All four collinear: overlapping boxes of collinear segments mean overlapping segments.
    return true;
}

bool point_on_segment(Vec2 p, Vec2 a, Vec2 b)
{
    return boxes_overlap(p, p, a, b) && orientation(a, b, p) == 0;
}

bool enters_segment(const Segment& s, Vec2 p, Vec2 to, Vec2 reference)
{
    if (to == p) return false;
    const bool at_a = p == s.a;
    const bool at_b = p == s.b;
    const Vec2 end = at_a ? s.a : s.b;
    const Vec2 other = at_a ? s.b : s.a;
    const int to_side = orientation(s.a, s.b, to);
    if (to_side == 0) {
        if (!at_a && !at_b) return true; // along the line from inside the segment: over it
        // Collinear, so the signs of the differences on an axis the segment spans (exact) say
        // whether `to` lies past the end point or toward the other end.
        const bool use_x = other.x != end.x;
        const double ahead = use_x ? to.x - end.x : to.y - end.y;
        const double inward = use_x ? other.x - end.x : other.y - end.y;
        return (ahead > 0.0) == (inward > 0.0);
    }
    const int side = orientation(s.a, s.b, reference);
    if (side == 0 || to_side == side) return false;
    if (!at_a && !at_b) return true; // across the segment from inside it
    // From an end point to the far side: the start moved infinitesimally toward the reference
    // crosses the segment exactly when `to` lies on the other end's side of the line through the
    // end point and the reference (or on that line, through the end point itself).
    const int o = orientation(end, reference, to);
    return o == 0 || o == orientation(end, reference, other);
}

bool path_is_clear(const Obstacles& obstacles, Vec2 from, Vec2 to, Vec2 reference)
{
    const auto segments = obstacles.segments();
    bool clear = true;
    obstacles.visit_near({std::min(from.x, to.x), std::min(from.y, to.y)},
                         {std::max(from.x, to.x), std::max(from.y, to.y)}, [&](std::uint32_t k) {
                             const Segment& s = segments[k];
                             if (!segments_touch(from, to, s.a, s.b)) return true;
                             // Leaving a segment the particle sits on touches it only at the start.
                             if (point_on_segment(from, s.a, s.b) && !enters_segment(s, from, to, reference))
                                 return true;
                             clear = false;
                             return false;
                         });
    return clear;
}

} // namespace meko
