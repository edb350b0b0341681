#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko {

// A particle of a scene body held by a pin (World::add_pin).
struct ScenePin {
    std::uint32_t particle = 0; // the body's own particle index
    std::optional<Vec2> target; // where it is held (m); empty: where the particle is placed
};

// One body placed in a scene: which asset, and how (the same BodyDef World::add_body takes).
struct SceneBody {
    std::filesystem::path asset; // asset path as written (relative to the scene file)
    BodyDef def;                 // placement, scales, collision filter, body models, tearing, plasticity
    std::vector<ScenePin> pins;  // its pinned particles, each pinned once
    // A constant torque (N*m, counter-clockwise) applied every step as a couple: apply_scene_torques.
    double torque = 0.0;
};

// A sensor obstacle of a scene (ObstacleDef with sensor true): a zone when the polyline closes.
struct SceneSensor {
    std::vector<Vec2> points; // >= 2 points (m); the last equal to the first closes it
    std::uint32_t category = default_category;
    std::uint32_t mask = default_mask;
    std::uint64_t user_data = 0;
};

// How a kinematic obstacle of a scene moves (apply_scene_motions): back and forth along a line,
// easing in and out at the ends (x = p + (to - p) (1 - cos(2 pi t / period)) / 2), or turning at a
// constant rate about its position.
struct SceneMotion {
    enum class Kind : std::uint8_t { none, linear, rotate };
    Kind kind = Kind::none;
    Vec2 to;             // linear: the far end of the line (m); the near end is the obstacle's position
    double period = 1.0; // linear: seconds for one round trip, > 0
    double rate = 0.0;   // rotate: rad/s, counter-clockwise
};

// A kinematic obstacle of a scene (ObstacleDef with kinematic true): its points in its own frame,
// placed at `position` turned by `angle`, moved by `motion`.
struct SceneKinematicObstacle {
    std::vector<Vec2> points; // >= 2 points (m), in the obstacle's own frame
    Vec2 position;
    double angle = 0.0; // rad
    SceneMotion motion;
    std::uint64_t user_data = 0;
};

// An attachment of a scene (World::add_attachment): its definition, with each end's body named by
// its index in Scene::bodies instead of a BodyId (load_world sets the ids).
struct SceneAttachment {
    AttachmentDef def;
    // Scene::bodies index of the body of end a and of end b; empty: that end is the world point.
    std::array<std::optional<std::size_t>, 2> bodies;
};

// A scene: the world's settings, its static obstacles, its bodies and what joins them (a .scene.json
// file, docs/formats.md). The file carries gravity, integrator, stepping, dt, substeps, workers,
// sleeping and contact restitution, friction, bodies and self; the other WorldDef fields keep
// their defaults.
struct Scene {
    WorldDef world;                           // what load_world creates the world with
    std::vector<std::vector<Vec2>> obstacles; // each a polyline of static segments (>= 2 points)
    std::vector<SceneSensor> sensors;         // added after the obstacles
    std::vector<SceneKinematicObstacle> kinematic_obstacles; // added after the sensors
    std::vector<SceneBody> bodies;
    std::vector<SceneAttachment> attachments; // added after the bodies and their pins
    std::filesystem::path directory;          // folder asset paths are relative to (set on load)
    std::string source; // the file or buffer it was decoded from, named by load_world's errors
};

// Parses and validates .scene.json text; throws meko::Error naming `source` and the field.
Scene decode_scene_json(std::string_view text, std::string_view source);
// Reads a .scene.json file; asset paths are kept as written, `directory` is the file's folder.
Scene read_scene(const std::filesystem::path& path);
// Encodes a scene as .scene.json text (round-trips through decode_scene_json).
std::string encode_scene_json(const Scene& scene);
// The asset path of `body` resolved against the scene's directory.
std::filesystem::path resolve_asset_path(const Scene& scene, const SceneBody& body);

// Builds a world from a scene: creates it with scene.world, adds the obstacles (ids in scene order:
// scene.obstacles, scene.sensors, then scene.kinematic_obstacles), reads each body's
// asset (read_asset on resolve_asset_path, once per file) and adds it with its BodyDef, then its
// pins, then the attachments. Bodies get ids in scene order. Throws meko::Error naming the asset
// file, or the scene's source and field (a pinned or attached particle or triangle the body does not
// have: "attachments[2].a.particle: 40 is out of range (body 1 has 25 particles)").
World load_world(const Scene& scene);

// Applies the scene bodies' torques (SceneBody::torque) for the next step, as World::apply_force
// does: each particle i of a body gets m_i * torque / I * perp(x_i - c), about its centre of mass c
// (I = sum m_i |x_i - c|^2), forces that sum to zero and turn it with that moment. `bodies[k]` is the
// id scene body k got (load_world's bodies() in scene order); destroyed bodies are skipped. A runner
// calls it before every step()/update() that takes a step.
void apply_scene_torques(World& world, const Scene& scene, std::span<const BodyId> bodies);

// Where a scene's kinematic obstacle is at time t (s): its motion from its position and angle.
ObstaclePlacement scene_placement(const SceneKinematicObstacle& obstacle, double t);
// Gives each kinematic obstacle of the scene the velocity that brings it from where it is to its
// scene_placement at the end of the next fixed step (World::set_obstacle_velocity): exactly there
// after a step(), close to its path through update()'s several steps. `world` is the one load_world
// built from `scene`, its obstacles not destroyed. A runner calls it before every step()/update().
void apply_scene_motions(World& world, const Scene& scene);

} // namespace meko
