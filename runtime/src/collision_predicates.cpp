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

void two_sum(double a, double b, double& sum, double& error)
{
    sum = a + b;
    const double b_virtual = sum - a;
    const double a_virtual = sum - b_virtual;
    error = (a - a_virtual) + (b - b_virtual);
}

void two_diff(double a, double b, double& diff, double& error)
{
    diff = a - b;
    const double b_virtual = a - diff;
    const double a_virtual = diff + b_virtual;
    error = (a - a_virtual) + (b_virtual - b);
}

void two_product(double a, double b, double& product, double& error)
{
    product = a * b;
    error = std::fma(a, b, -product);
}

// Sum of up to 16 doubles as a non-overlapping expansion (Shewchuk's Grow-Expansion); the sign of the
// sum is the sign of its largest non-zero component, which is the last one.
int sign_of_exact_sum(const double* terms, int count)
{
    double expansion[17] = {};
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
    for (int k = size - 1; k >= 0; --k) {
        if (expansion[k] > 0.0) return 1;
        if (expansion[k] < 0.0) return -1;
    }
    return 0;
}

int exact_orientation(Vec2 a, Vec2 b, Vec2 c)
{
    double acx[2], acy[2], bcx[2], bcy[2];
    two_diff(a.x, c.x, acx[1], acx[0]);
    two_diff(a.y, c.y, acy[1], acy[0]);
    two_diff(b.x, c.x, bcx[1], bcx[0]);
    two_diff(b.y, c.y, bcy[1], bcy[0]);
    // det = acx * bcy - acy * bcx, each factor an exact two-term sum.
    double terms[16];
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
    const double bound = orientation_error_bound * (std::abs(left) + std::abs(right));
    if (det > bound) return 1;
    if (-det > bound) return -1;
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

bool path_is_clear(const Obstacles& obstacles, Vec2 from, Vec2 to)
{
    for (const Segment& s : obstacles.segments()) {
        if (!segments_touch(from, to, s.a, s.b)) continue;
        // Leaving a segment the particle sits on touches it only at the start.
        if (point_on_segment(from, s.a, s.b) && orientation(s.a, s.b, to) != 0) continue;
        return false;
    }
    return true;
}

} // namespace meko
