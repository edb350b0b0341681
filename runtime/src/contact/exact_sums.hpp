#pragma once

#include <cmath>

// Error-free transformations of doubles (Knuth's two-sum, Dekker's two-difference, two-product by
// fma): a + b, a - b or a * b as a rounded result plus its exact error, the building blocks of the
// exact predicates (collision_predicates.cpp, query/crossing_order.cpp). Exact while nothing
// overflows (and, for products, while the error does not underflow). Only translation units compiled
// with the runtime's flags (-ffp-contract=off) may include this header.

namespace meko::predicates {

inline void two_sum(double a, double b, double& sum, double& error)
{
    sum = a + b;
    const double b_virtual = sum - a;
    const double a_virtual = sum - b_virtual;
    error = (a - a_virtual) + (b - b_virtual);
}

inline void two_diff(double a, double b, double& diff, double& error)
{
    diff = a - b;
    const double b_virtual = a - diff;
    const double a_virtual = diff + b_virtual;
    error = (a - a_virtual) + (b_virtual - b);
}

inline void two_product(double a, double b, double& product, double& error)
{
    product = a * b;
    error = std::fma(a, b, -product);
}

} // namespace meko::predicates
