#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "coefficients.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "mesh_algorithms.hpp"
#include "polygon.hpp"
#include "quality.hpp"

namespace meko::meshgen {
namespace {

// Refinement that would add more particles than this is refused before it starts.
constexpr double max_refined_particles = 200000.0;

void check_refinement_size(std::span<const Vec2> hull, const MeshOptions& options, std::string_view source)
{
    if (options.refine_max_edge <= 0.0) return;
    // An equilateral triangle of edge h covers sqrt(3)/4 h^2; twice as many triangles as particles.
    const double h = options.refine_max_edge;
    const double particles = std::abs(signed_area(hull)) / (std::sqrt(3.0) / 4.0 * h * h) / 2.0;
    if (particles > max_refined_particles)
        throw Error(std::string(source), "meshing.refine_max_edge",
                    std::to_string(h) + " would add about " +
                        std::to_string(static_cast<long long>(particles)) + " particles, more than " +
                        std::to_string(static_cast<long long>(max_refined_particles)));
}

// The centre of a polygon's bounding box.
Vec2 box_centre(std::span<const Vec2> polygon)
{
    Vec2 lo = polygon[0];
    Vec2 hi = polygon[0];
    for (Vec2 p : polygon) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    return (lo + hi) * 0.5;
}

// The polygon moved so that its bounding box is centred on the origin: the algorithms then work
// with small coordinates wherever the hull was drawn (the asset is centred anyway).
std::vector<Vec2> recentred(std::span<const Vec2> polygon, Vec2 centre)
{
    std::vector<Vec2> moved;
    moved.reserve(polygon.size());
    for (Vec2 p : polygon) moved.push_back(p - centre);
    return moved;
}

SpringMesh run(Algorithm algorithm, std::span<const Vec2> hull, const MeshOptions& options)
{
    switch (algorithm) {
    case Algorithm::greedy: return greedy_mesh(hull, options.min_angle_deg, options.greedy_finish);
    case Algorithm::cdt: return cdt_mesh(hull);
    case Algorithm::cdt_hull: return cdt_hull_mesh(hull);
    case Algorithm::refined:
        return refined_mesh(hull, options.refine_min_angle_deg, options.refine_max_edge,
                            options.lloyd_iterations);
    case Algorithm::all_pairs: return all_pairs_mesh(hull);
    }
    throw std::logic_error("meshgen: unknown algorithm");
}

// The contract of every mesh (docs/reliability.md): finite particles, each on some fill triangle,
// every fill triangle counter-clockwise with positive area as the asset's doubles give it. Checked
// on the algorithm's output and again once the mesh is moved to its centre of mass (which rounds);
// a mesh that breaks it (a sliver of nearly collinear hull vertices that rounding made flat or
// clockwise) is refused with an error instead of being returned.
void check_fill(std::span<const Vec2> positions, std::span<const AssetTriangle> triangles,
                Algorithm algorithm, std::string_view source)
{
    const std::string what = std::string(to_string(algorithm)) + " mesh: ";
    std::vector<bool> on_triangle(positions.size(), false);
    for (std::size_t k = 0; k < triangles.size(); ++k) {
        const AssetTriangle& t = triangles[k];
        const double area = triangle_area(positions[t.a], positions[t.b], positions[t.c]);
        if (!(area > 0.0))
            throw Error(std::string(source), "triangles[" + std::to_string(k) + "]",
                        what + "fill triangle of particles " + std::to_string(t.a) + ", " +
                            std::to_string(t.b) + ", " + std::to_string(t.c) +
                            " is flat or clockwise after rounding (nearly collinear hull vertices); "
                            "try another algorithm or resample spacing");
        on_triangle[t.a] = on_triangle[t.b] = on_triangle[t.c] = true;
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!std::isfinite(positions[i].x) || !std::isfinite(positions[i].y))
            throw Error(std::string(source), "particles[" + std::to_string(i) + "]",
                        what + "position is not finite");
        if (!on_triangle[i])
            throw Error(std::string(source), "particles[" + std::to_string(i) + "]",
                        what + "particle lies on no fill triangle");
    }
}

// The generator parameters that shaped this asset, as JSON object text.
std::string parameters_json(const MeshOptions& o, const Material& m, Algorithm algorithm)
{
    nlohmann::json p = nlohmann::json::object();
    if (algorithm == Algorithm::greedy) {
        p["min_angle_deg"] = o.min_angle_deg;
        p["greedy_finish"] = to_string(o.greedy_finish);
    }
    if (algorithm == Algorithm::refined) {
        p["refine_min_angle_deg"] = o.refine_min_angle_deg;
        p["refine_max_edge"] = o.refine_max_edge;
        p["lloyd_iterations"] = o.lloyd_iterations;
    }
    p["resample_spacing"] = o.resample_spacing;
    p["coefficients"] = to_string(m.mode);
    if (m.mode == CoefficientMode::preset) {
        p["preset"] = to_string(m.preset);
        p["sag"] = m.sag > 0.0 ? m.sag : preset_sag(m.preset);
    }
    if (m.mode == CoefficientMode::raw) {
        p["hull"] = {{"stiffness", m.hull.stiffness}, {"damping", m.hull.damping}};
        p["internal"] = {{"stiffness", m.internal.stiffness}, {"damping", m.internal.damping}};
        p["particle_mass"] = m.particle_mass;
    } else {
        p["stiffness"] = m.stiffness;
        p["damping_ratio"] = m.damping_ratio;
        p["density"] = m.density;
    }
    p["external_factor"] = m.external_factor;
    p["stretch_limit"] = m.stretch_limit;
    p["stretch_stiffness_factor"] = m.stretch_stiffness_factor;
    p["stretch_damping_factor"] = m.stretch_damping_factor;
    return p.dump();
}

// The hull resampled, validated again: at a needle-sharp corner the new particles can come a hair
// from edges they are no longer next to.
std::vector<Vec2> validated_resampling(std::span<const Vec2> hull, const HullSource& source)
{
    const std::vector<Vec2> resampled = resampled_hull(hull, source.options.resample_spacing, source.name);
    try {
        return normalised_hull(resampled, source.name);
    } catch (const Error& e) {
        throw Error(source.name, "meshing.resample_spacing",
                    "the hull resampled at this spacing is not valid: " + e.field() + ": " + e.problem());
    }
}

// Each particle's place on the hull's picture, from its rest position where the hull was drawn
// (`centre` is what the mesh was moved by); the image reference stays relative to the hull file.
AssetTexture baked_texture(const HullTexture& texture, std::span<const Vec2> meshed, Vec2 centre)
{
    AssetTexture baked;
    if (!texture.textured()) return baked;
    baked.image = texture.image;
    baked.width = texture.width;
    baked.height = texture.height;
    baked.metres_per_pixel = texture.metres_per_pixel;
    baked.skirt = texture.skirt;
    baked.coords.reserve(meshed.size());
    for (Vec2 p : meshed) baked.coords.push_back(texture_coordinate(texture, p + centre));
    return baked;
}

} // namespace

Asset build_mesh(const HullSource& source, Algorithm algorithm)
{
    validate_settings(source.material, source.options, source.name);
    // Validated where drawn, then again after the move (which rounds coordinates).
    const std::vector<Vec2> drawn = normalised_hull(source.hull, source.name);
    const Vec2 centre = box_centre(drawn);
    std::vector<Vec2> hull = normalised_hull(recentred(drawn, centre), source.name);
    if (source.options.resample_spacing > 0.0) hull = validated_resampling(hull, source);
    if (algorithm == Algorithm::refined) check_refinement_size(hull, source.options, source.name);

    const auto start = std::chrono::steady_clock::now();
    const SpringMesh mesh = run(algorithm, hull, source.options);
    const auto stop = std::chrono::steady_clock::now();
    check_fill(mesh.positions, mesh.triangles, algorithm, source.name);

    Asset asset;
    asset.name = source.name;
    asset.generator = to_string(algorithm);
    asset.source_hash = source.source_hash;
    const Material used = weight_mesh(mesh, source.material, asset);
    asset.parameters = parameters_json(source.options, used, algorithm);
    check_fill(asset.positions, asset.triangles, algorithm, source.name);
    asset.texture = baked_texture(source.texture, mesh.positions, centre);
    count_elements(asset, asset.metrics);
    asset.metrics.build_ms = std::chrono::duration<double, std::milli>(stop - start).count();
    return asset;
}

Asset bake(const HullSource& source, Algorithm algorithm)
{
    Asset asset = build_mesh(source, algorithm);
    const double build_ms = asset.metrics.build_ms;
    asset.metrics = measure_quality(asset);
    asset.metrics.build_ms = build_ms;
    validate_asset(asset, source.name);
    return asset;
}

} // namespace meko::meshgen
