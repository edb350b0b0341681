// Writes a one-triangle asset in both forms, reads them back with the installed runtime, decodes a
// scene that places it, steps it and builds its render geometry: all through the one umbrella header.
#include <cstdio>
#include <string>

#include <meko/meko.hpp>

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer OUT.meko\n");
        return 2;
    }
    meko::Asset asset;
    asset.name = "triangle";
    asset.generator = "consumer";
    asset.positions = {{-0.5, -0.288675}, {0.5, -0.288675}, {0.0, 0.57735}};
    asset.masses = {1.0, 1.0, 1.0};
    for (std::uint32_t i = 0; i < 3; ++i) {
        meko::AssetSpring s;
        s.i = i;
        s.j = (i + 1) % 3;
        s.rest_length = 1.0;
        s.stiffness = 100.0;
        s.kind = meko::SpringKind::hull;
        asset.springs.push_back(s);
        asset.hull.push_back(i);
    }
    asset.triangles = {{0, 1, 2}};
    try {
        meko::write_asset(asset, argv[1], meko::AssetFormat::binary);
        const meko::Asset back = meko::read_asset(argv[1]);
        const std::string json_path = std::string(argv[1]) + ".json";
        meko::write_asset(back, json_path, meko::AssetFormat::json);
        const meko::Asset from_json = meko::read_asset(json_path);
        const meko::Scene scene = meko::decode_scene_json(
            R"({"format": "meko-scene", "version": 1, "bodies": [{"asset": "triangle.meko", "position": [0, 2]}]})",
            "inline scene");
        meko::World world(scene.world);
        world.add_body(back, scene.bodies.at(0).def);
        world.step();
        meko::RenderGeometryBuilder builder;
        builder.add_world(world);
        builder.update(world);
        std::printf("%s: %zu particles, %zu springs; scene with %zu body; %zu outline points\n",
                    back.name.c_str(), back.positions.size(), from_json.springs.size(), scene.bodies.size(),
                    builder.geometry().outline.size());
        return back.springs.size() == 3 && from_json.springs.size() == 3 && scene.bodies.size() == 1 &&
                       builder.geometry().outline.size() == 3
                   ? 0
                   : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "consumer: %s\n", e.what());
        return 1;
    }
}
