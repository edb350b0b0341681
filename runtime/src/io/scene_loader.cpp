#include <map>

#include "meko/asset.hpp"
#include "meko/scene.hpp"

namespace meko {

World load_world(const Scene& scene)
{
    World world(scene.world);
    for (const auto& polyline : scene.obstacles) world.add_obstacle(polyline);
    // Bodies sharing an asset file read it once.
    std::map<std::filesystem::path, Asset> assets;
    for (const SceneBody& body : scene.bodies) {
        const std::filesystem::path path = resolve_asset_path(scene, body);
        auto found = assets.find(path);
        if (found == assets.end()) found = assets.emplace(path, read_asset(path)).first;
        world.add_body(found->second, body.def);
    }
    return world;
}

} // namespace meko
