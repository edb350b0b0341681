// Coefficient modes (formulas documented in docs/meshgen.md, "Coefficients").

#include "coefficients.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "floor_rest.hpp"
#include "meko/world.hpp"
#include "polygon.hpp"
#include "quality.hpp"

namespace meko::meshgen {
namespace {

using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

EdgeKey key(std::uint32_t i, std::uint32_t j)
{
    return i < j ? EdgeKey{i, j} : EdgeKey{j, i};
}

double area_of(const SpringMesh& mesh, const AssetTriangle& t)
{
    return std::abs(triangle_area(mesh.positions[t.a], mesh.positions[t.b], mesh.positions[t.c]));
}

// Lumped masses: each triangle gives a third of its mass to each corner.
std::vector<double> calibrated_masses(const SpringMesh& mesh, double density)
{
    std::vector<double> mass(mesh.positions.size(), 0.0);
    for (const AssetTriangle& t : mesh.triangles) {
        const double share = density * area_of(mesh, t) / 3.0;
        mass[t.a] += share;
        mass[t.b] += share;
        mass[t.c] += share;
    }
    for (std::size_t i = 0; i < mass.size(); ++i)
        if (!(mass[i] > 0.0))
            throw std::logic_error("meshgen: particle " + std::to_string(i) + " lies on no fill triangle");
    return mass;
}

// van Gelder: k = E * (sum of the areas of the triangles on the spring) / L^2. Springs on no
// triangle use the mean triangle area, so long extra springs stay weak.
std::vector<double> calibrated_stiffness(const SpringMesh& mesh, const Material& material)
{
    std::map<EdgeKey, double> area_on_edge;
    double total_area = 0.0;
    for (const AssetTriangle& t : mesh.triangles) {
        const double area = area_of(mesh, t);
        total_area += area;
        area_on_edge[key(t.a, t.b)] += area;
        area_on_edge[key(t.b, t.c)] += area;
        area_on_edge[key(t.c, t.a)] += area;
    }
    const double mean_area =
        mesh.triangles.empty() ? 0.0 : total_area / static_cast<double>(mesh.triangles.size());
    std::vector<double> stiffness;
    stiffness.reserve(mesh.springs.size());
    for (const MeshSpring& s : mesh.springs) {
        const auto found = area_on_edge.find(key(s.i, s.j));
        const double area = found == area_on_edge.end() ? mean_area : found->second;
        const double length2 = length_squared(mesh.positions[s.i] - mesh.positions[s.j]);
        const double factor = s.kind == SpringKind::external ? material.external_factor : 1.0;
        stiffness.push_back(factor * material.stiffness * area / length2);
    }
    return stiffness;
}

void weight_raw(const SpringMesh& mesh, const Material& material, Asset& asset)
{
    asset.masses.assign(mesh.positions.size(), material.particle_mass);
    for (const MeshSpring& s : mesh.springs) {
        const SpringCoefficients& c = s.kind == SpringKind::hull ? material.hull : material.internal;
        const double factor = s.kind == SpringKind::external ? material.external_factor : 1.0;
        AssetSpring& out = asset.springs.emplace_back();
        out.stiffness = factor * c.stiffness;
        out.damping = factor * c.damping;
    }
}

void weight_calibrated(const SpringMesh& mesh, const Material& material, Asset& asset)
{
    asset.masses = calibrated_masses(mesh, material.density);
    const std::vector<double> stiffness = calibrated_stiffness(mesh, material);
    for (std::size_t k = 0; k < mesh.springs.size(); ++k) {
        const MeshSpring& s = mesh.springs[k];
        const double mi = asset.masses[s.i];
        const double mj = asset.masses[s.j];
        // A fraction of the critical damping 2 sqrt(k mu) of the spring's two-particle system.
        const double reduced_mass = mi * mj / (mi + mj);
        AssetSpring& out = asset.springs.emplace_back();
        out.stiffness = stiffness[k];
        out.damping = material.damping_ratio * 2.0 * std::sqrt(stiffness[k] * reduced_mass);
    }
}

// The material stiffness at which this mesh sags by the preset's fraction: the mesh weighted at
// stiffness 1, then scaled (sag falls as the stiffness rises; the masses do not depend on it).
double preset_stiffness(const SpringMesh& mesh, const Material& material)
{
    Material unit = material;
    unit.mode = CoefficientMode::calibrated;
    unit.stiffness = 1.0;
    Asset probe;
    weight_mesh(mesh, unit, probe);
    // As meshed, not centred: the search's floor solves start from the same coordinates as the mesh.
    probe.positions = mesh.positions;
    const double sag = material.sag > 0.0 ? material.sag : preset_sag(material.preset);
    const double stiffness = stiffness_scale_for_sag(probe, sag);
    // Stiffness E scales k by E and the damping by sqrt(E), so the stable step by 1 / sqrt(E).
    const double unit_step = stable_time_step(probe);
    // The world keeps its substeps a margin below the stable step (World::substep_margin).
    const double smallest_step = WorldDef{}.dt / (preset_substep_budget * World::substep_margin);
    if (!(unit_step > 0.0)) return stiffness;
    return std::min(stiffness, (unit_step / smallest_step) * (unit_step / smallest_step));
}

Vec2 centre_of_mass(std::span<const Vec2> positions, std::span<const double> masses)
{
    Vec2 sum;
    double total = 0.0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        sum += positions[i] * masses[i];
        total += masses[i];
    }
    return sum / total;
}

} // namespace

Material weight_mesh(const SpringMesh& mesh, const Material& chosen, Asset& asset)
{
    Material material = chosen;
    if (material.mode == CoefficientMode::preset) material.stiffness = preset_stiffness(mesh, material);
    asset.springs.clear();
    if (material.mode == CoefficientMode::raw)
        weight_raw(mesh, material, asset);
    else
        weight_calibrated(mesh, material, asset);
    const Vec2 centre = centre_of_mass(mesh.positions, asset.masses);
    asset.positions.clear();
    for (Vec2 p : mesh.positions) asset.positions.push_back(p - centre);
    for (std::size_t k = 0; k < mesh.springs.size(); ++k) {
        const MeshSpring& s = mesh.springs[k];
        AssetSpring& out = asset.springs[k];
        out.i = s.i;
        out.j = s.j;
        out.kind = s.kind;
        out.rest_length = length(mesh.positions[s.i] - mesh.positions[s.j]);
        out.stretch_stiffness = material.stretch_stiffness_factor * out.stiffness;
        out.stretch_damping = material.stretch_damping_factor * out.damping;
    }
    asset.hull.clear();
    for (std::uint32_t k = 0; k < mesh.hull_count; ++k) asset.hull.push_back(k);
    asset.triangles = mesh.triangles;
    asset.features = material.stretch_limit ? feature::stretch_limit : 0u;
    asset.model = {material.pressure, material.shape_stiffness, material.shape_linear};
    return material;
}

} // namespace meko::meshgen
