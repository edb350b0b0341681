// refined: CGAL Delaunay refinement (Delaunay_mesher_2) of the polygon's interior, then optional
// Lloyd smoothing. Adds interior particles and splits hull edges where they are encroached.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/lloyd_optimize_mesh_2.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "domain_marking.hpp"
#include "mesh_algorithms.hpp"

namespace meko::meshgen {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using FaceBase = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Vertex = Cdt::Vertex_handle;

Cdt constrained_polygon(std::span<const Vec2> hull, Vertex& first)
{
    Cdt cdt;
    std::vector<Vertex> vertices;
    vertices.reserve(hull.size());
    for (Vec2 p : hull) vertices.push_back(cdt.insert(Kernel::Point_2(p.x, p.y)));
    for (std::size_t k = 0; k < hull.size(); ++k)
        cdt.insert_constraint(vertices[k], vertices[(k + 1) % hull.size()]);
    first = vertices[0];
    return cdt;
}

// Re-marks the domain by nesting level: Lloyd smoothing flips edges, so the flags are recomputed.
void mark_inside(Cdt& cdt)
{
    const auto level = nesting_levels(cdt);
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
        f->set_in_domain(!cdt.is_infinite(f) && level.at(f) % 2 == 1);
}

// The boundary as a loop of directed edges with the inside on their left, starting at `first`.
std::vector<Vertex> boundary_loop(const Cdt& cdt, Vertex first)
{
    std::unordered_map<Vertex, Vertex> next;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->is_in_domain()) continue;
        for (int i = 0; i < 3; ++i) {
            if (!f->neighbor(i)->is_in_domain()) next[f->vertex(Cdt::ccw(i))] = f->vertex(Cdt::cw(i));
        }
    }
    std::vector<Vertex> loop{first};
    for (Vertex v = next.at(first); v != first; v = next.at(v)) {
        loop.push_back(v);
        if (loop.size() > next.size()) throw std::logic_error("refined mesh: boundary is not one loop");
    }
    return loop;
}

SpringMesh extract(const Cdt& cdt, Vertex first)
{
    SpringMesh mesh;
    std::unordered_map<Vertex, std::uint32_t> index;
    auto add = [&](Vertex v) {
        index.emplace(v, static_cast<std::uint32_t>(mesh.positions.size()));
        mesh.positions.push_back({v->point().x(), v->point().y()});
    };
    for (Vertex v : boundary_loop(cdt, first)) add(v);
    mesh.hull_count = static_cast<std::uint32_t>(mesh.positions.size());
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
        if (index.count(v) == 0) add(v);
    for (std::uint32_t k = 0; k < mesh.hull_count; ++k)
        mesh.springs.push_back({k, (k + 1) % mesh.hull_count, SpringKind::hull});
    for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
        const auto f = e->first;
        if (!f->is_in_domain() || !f->neighbor(e->second)->is_in_domain()) continue;
        mesh.springs.push_back({index.at(f->vertex(Cdt::ccw(e->second))),
                                index.at(f->vertex(Cdt::cw(e->second))), SpringKind::internal});
    }
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
        if (f->is_in_domain())
            mesh.triangles.push_back(
                {index.at(f->vertex(0)), index.at(f->vertex(1)), index.at(f->vertex(2))});
    put_springs_in_canonical_order(mesh); // the edge iterator's order depends on face addresses
    return mesh;
}

} // namespace

SpringMesh refined_mesh(std::span<const Vec2> ccw_hull, double min_angle_deg, double max_edge,
                        int lloyd_iterations)
{
    Vertex first;
    Cdt cdt = constrained_polygon(ccw_hull, first);
    const double s = std::sin(min_angle_deg * std::numbers::pi / 180.0);
    // No seeds: CGAL meshes the bounded components, which for a simple polygon is its interior.
    CGAL::refine_Delaunay_mesh_2(cdt, Criteria(s * s, max_edge));
    if (lloyd_iterations > 0)
        CGAL::lloyd_optimize_mesh_2(cdt, CGAL::parameters::max_iteration_number = lloyd_iterations);
    mark_inside(cdt);
    return extract(cdt, first);
}

} // namespace meko::meshgen
