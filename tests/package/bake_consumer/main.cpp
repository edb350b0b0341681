// A game's start-up: loads the assets its build baked with meko_bake().
#include <cstdio>
#include <filesystem>
#include <string>

#include <meko/asset.hpp>

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: game ASSET_DIR\n");
        return 2;
    }
    try {
        for (const char* name : {"jelly.cdt.meko", "wedge.cdt.meko"}) {
            const meko::Asset asset = meko::read_asset(std::filesystem::path(argv[1]) / name);
            std::printf("%s: %zu particles, %zu springs, generator %s\n", asset.name.c_str(),
                        asset.positions.size(), asset.springs.size(), asset.generator.c_str());
            if (asset.positions.size() < 3 || asset.springs.size() < 3) return 1;
            // The textured jelly names its picture, which the build copied beside it.
            if (asset.texture.textured() &&
                !std::filesystem::exists(std::filesystem::path(argv[1]) / asset.texture.image))
                return 1;
        }
        if (!meko::read_asset(std::filesystem::path(argv[1]) / "jelly.cdt.meko").texture.textured()) {
            std::fprintf(stderr, "game: jelly.cdt.meko has no texture\n");
            return 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "game: %s\n", e.what());
        return 1;
    }
    return 0;
}
