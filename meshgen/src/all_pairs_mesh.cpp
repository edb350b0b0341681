// all-pairs: the paper's stable but slow baseline, every particle joined to every other.

#include "mesh_algorithms.hpp"
#include "polygon.hpp"

namespace meko::meshgen {
namespace {

bool convex(std::span<const Vec2> ccw_hull)
{
    const std::size_t n = ccw_hull.size();
    for (std::size_t k = 0; k < n; ++k) {
        const Vec2 a = ccw_hull[k];
        const Vec2 b = ccw_hull[(k + 1) % n];
        const Vec2 c = ccw_hull[(k + 2) % n];
        if (cross(b - a, c - b) < 0.0) return false;
    }
    return true;
}

} // namespace

SpringMesh all_pairs_mesh(std::span<const Vec2> ccw_hull)
{
    SpringMesh mesh = cdt_mesh(ccw_hull);
    mesh.springs.clear();
    const auto n = mesh.hull_count;
    // In a convex hull every diagonal is inside; skipping the O(n) test keeps large hulls fast.
    const bool all_inside = convex(ccw_hull);
    mesh.springs.reserve(std::size_t{n} * (n - 1) / 2);
    for (std::uint32_t i = 0; i < n; ++i) {
        for (std::uint32_t j = i + 1; j < n; ++j) {
            SpringKind kind = SpringKind::external;
            if (j == i + 1 || (i == 0 && j == n - 1))
                kind = SpringKind::hull;
            else if (all_inside || diagonal_inside(ccw_hull, i, j))
                kind = SpringKind::internal;
            mesh.springs.push_back({i, j, kind});
        }
    }
    return mesh;
}

} // namespace meko::meshgen
