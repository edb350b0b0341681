#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meko/vec2.hpp"

namespace meko {

// What a spring joins: two consecutive hull particles, two particles across the body's interior,
// or two particles across a concavity outside the body (weaker, the paper's "external" springs).
enum class SpringKind : std::uint8_t { hull = 0, internal = 1, external = 2 };

// Number of spring kinds, for per-kind tables.
inline constexpr int spring_kind_count = 3;

// "hull", "internal" or "external".
const char* to_string(SpringKind kind);

// One baked spring. Coefficients are in scene units (N/m, N*s/m with masses in kg).
struct AssetSpring {
    std::uint32_t i = 0;            // first particle index
    std::uint32_t j = 0;            // second particle index
    double rest_length = 0.0;       // length at rest, > 0
    double stiffness = 0.0;         // Hooke stiffness k, >= 0
    double damping = 0.0;           // damping pk along the spring, >= 0
    double stretch_stiffness = 0.0; // stiffness while longer than rest length (stretch limit on), >= 0
    double stretch_damping = 0.0;   // damping while longer than rest length (stretch limit on), >= 0
    SpringKind kind = SpringKind::internal;
};

// A fill triangle over three particles, counter-clockwise at rest.
struct AssetTriangle {
    std::uint32_t a = 0;
    std::uint32_t b = 0;
    std::uint32_t c = 0;
};

// Feature flags stored in an asset: what the baked data asks of the runtime.
namespace feature {
inline constexpr std::uint32_t stretch_limit = 1u << 0; // springs use stretch coefficients when long
inline constexpr std::uint32_t all = stretch_limit;     // every flag this version knows
} // namespace feature

// Mesh quality measured by meshgen when baking. Angles in degrees, time in seconds. Each field has
// its row (name, label, unit, binary version) in the runtime's field table, which the codecs,
// validation, `meko inspect`, the reports and the editor read: add a field there too.
struct QualityMetrics {
    std::uint32_t hull_particles = 0;    // particles on the hull loop
    std::uint32_t added_particles = 0;   // particles added inside by the mesher
    std::uint32_t hull_springs = 0;      // springs of kind hull
    std::uint32_t internal_springs = 0;  // springs of kind internal
    std::uint32_t external_springs = 0;  // springs of kind external
    std::uint32_t triangles = 0;         // fill triangles
    std::int32_t floppy_modes = 0;       // 2V - 3 - rank of the rigidity matrix (0 = rigid)
    double min_spring_angle_deg = 0.0;   // smallest angle between two springs at a particle
    double max_spring_angle_deg = 0.0;   // largest angle between angularly adjacent springs at a particle
    double min_triangle_angle_deg = 0.0; // smallest fill-triangle angle
    double max_triangle_angle_deg = 0.0; // largest fill-triangle angle
    double p5_min_angle_deg = 0.0;       // 5th percentile of the per-triangle minimum angle
    double worst_radius_edge = 0.0;      // largest circumradius / shortest edge over fill triangles
    double stable_dt = 0.0;              // largest stable symplectic Euler step, damping counted (s)
    double build_ms = 0.0;               // time meshgen took to build the mesh (ms)
    // The mode that limits the step (v^T M^-1 K v and v^T M^-1 C v of its unit shape v), from which the
    // runtime derives every integrator's stable step after stiffness and damping scales (0 = unknown).
    double critical_omega2 = 0.0;  // 1/s^2
    double critical_damping = 0.0; // 1/s
    bool operator==(const QualityMetrics&) const = default;
};

// Physical models a body can add to its springs, baked as the asset's defaults (a BodyDef overrides
// each). All zero: plain springs, and nothing is computed for them.
struct BodyModel {
    // Gas inside the hull (N/m: force per metre of hull edge, 2D). The gas is at this pressure at the
    // rest area, as is the air outside; squeezed to area A it pushes each hull edge outwards with
    // pressure * (rest_area / A - 1) per metre, so the rest shape stays the equilibrium and the
    // body resists losing area with a 2D bulk modulus equal to `pressure`. 0 = no gas.
    double pressure = 0.0;
    // Shape matching (Mueller et al. 2005): the fraction of the way each particle is pulled to its
    // goal (the rest shape, best fitted to the current particles) in a step of 1/60 s, in [0, 1];
    // other steps keep the same stiffness, so substeps do not change it. 0 = off, 1 = the body snaps
    // to its fitted rest shape every step.
    double shape_stiffness = 0.0;
    // How much of the goal's fit is a general area-preserving linear map rather than a rotation
    // (Mueller's beta, in [0, 1]): 0 = rigid goal, 1 = squash and stretch.
    double shape_linear = 0.0;
    bool operator==(const BodyModel&) const = default;
};

// The picture drawn on a body (docs/formats.md, "Texture"). Untextured assets leave it empty.
struct AssetTexture {
    // Where the picture is: a path relative to the folder of the asset file (`meko bake` copies the
    // picture there, named after the hull), with '/' separators. Empty = no texture.
    std::string image;
    std::uint32_t width = 0; // picture size in pixels, > 0 when textured
    std::uint32_t height = 0;
    double metres_per_pixel = 0.0; // size of a picture pixel on the body at rest (m, at body scale 1), > 0
    // How far the picture reaches outside the hull (m, at body scale 1): the import tolerance.
    // Renderers draw a skirt this wide along the hull so the sprite's rim is not clipped.
    double skirt = 0.0;
    // Texture coordinate of each particle (asset order): u = x / width and v = y / height of its rest
    // position on the picture, in pixels from the picture's top-left corner (v grows downwards).
    std::vector<Vec2> coords;
    bool textured() const { return !image.empty(); }
    bool operator==(const AssetTexture&) const = default;
};

// A baked soft body: everything the runtime needs, nothing it must compute.
// Rest positions are centred on the centre of mass.
struct Asset {
    std::string name;                     // human-readable name, from the hull source
    std::string generator;                // mesh algorithm, e.g. "greedy", "cdt"
    std::string parameters = "{}";        // generator parameters as JSON object text
    std::uint64_t source_hash = 0;        // FNV-1a 64 of the hull source bytes (0 if none)
    std::uint32_t features = 0;           // feature:: flags
    std::vector<Vec2> positions;          // rest position per particle
    std::vector<double> masses;           // mass per particle, > 0
    std::vector<AssetSpring> springs;     // all springs, any order
    std::vector<std::uint32_t> hull;      // hull loop as particle indices, counter-clockwise
    std::vector<AssetTriangle> triangles; // fill triangles for rendering
    QualityMetrics metrics;               // mesh quality at bake time
    BodyModel model;                      // default pressure and shape matching of bodies made from it
    AssetTexture texture;                 // the picture drawn on it, if any (since 1.3)
};

// Files: the binary .meko and the text .meko.json forms (docs/formats.md).

// Binary format version this runtime writes; it reads any minor version of this major.
inline constexpr std::uint16_t asset_major_version = 1;
inline constexpr std::uint16_t asset_minor_version = 3;

// Limits enforced on load so that a corrupt count cannot request absurd memory.
inline constexpr std::uint32_t max_asset_particles = 1u << 22;
inline constexpr std::uint32_t max_asset_springs = 1u << 24;
inline constexpr std::uint32_t max_asset_triangles = 1u << 23;
inline constexpr std::uint32_t max_asset_text_bytes = 1u << 20;
inline constexpr std::uint32_t max_texture_side = 1u << 16; // pixels

// On-disk form of an asset.
enum class AssetFormat { binary, json };

// Checks every field of an asset (counts, indices, finite numbers, positive masses and rest
// lengths, known feature flags); throws meko::Error naming `source` and the field.
void validate_asset(const Asset& asset, std::string_view source);

// Encodes an asset as a binary .meko file image (little-endian, CRC32-checked).
std::vector<std::byte> encode_asset_binary(const Asset& asset);
// Decodes and validates a binary .meko image; throws meko::Error naming `source`.
Asset decode_asset_binary(std::span<const std::byte> bytes, std::string_view source);

// Encodes an asset as .meko.json text.
std::string encode_asset_json(const Asset& asset);
// Decodes and validates .meko.json text; throws meko::Error naming `source`.
Asset decode_asset_json(std::string_view text, std::string_view source);

// Reads an asset file in either form (told apart by content, not extension).
Asset read_asset(const std::filesystem::path& path);
// Writes an asset atomically: a failed write leaves any previous file untouched.
void write_asset(const Asset& asset, const std::filesystem::path& path, AssetFormat format);

// The conventional file name suffix: ".meko" or ".meko.json".
const char* asset_extension(AssetFormat format);

} // namespace meko
