#pragma once

// meshgen's public API: hull sources in, baked assets out. CGAL stays inside meshgen's .cpp files.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meko/asset.hpp"
#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko::meshgen {

// Spring-mesh algorithms: the paper's greedy max-min angle, CGAL's constrained Delaunay of the
// polygon, CGAL's CDT of the convex hull (outside faces give external springs), CGAL Delaunay
// refinement (adds interior particles), and every pair of particles.
enum class Algorithm { greedy, cdt, cdt_hull, refined, all_pairs };

// "greedy", "cdt", "cdt-hull", "refined", "all-pairs".
const char* to_string(Algorithm algorithm);
// Parses an algorithm name; std::nullopt when unknown.
std::optional<Algorithm> parse_algorithm(std::string_view name);
// Every algorithm, in the order tables list them.
std::span<const Algorithm> all_algorithms();

// Stiffness (N/m) and damping (N*s/m) of one spring.
struct SpringCoefficients {
    double stiffness = 0.0;
    double damping = 0.0;
    bool operator==(const SpringCoefficients&) const = default;
};

// raw: per-kind coefficients and one mass per particle, as in the paper.
// calibrated: a material stiffness and density give per-spring stiffness and per-particle masses
// from triangle areas, so meshes of the same hull at different resolutions behave alike.
// preset: calibrated, with the stiffness found at bake time so that the body, resting on a floor
// under standard gravity, sags by its preset's fraction of its height (docs/meshgen.md, "Presets").
enum class CoefficientMode { raw, calibrated, preset };

// "raw", "calibrated", "preset".
const char* to_string(CoefficientMode mode);
// Parses a coefficient mode name; std::nullopt when unknown.
std::optional<CoefficientMode> parse_coefficient_mode(std::string_view name);

// Materials named by how a body looks at rest: how far it sags under its own weight on a floor.
enum class MaterialPreset { jelly, rubber, firm };

// "jelly", "rubber", "firm".
const char* to_string(MaterialPreset preset);
// Parses a preset name; std::nullopt when unknown.
std::optional<MaterialPreset> parse_material_preset(std::string_view name);
// Every preset, softest first.
std::span<const MaterialPreset> all_material_presets();
// The sag that defines a preset, as a fraction of the body's height: 0.10, 0.03, 0.01.
double preset_sag(MaterialPreset preset);

// A preset's stiffness never asks for more symplectic Euler substeps of a World's default step
// (1/120 s) than the world takes (World::max_auto_substeps, with its substep_margin), so a preset
// body never outruns its world: a mesh too weak to carry its preset within them (slivers, tiny edges) gets
// the stiffest material it can, and sags more than its preset (meko bake warns; a refined mesh helps).
inline constexpr int preset_substep_budget = World::max_auto_substeps;

// Standard gravity (m/s^2), under which presets are computed.
inline constexpr double standard_gravity = 9.81;

// How a hull's springs and masses are derived. Its fields, their .hull.json keys and ranges are
// listed once, in meshgen/src/settings_fields.hpp (the hull reader, writer and validate_settings).
struct Material {
    CoefficientMode mode = CoefficientMode::preset;
    MaterialPreset preset = MaterialPreset::rubber; // preset mode: which preset
    double sag = 0.0;                               // preset mode: sag fraction instead, 0 = the preset's
    SpringCoefficients hull{2000.0, 10.0};          // raw mode: hull springs
    SpringCoefficients internal{2000.0, 10.0};      // raw mode: internal springs
    double particle_mass = 1.0;                     // raw mode: kg per particle
    double stiffness = 2000.0;                      // calibrated mode: material stiffness (N/m)
    double damping_ratio = 0.5;             // calibrated and preset: fraction of critical damping per spring
    double density = 1.0;                   // calibrated and preset: kg per square unit
    double external_factor = 0.25;          // external springs' coefficients = factor * internal's
    bool stretch_limit = false;             // bake the stretch-limit feature flag
    double stretch_stiffness_factor = 10.0; // stretch stiffness = factor * stiffness
    double stretch_damping_factor = 10.0;   // stretch damping = factor * damping
    // The asset's body model (meko::BodyModel): gas pressure (N/m), shape matching stiffness and
    // linear fraction; all 0 = plain springs.
    double pressure = 0.0;
    double shape_stiffness = 0.0;
    double shape_linear = 0.0;
    bool operator==(const Material&) const = default;
};

// How greedy finishes the faces its stop angle leaves with more than three particles: not at all
// (the paper's algorithm exactly; such faces can shear, see floppy modes), by greedy without a stop
// angle inside them, or by each face's constrained Delaunay triangulation (the default).
enum class GreedyFinish { none, greedy, cdt };

// "none", "greedy", "cdt".
const char* to_string(GreedyFinish finish);
// Parses a greedy finish name; std::nullopt when unknown.
std::optional<GreedyFinish> parse_greedy_finish(std::string_view name);

// Meshing parameters (listed once, like Material's, in meshgen/src/settings_fields.hpp).
struct MeshOptions {
    double min_angle_deg = 15.0; // greedy: stop when the best candidate's min angle is below
    GreedyFinish greedy_finish = GreedyFinish::cdt; // greedy: how faces left open are finished
    double refine_min_angle_deg = 20.7;             // refined: Delaunay refinement angle bound
    double refine_max_edge = 0.0;                   // refined: longest allowed edge, 0 = no bound
    int lloyd_iterations = 0;                       // refined: Lloyd smoothing iterations after refinement
    double resample_spacing = 0.0; // resample the hull to this particle spacing first, 0 = off
    bool operator==(const MeshOptions&) const = default;
};

// The picture a hull was traced from and where the hull lies on it (.hull.json "texture"): a hull
// point (x, y) is at pixel ((x - origin.x) / metres_per_pixel, (origin.y - y) / metres_per_pixel)
// from the picture's top-left corner. An empty image = no picture.
struct HullTexture {
    std::string image;       // path of the PNG, relative to the hull file's folder, '/' separators
    std::uint32_t width = 0; // picture size in pixels
    std::uint32_t height = 0;
    double metres_per_pixel = 0.0; // hull units per pixel, > 0
    Vec2 origin;                   // hull coordinates of the picture's top-left corner
    double skirt = 0.0; // how far the picture's rim reaches outside the hull (m): the import tolerance
    bool textured() const { return !image.empty(); }
    bool operator==(const HullTexture&) const = default;
};

// The texture coordinate (u, v) of hull point `p` on `texture`'s picture (u right, v down, 1 = the
// picture's width or height).
Vec2 texture_coordinate(const HullTexture& texture, Vec2 p);

// A hull source (.hull.json): the drawn polygon plus material and meshing options.
struct HullSource {
    std::string name;
    std::vector<Vec2> hull; // as drawn (either orientation)
    Material material;
    MeshOptions options;
    std::uint64_t source_hash = 0; // FNV-1a 64 of the file bytes it was read from, 0 if none
    HullTexture texture;           // the picture it was traced from, if any
};

// Parses and validates .hull.json text; throws meko::Error naming `source` and the field.
HullSource decode_hull_json(std::string_view text, std::string_view source);
// Reads a .hull.json file.
HullSource read_hull_file(const std::filesystem::path& path);
// Encodes a hull source as .hull.json text (round-trips through decode_hull_json).
std::string encode_hull_json(const HullSource& source);

// Longest refine_max_edge and resample_spacing accepted (scene units).
inline constexpr double max_mesh_length = 1.0e6;
// A hull's bounding-box diagonal must be at least this fraction of its largest coordinate
// magnitude, so that the near-duplicate tolerance (1e-9 of the diagonal) stays above the
// coordinates' rounding; hulls are meshed re-centred, so any position with that precision works.
inline constexpr double min_relative_extent = 1.0e-6;
// Largest coordinate magnitude and smallest bounding-box diagonal of a hull: beyond them squared
// lengths, areas and masses leave the double range.
inline constexpr double max_hull_coordinate = 1.0e100;
inline constexpr double min_hull_extent = 1.0e-100;
// Largest hull (after resampling) accepted, in vertices.
inline constexpr std::size_t max_hull_vertices = 100000;

// Validates a polygon (>= 3 vertices, finite, extent precise relative to its position, no near-duplicates, no
// crossing or touching edges, non-zero area) and returns it counter-clockwise; throws meko::Error naming
// `source` with the first problem check_hull() (hull_check.hpp) finds.
std::vector<Vec2> normalised_hull(std::span<const Vec2> polygon, std::string_view source);

// Subdivides every edge of a counter-clockwise hull longer than `spacing` into equal parts no
// longer than `spacing`; the original vertices are kept. Throws meko::Error naming `source`.
std::vector<Vec2> resampled_hull(std::span<const Vec2> ccw_hull, double spacing, std::string_view source);

// Checks a material's and meshing options' ranges; throws meko::Error naming `source` and the field.
void validate_settings(const Material& material, const MeshOptions& options, std::string_view source);

// Builds and weights a mesh of `source` with `algorithm`, centred on its centre of mass; the
// metrics hold only the counts and build_ms (bake() measures the rest).
Asset build_mesh(const HullSource& source, Algorithm algorithm);

// Builds, weights and measures a mesh of `source` with `algorithm`, centred on its centre of mass.
// A textured hull gives a textured asset whose image reference is still the hull's (relative to
// the hull file's folder): place_texture() moves it beside the asset file.
Asset bake(const HullSource& source, Algorithm algorithm);

// Where an asset's picture goes once the asset is written to `asset_file`: beside it, named after
// the hull with the picture's extension ("blob.png"), so an asset and its picture travel together.
std::filesystem::path placed_texture_path(const Asset& asset, const std::filesystem::path& asset_file);
// Copies a baked asset's picture (its reference relative to `hull_folder`) to
// placed_texture_path() and points the reference at the copy (its file name). Written atomically,
// and not at all when the copy already holds the same bytes. Untextured assets are left alone.
// Throws meko::Error naming the picture when it cannot be read.
void place_texture(Asset& asset, const std::filesystem::path& hull_folder,
                   const std::filesystem::path& asset_file);

// Measures an asset's mesh quality (angles, rigidity, stable time step); build_ms is left as is.
QualityMetrics measure_quality(const Asset& asset);

// How an asset rests on a floor under its own weight (standard gravity, drawn upright, particles
// that touch the floor held where they land): its sag, the fraction of its height it loses, and
// whether it rests at all (false when the springs cannot hold it: a fill triangle turns over or no
// equilibrium is found, as with the paper's raw material on most imported sprites).
struct Sag {
    double fraction = 0.0;
    bool rests = false;
};

// The static equilibrium behind presets (meshgen/src/floor_rest.cpp).
Sag predicted_sag(const Asset& asset);

// The sag of a material on a mesh as the user reads it: "3.0%", or "collapses".
std::string sag_text(const Sag& sag);

} // namespace meko::meshgen
