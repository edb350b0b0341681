#include "simplify.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

namespace meko::import {

Outline simplified(const Outline& outline, double tolerance)
{
    if (outline.size() < 4 || tolerance <= 0.0) return outline;
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    namespace PS = CGAL::Polyline_simplification_2;
    CGAL::Polygon_2<Kernel> polygon;
    for (const Vec2 p : outline) polygon.push_back(Kernel::Point_2(p.x, p.y));
    const CGAL::Polygon_2<Kernel> result = PS::simplify(polygon, PS::Squared_distance_cost(),
                                                        PS::Stop_above_cost_threshold(tolerance * tolerance));
    Outline out;
    out.reserve(result.size());
    for (const auto& p : result.vertices()) out.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
    return out;
}

} // namespace meko::import
