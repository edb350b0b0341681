// The smallest meko program: load a baked asset, drop it onto a floor, print where its centre is.
//   hello path/to/body.meko
#include <cstdio>
#include <exception>

#include <meko/asset.hpp>
#include <meko/world.hpp>

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: hello BODY.meko\n");
        return 2;
    }
    try {
        const meko::Asset asset = meko::read_asset(argv[1]); // throws meko::Error on a bad file
        meko::World world;                                   // gravity -9.81 m/s^2, 120 Hz steps
        const meko::Vec2 floor[] = {{-10.0, 0.0}, {10.0, 0.0}};
        world.add_obstacle(floor);
        meko::BodyDef def;
        def.position = {0.0, 2.0};
        const meko::BodyId body = world.add_body(asset, def);
        for (int frame = 0; frame <= 120; ++frame) {
            if (frame % 30 == 0) {
                const meko::Vec2 c = world.center_of_mass(body);
                std::printf("t = %.2f s  centre (%.3f, %.3f) m\n", world.time(), c.x, c.y);
            }
            world.update(1.0 / 60.0); // one 60 Hz frame: as many fixed steps as it holds
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hello: %s\n", e.what());
        return 1;
    }
}
