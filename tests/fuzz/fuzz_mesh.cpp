// Fuzz target: random simple and self-touching polygons through every mesh algorithm. Each gives a
// valid mesh (validate_asset passes, its hull keeps every vertex, its fill triangles tile the
// polygon, its quality can be measured) or a clean meko::Error; nothing else.
//
// Input: byte 0 the polygon's kind, byte 1 the meshing options, byte 2 the scale and position, the
// rest the vertices (kinds below).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "fuzz_support.hpp"
#include "meko/asset_io.hpp"
#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "meko/shape_keeping.hpp"

namespace {

using meko::Vec2;

constexpr std::size_t max_vertices = 40;      // keeps one input well under a second
constexpr std::size_t quality_particles = 80; // measure_quality (eigenvalues) on the small meshes

// Kind 0: vertices straight from byte pairs on a small integer grid (any polygon: crossing,
// touching, collinear, duplicated, either orientation).
std::vector<Vec2> grid_polygon(std::span<const std::uint8_t> bytes)
{
    std::vector<Vec2> polygon;
    for (std::size_t i = 0; i + 1 < bytes.size() && polygon.size() < max_vertices; i += 2)
        polygon.push_back({static_cast<double>(static_cast<std::int8_t>(bytes[i])),
                           static_cast<double>(static_cast<std::int8_t>(bytes[i + 1]))});
    return polygon;
}

// Kind 1: a star-shaped polygon, simple by construction: a radius per byte pair at increasing
// angles (the second byte adds to the angle step), strongly concave when radii alternate.
std::vector<Vec2> star_polygon(std::span<const std::uint8_t> bytes)
{
    std::vector<double> steps;
    std::vector<double> radii;
    for (std::size_t i = 0; i + 1 < bytes.size() && radii.size() < max_vertices; i += 2) {
        radii.push_back(1.0 + bytes[i]);
        steps.push_back(1.0 + bytes[i + 1]);
    }
    double total = 0.0;
    for (double s : steps) total += s;
    std::vector<Vec2> polygon;
    double angle = 0.0;
    for (std::size_t k = 0; k < radii.size(); ++k) {
        polygon.push_back({radii[k] * std::cos(angle), radii[k] * std::sin(angle)});
        angle += 2.0 * std::numbers::pi * steps[k] / total;
    }
    return polygon;
}

// Kind 2: a star polygon with one vertex moved onto another vertex or onto the middle of a
// non-adjacent edge: a polygon that touches itself, which every algorithm must refuse.
std::vector<Vec2> touching_polygon(std::span<const std::uint8_t> bytes)
{
    std::vector<Vec2> polygon = star_polygon(bytes.empty() ? bytes : bytes.subspan(1));
    const std::size_t n = polygon.size();
    if (n < 5 || bytes.empty()) return polygon;
    const std::size_t moved = bytes[0] % n;
    const std::size_t target = (moved + 2 + (bytes[0] >> 4) % (n - 3)) % n;
    if ((bytes[0] & 0x08u) != 0)
        polygon[moved] = polygon[target];
    else
        polygon[moved] = 0.5 * (polygon[target] + polygon[(target + 1) % n]);
    return polygon;
}

meko::meshgen::HullSource hull_source(std::uint8_t kind, std::uint8_t options, std::uint8_t placement,
                                      std::span<const std::uint8_t> bytes)
{
    meko::meshgen::HullSource source;
    source.name = "fuzz";
    switch (kind % 3) {
    case 0: source.hull = grid_polygon(bytes); break;
    case 1: source.hull = star_polygon(bytes); break;
    default: source.hull = touching_polygon(bytes); break;
    }
    // Powers of two keep the shape exact; the offset moves it far from the origin.
    const double scale = std::ldexp(1.0, (placement & 0x0f) - 8);
    const double offset = (placement & 0x10u) != 0 ? 1.0e4 : 0.0;
    for (Vec2& p : source.hull) p = scale * p + Vec2{offset, -offset};
    meko::meshgen::MeshOptions& o = source.options;
    o.min_angle_deg = 5.0 * (options & 0x07u);
    o.greedy_finish = static_cast<meko::meshgen::GreedyFinish>(((options >> 3) & 0x03u) % 3);
    o.refine_min_angle_deg = (options & 0x20u) != 0 ? 30.0 : 20.7;
    o.resample_spacing = (options & 0x40u) != 0 ? 16.0 * scale : 0.0;
    source.material.mode = (options & 0x80u) != 0 ? meko::meshgen::CoefficientMode::calibrated
                                                  : meko::meshgen::CoefficientMode::raw;
    return source;
}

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
    for (const meko::AssetTriangle& t : asset.triangles) {
        meko::fuzz::check(triangle_area(asset, t) > 0.0, "a fill triangle is flat or clockwise");
        tiled += triangle_area(asset, t);
    }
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
    mesh_with_every_algorithm(hull_source(data[0], data[1], data[2], {data + 3, size - 3}));
    return 0;
}
