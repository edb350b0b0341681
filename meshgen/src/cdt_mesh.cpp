// cdt and cdt-hull: CGAL's constrained Delaunay triangulation with the hull edges as constraints.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "domain_marking.hpp"
#include "mesh_algorithms.hpp"

namespace meko::meshgen {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// No_constraint_intersection_tag: a validated hull has no crossing edges, so no point is constructed.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

Cdt triangulate(std::span<const Vec2> hull)
{
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> vertices;
    vertices.reserve(hull.size());
    for (std::size_t k = 0; k < hull.size(); ++k) {
        const auto v = cdt.insert(Kernel::Point_2(hull[k].x, hull[k].y));
        v->info() = static_cast<std::uint32_t>(k);
        vertices.push_back(v);
    }
    for (std::size_t k = 0; k < hull.size(); ++k)
        cdt.insert_constraint(vertices[k], vertices[(k + 1) % hull.size()]);
    return cdt;
}

// Consecutive hull particles are joined by a hull spring; the CDT's constrained edges are exactly these.
void add_hull_springs(SpringMesh& mesh)
{
    for (std::uint32_t k = 0; k < mesh.hull_count; ++k)
        mesh.springs.push_back({k, (k + 1) % mesh.hull_count, SpringKind::hull});
}

SpringMesh mesh_of(std::span<const Vec2> hull, bool with_external)
{
    const Cdt cdt = triangulate(hull);
    const auto level = nesting_levels(cdt);
    auto inside = [&](Cdt::Face_handle f) { return !cdt.is_infinite(f) && level.at(f) % 2 == 1; };

    SpringMesh mesh;
    mesh.positions.assign(hull.begin(), hull.end());
    mesh.hull_count = static_cast<std::uint32_t>(hull.size());
    add_hull_springs(mesh);
    for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
        if (cdt.is_constrained(*e)) continue;
        const auto f = e->first;
        const auto n = f->neighbor(e->second);
        const std::uint32_t i = f->vertex(Cdt::ccw(e->second))->info();
        const std::uint32_t j = f->vertex(Cdt::cw(e->second))->info();
        if (inside(f) && inside(n))
            mesh.springs.push_back({i, j, SpringKind::internal});
        else if (with_external)
            mesh.springs.push_back({i, j, SpringKind::external});
    }
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!inside(f)) continue;
        mesh.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    }
    put_springs_in_canonical_order(mesh); // the edge iterator's order depends on face addresses
    return mesh;
}

} // namespace

SpringMesh cdt_mesh(std::span<const Vec2> ccw_hull)
{
    return mesh_of(ccw_hull, false);
}

SpringMesh cdt_hull_mesh(std::span<const Vec2> ccw_hull)
{
    return mesh_of(ccw_hull, true);
}

} // namespace meko::meshgen
