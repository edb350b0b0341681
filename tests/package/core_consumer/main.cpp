// A program that links meko::runtime_core alone: it makes a triangle asset, encodes it as .meko
// bytes with the binary codec and decodes them back, adds it to a World above a floor, steps it and
// builds its render geometry. Built with MEKO_CORE_CONSUMER_READS_FILES it also reads the asset
// back from a file (read_asset, meko::runtime): the check of its symbols must then refuse it.
#include <cstdio>
#include <exception>
#include <vector>

#include <meko/asset.hpp>
#include <meko/render_geometry.hpp>
#include <meko/world.hpp>

namespace {

meko::Asset triangle()
{
    meko::Asset asset;
    asset.name = "triangle";
    asset.generator = "core_consumer";
    asset.parameters = R"({"side": 1.0})";
    asset.positions = {{-0.5, -0.288675134594813}, {0.5, -0.288675134594813}, {0.0, 0.577350269189626}};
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
    return asset;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        const std::vector<std::byte> bytes = meko::encode_asset_binary(triangle());
        meko::Asset asset = meko::decode_asset_binary(bytes, "triangle bytes");
#ifdef MEKO_CORE_CONSUMER_READS_FILES
        if (argc == 2) asset = meko::read_asset(argv[1]);
#else
        (void)argc;
        (void)argv;
#endif
        meko::World world;
        const meko::Vec2 floor[] = {{-10.0, 0.0}, {10.0, 0.0}};
        world.add_obstacle(floor);
        meko::BodyDef def;
        def.position = {0.0, 1.0};
        const meko::BodyId body = world.add_body(asset, def);
        for (int frame = 0; frame < 60; ++frame) world.update(1.0 / 60.0);
        meko::RenderGeometryBuilder builder;
        builder.add_world(world);
        builder.update(world);
        const meko::Vec2 c = world.center_of_mass(body);
        std::printf("%zu bytes decoded; after 1 s the centre is at (%.3f, %.3f) m; %zu outline points\n",
                    bytes.size(), c.x, c.y, builder.geometry().outline.size());
        return c.y > 0.0 && c.y < 1.0 && builder.geometry().outline.size() == 3 ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "core_consumer: %s\n", e.what());
        return 1;
    }
}
