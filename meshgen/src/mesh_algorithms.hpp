#pragma once

// The CGAL-based mesh algorithms and the all-pairs baseline (greedy_mesh is in spring_mesh.hpp).
// Every function takes a validated counter-clockwise hull.

#include <span>

#include "spring_mesh.hpp"

namespace meko::meshgen {

// Constrained Delaunay triangulation of the polygon's interior: hull and internal springs.
SpringMesh cdt_mesh(std::span<const Vec2> ccw_hull);

// Constrained Delaunay triangulation of the convex hull with the polygon as constraints: every
// edge outside the polygon becomes an external spring; fill triangles cover the polygon only.
SpringMesh cdt_hull_mesh(std::span<const Vec2> ccw_hull);

// Delaunay refinement of the polygon's interior with shape bound sin^2(min_angle_deg), optional
// longest edge (0 = none) and Lloyd iterations; boundary Steiner points join the hull loop.
SpringMesh refined_mesh(std::span<const Vec2> ccw_hull, double min_angle_deg, double max_edge,
                        int lloyd_iterations);

// Every pair of hull particles joined by a spring; fill triangles from the constrained Delaunay.
SpringMesh all_pairs_mesh(std::span<const Vec2> ccw_hull);

} // namespace meko::meshgen
