#include <map>
#include <string>

#include "meko/asset_io.hpp"
#include "meko/scene_loader.hpp"

namespace meko {

WorldDef world_def_from_scene(const Scene& scene)
{
    WorldDef def = default_world_def();
    def.gravity = scene.gravity;
    def.integrator = scene.integrator;
    def.stepping = scene.stepping;
    def.dt = scene.dt;
    def.substeps = scene.substeps;
    def.workers = scene.workers;
    def.sleeping = scene.sleeping;
    def.contact.settings = scene.contact;
    return def;
}

BodyDef body_def_from_scene(const SceneBody& body)
{
    BodyDef def = default_body_def();
    def.position = body.position;
    def.velocity = body.velocity;
    def.rotation = body.rotation;
    def.scale = body.scale;
    def.shape_keeping = body.shape_keeping;
    def.stretch_limit = body.stretch_limit;
    def.stiffness_scale = body.stiffness_scale;
    def.damping_scale = body.damping_scale;
    def.category = body.category;
    def.mask = body.mask;
    def.pressure = body.pressure;
    def.shape_stiffness = body.shape_stiffness;
    def.shape_linear = body.shape_linear;
    return def;
}

World load_world(const Scene& scene)
{
    World world(world_def_from_scene(scene));
    for (const auto& polyline : scene.obstacles) world.add_obstacle(polyline);
    // Bodies sharing an asset file read it once.
    std::map<std::filesystem::path, Asset> assets;
    for (const SceneBody& body : scene.bodies) {
        const std::filesystem::path path = resolve_asset_path(scene, body);
        auto found = assets.find(path);
        if (found == assets.end()) found = assets.emplace(path, read_asset(path)).first;
        world.add_body(found->second, body_def_from_scene(body));
    }
    return world;
}

} // namespace meko
