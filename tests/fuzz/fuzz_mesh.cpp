// Fuzz target: random simple and self-touching polygons through every mesh algorithm. Each gives a
// valid mesh (validate_asset passes, its hull keeps every vertex, its fill triangles are
// counter-clockwise, tile the polygon and reach every particle, its quality can be measured) or a
// clean meko::Error; nothing else.
//
// Input: byte 0 the polygon's kind, byte 1 the meshing options, byte 2 the scale and position, the
// rest the vertices (decoded by fuzz_mesh_input.hpp).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_mesh_input.hpp"
#include "fuzz_support.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/shape_keeping.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace {

using meko::Vec2;

constexpr std::size_t quality_particles = 80; // measure_quality (eigenvalues) on the small meshes

double triangle_area(const meko::Asset& asset, const meko::AssetTriangle& t)
{
    const Vec2 a = asset.positions[t.a];
    return 0.5 * cross(asset.positions[t.b] - a, asset.positions[t.c] - a);
}

// What a mesh of a validated hull must be.
void check_mesh(const meko::Asset& asset, std::size_t hull_vertices, bool may_add_hull_vertices)
{
    try {
        meko::validate_asset(asset, "mesh");
    } catch (const meko::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        meko::fuzz::fail("a mesh algorithm made an invalid asset");
    }
    const bool hull_kept =
        may_add_hull_vertices ? asset.hull.size() >= hull_vertices : asset.hull.size() == hull_vertices;
    if (!hull_kept)
        std::fprintf(stderr, "%s: hull %zu of %zu\n", asset.generator.c_str(), asset.hull.size(),
                     hull_vertices);
    meko::fuzz::check(hull_kept, "the mesh's hull lost or gained vertices");
    std::vector<Vec2> hull;
    for (std::uint32_t h : asset.hull) hull.push_back(asset.positions[h]);
    const double area = meko::polygon_area(hull);
    double tiled = 0.0;
    std::vector<bool> on_triangle(asset.positions.size(), false);
    for (const meko::AssetTriangle& t : asset.triangles) {
        meko::fuzz::check(triangle_area(asset, t) > 0.0, "a fill triangle is flat or clockwise");
        tiled += triangle_area(asset, t);
        on_triangle[t.a] = on_triangle[t.b] = on_triangle[t.c] = true;
    }
    meko::fuzz::check(std::find(on_triangle.begin(), on_triangle.end(), false) == on_triangle.end(),
                      "a particle lies on no fill triangle");
    meko::fuzz::check(area > 0.0 && std::abs(tiled - area) <= 1e-9 * area,
                      "the fill triangles do not tile the hull polygon");
    if (asset.positions.size() <= quality_particles) (void)meko::meshgen::measure_quality(asset);
}

void mesh_with_every_algorithm(const meko::meshgen::HullSource& source)
{
    std::size_t vertices = 0;
    try {
        vertices = meko::meshgen::normalised_hull(source.hull, "fuzz").size();
    } catch (const meko::Error&) {
        vertices = 0; // build_mesh must refuse it too
    }
    for (meko::meshgen::Algorithm algorithm : meko::meshgen::all_algorithms()) {
        meko::Asset asset;
        try {
            asset = meko::meshgen::build_mesh(source, algorithm);
        } catch (const meko::Error&) {
            continue;
        }
        meko::fuzz::check(vertices > 0, "a mesh was built from a hull that normalised_hull refuses");
        // Resampling and Delaunay refinement (which splits boundary edges) add hull vertices.
        check_mesh(asset, vertices,
                   source.options.resample_spacing > 0.0 || algorithm == meko::meshgen::Algorithm::refined);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 3) return 0;
    mesh_with_every_algorithm(meko::fuzz::mesh_input({data, size}));
    return 0;
}
