#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko {

// One body placed in a scene: which asset, and how (the same BodyDef World::add_body takes).
struct SceneBody {
    std::filesystem::path asset; // asset path as written (relative to the scene file)
    BodyDef def;                 // placement, scales, collision filter and body-model overrides
};

// A scene: the world's settings, its static obstacles and its bodies (a .scene.json file,
// docs/formats.md). The file carries gravity, integrator, stepping, dt, substeps, workers,
// sleeping and contact restitution, friction, bodies and self; the other WorldDef fields keep
// their defaults.
struct Scene {
    WorldDef world;                           // what load_world creates the world with
    std::vector<std::vector<Vec2>> obstacles; // each a polyline of static segments (>= 2 points)
    std::vector<SceneBody> bodies;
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

// Builds a world from a scene: creates it with scene.world, adds the obstacles, reads each body's
// asset (read_asset on resolve_asset_path, once per file) and adds it with its BodyDef. Bodies get
// ids in scene order. Throws meko::Error naming the asset file or field.
World load_world(const Scene& scene);

} // namespace meko
