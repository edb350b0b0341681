// Writes a one-triangle asset, reads it back with the installed runtime and checks it.
#include <cstdio>
#include <meko/asset_io.hpp>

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
        std::printf("%s: %zu particles, %zu springs\n", back.name.c_str(), back.positions.size(),
                    back.springs.size());
        return back.springs.size() == 3 ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "consumer: %s\n", e.what());
        return 1;
    }
}
