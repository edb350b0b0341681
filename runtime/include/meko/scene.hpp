#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meko/vec2.hpp"

namespace meko {

// How a body's drawn outline is kept (the source paper's sections 6-7, docs/paper.md); cosmetic, never
// changes physics.
enum class ShapeKeeping : std::uint8_t { none, perimeter, area };

// Time integrators, by the names used in scene files and on the command line. The explicit ones
// (paper_euler to rk4) have a largest stable step; implicit_euler (backward Euler, one Newton step)
// and xpbd (extended position-based dynamics) are stable at any step.
enum class Integrator : std::uint8_t {
    paper_euler,
    euler,
    symplectic_euler,
    verlet,
    rk2,
    rk4,
    implicit_euler,
    xpbd
};

// WorldDef::substeps and Scene::substeps ("auto" in files): the world picks the fewest substeps
// that keep every body stable.
inline constexpr int auto_substeps = 0;

// Fixed steps through an accumulator (default), or the paper's dt = last frame's duration.
enum class TimeStepping : std::uint8_t { fixed, variable };

// Scene-file names: "none", "perimeter", "area"; "paper-euler", "euler", "symplectic-euler",
// "verlet", "rk2", "rk4", "implicit-euler", "xpbd"; "fixed", "variable".
const char* to_string(ShapeKeeping value);
const char* to_string(Integrator value);
const char* to_string(TimeStepping value);
// Parses a scene-file name; std::nullopt when unknown.
std::optional<ShapeKeeping> parse_shape_keeping(std::string_view name);
std::optional<Integrator> parse_integrator(std::string_view name);
std::optional<TimeStepping> parse_time_stepping(std::string_view name);

// Contact response against static obstacles.
struct ContactSettings {
    // Normal velocity kept after a bounce, in [0, 1]; 1 = the paper's elastic bounce, for hits faster
    // than 0.25 m/s (slower ones do not bounce, so resting contact stays at rest).
    double restitution = 0.0;
    double friction = 0.5; // Coulomb-like tangential velocity loss on contact, in [0, 1]
    bool bodies = true;    // bodies collide with each other (hull particles against hull edges)
    bool self = false;     // a body's hull particles also collide with its own hull edges
};

// Box2D-style collision filter bits: bodies A and B touch when
// (A.category & B.mask) != 0 and (B.category & A.mask) != 0.
constexpr std::uint32_t default_category = 1u;
constexpr std::uint32_t default_mask = 0xffffffffu;

// One body placed in a scene.
struct SceneBody {
    std::filesystem::path asset; // asset path as written (relative to the scene file)
    Vec2 position;               // where the asset's centre of mass goes
    Vec2 velocity;               // initial velocity of every particle
    double rotation = 0.0;       // radians, counter-clockwise, about the centre of mass
    double scale = 1.0;          // uniform scale of rest positions and lengths, > 0
    ShapeKeeping shape_keeping = ShapeKeeping::none;
    std::optional<bool> stretch_limit;         // overrides the asset's stretch_limit flag
    double stiffness_scale = 1.0;              // multiplies every spring stiffness, > 0
    double damping_scale = 1.0;                // multiplies every spring damping, >= 0
    std::uint32_t category = default_category; // collision filter: what this body is
    std::uint32_t mask = default_mask;         // collision filter: what it touches
    // Override the asset's body model (asset.hpp BodyModel): gas pressure (N/m, >= 0), shape
    // matching stiffness and linear fraction (each in [0, 1]); unset = the asset's.
    std::optional<double> pressure;
    std::optional<double> shape_stiffness;
    std::optional<double> shape_linear;
};

// A scene: gravity, static obstacles, bodies and time-stepping settings.
struct Scene {
    Vec2 gravity{0.0, -9.81};                 // m/s^2
    std::vector<std::vector<Vec2>> obstacles; // each a polyline of static segments (>= 2 points)
    std::vector<SceneBody> bodies;
    Integrator integrator = Integrator::symplectic_euler;
    TimeStepping stepping = TimeStepping::fixed;
    double dt = 1.0 / 120.0;      // fixed step (s), > 0
    int substeps = auto_substeps; // steps per dt, >= 1, or auto_substeps ("auto" in files)
    int workers = 1;              // threads sharing each step (0 = one per core); results do not depend on it
    bool sleeping = true;         // bodies at rest stop being integrated until woken (WorldDef::sleeping)
    ContactSettings contact;
    std::filesystem::path directory; // folder asset paths are relative to (set on load)
};

// Parses and validates .scene.json text; throws meko::Error naming `source` and the field.
Scene decode_scene_json(std::string_view text, std::string_view source);
// Reads a .scene.json file; asset paths are kept as written, `directory` is the file's folder.
Scene read_scene(const std::filesystem::path& path);
// Encodes a scene as .scene.json text (round-trips through decode_scene_json).
std::string encode_scene_json(const Scene& scene);
// The asset path of `body` resolved against the scene's directory.
std::filesystem::path resolve_asset_path(const Scene& scene, const SceneBody& body);

} // namespace meko
