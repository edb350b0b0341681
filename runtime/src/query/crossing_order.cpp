// The exact order of two crossings along a ray, for the rare rays that pass two hull edges (or an
// edge and an obstacle segment) at places their fractions in double cannot tell apart. The fraction
// of the crossing with line(a, b) is t = cross(a - from, b - a) / cross(to - from, b - a); two of
// them compare by the sign of n1 d2 - n2 d1 (times the signs of d1 and d2), a degree-4 polynomial
// evaluated exactly as a sum of doubles (Shewchuk's expansions, with zero elimination).

#include "query/crossing_order.hpp"

#include <cmath>
#include <initializer_list>

#include "contact/exact_sums.hpp"

namespace meko {
namespace {

using predicates::two_diff;
using predicates::two_product;
using predicates::two_sum;

// A sum of doubles kept exactly: non-overlapping components, smallest first, no zeros.
template <int Capacity>
struct Expansion {
    double term[Capacity];
    int size = 0;

    // Adds b exactly (Grow-Expansion with zero elimination).
    void add(double b)
    {
        int kept = 0;
        double q = b;
        for (int i = 0; i < size; ++i) {
            double sum = 0.0, error = 0.0;
            two_sum(q, term[i], sum, error);
            q = sum;
            if (error != 0.0) term[kept++] = error;
        }
        if (q != 0.0) term[kept++] = q;
        size = kept;
    }
    void add_product(double a, double b)
    {
        double product = 0.0, error = 0.0;
        two_product(a, b, product, error);
        add(error);
        add(product);
    }
    int sign() const { return size == 0 ? 0 : term[size - 1] > 0.0 ? 1 : -1; }
};

// a - b exactly, as two doubles.
struct Difference {
    double part[2];
};
Difference difference(double a, double b)
{
    Difference d;
    two_diff(a, b, d.part[1], d.part[0]);
    return d;
}

// cross(u, v) for exact differences u = (ux, uy), v = (vx, vy): at most 16 components.
Expansion<16> cross_of(const Difference& ux, const Difference& uy, const Difference& vx, const Difference& vy)
{
    Expansion<16> e;
    for (const double p : ux.part)
        for (const double q : vy.part) e.add_product(p, q);
    for (const double p : uy.part)
        for (const double q : vx.part) e.add_product(-p, q);
    return e;
}

// Every non-zero coordinate in [2^-100, 2^100]: the differences are multiples of 2^-152 below
// 2^101, so no product of up to four of them overflows or loses its error term to underflow.
bool in_range(std::initializer_list<Vec2> points)
{
    for (const Vec2 p : points) {
        for (const double v : {p.x, p.y}) {
            const double m = std::abs(v);
            if (m != 0.0 && (m < 0x1p-100 || m > 0x1p100)) return false;
        }
    }
    return true;
}

struct Fraction {
    Expansion<16> numerator, denominator;
};

Fraction crossing_fraction(Vec2 from, Vec2 to, Vec2 a, Vec2 b)
{
    const Difference ax = difference(a.x, from.x), ay = difference(a.y, from.y);
    const Difference ex = difference(b.x, a.x), ey = difference(b.y, a.y);
    const Difference dx = difference(to.x, from.x), dy = difference(to.y, from.y);
    return {cross_of(ax, ay, ex, ey), cross_of(dx, dy, ex, ey)};
}

double approximate(const Expansion<16>& e)
{
    double sum = 0.0;
    for (int i = 0; i < e.size; ++i) sum += e.term[i];
    return sum;
}

} // namespace

int crossing_order(Vec2 from, Vec2 to, Vec2 a1, Vec2 b1, Vec2 a2, Vec2 b2, bool& exact)
{
    const Fraction f1 = crossing_fraction(from, to, a1, b1);
    const Fraction f2 = crossing_fraction(from, to, a2, b2);
    exact = in_range({from, to, a1, b1, a2, b2});
    if (!exact) {
        const double t1 = approximate(f1.numerator) / approximate(f1.denominator);
        const double t2 = approximate(f2.numerator) / approximate(f2.denominator);
        return t1 < t2 ? -1 : t2 < t1 ? 1 : 0;
    }
    // n1 d2 - n2 d1, at most 2 * 2 * 16 * 16 components before elimination.
    Expansion<1024> difference_of_products;
    for (int i = 0; i < f1.numerator.size; ++i)
        for (int j = 0; j < f2.denominator.size; ++j)
            difference_of_products.add_product(f1.numerator.term[i], f2.denominator.term[j]);
    for (int i = 0; i < f2.numerator.size; ++i)
        for (int j = 0; j < f1.denominator.size; ++j)
            difference_of_products.add_product(-f2.numerator.term[i], f1.denominator.term[j]);
    return difference_of_products.sign() * f1.denominator.sign() * f2.denominator.sign();
}

} // namespace meko
