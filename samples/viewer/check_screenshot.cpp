// Checks that a viewer screenshot is not blank: enough pixels differ from the background colour
// (the top-left pixel) and at least three distinct colours appear (fill, springs, outline). With
// --jelly it also checks that the sample sprite's red covers at least 1% of the picture (the
// textured bodies of samples/scenes/sprites.scene.json were drawn with their picture).
#include <cstdio>
#include <exception>
#include <set>
#include <string>

#include "meko/raster/png.hpp"

int main(int argc, char** argv)
{
    const bool jelly = argc == 3 && std::string(argv[2]) == "--jelly";
    if (argc != 2 && !jelly) {
        std::fprintf(stderr, "usage: check_screenshot IMAGE.png [--jelly]\n");
        return 2;
    }
    try {
        const meko::raster::Image image = meko::raster::read_png(argv[1]);
        const meko::raster::Rgba background = image.at(0, 0);
        long drawn = 0, red = 0;
        std::set<unsigned> colors;
        for (const meko::raster::Rgba p : image.pixels()) {
            if (!(p == background)) ++drawn;
            if (p.r > 120 && p.g < 80 && p.b < 90) ++red;
            colors.insert((unsigned{p.r} << 16) | (unsigned{p.g} << 8) | p.b);
        }
        const double fraction = static_cast<double>(drawn) / static_cast<double>(image.pixels().size());
        std::printf("%s: %ld of %zu pixels drawn (%.2f%%), %zu colours\n", argv[1], drawn,
                    image.pixels().size(), 100.0 * fraction, colors.size());
        if (fraction < 0.005 || colors.size() < 3) {
            std::fprintf(stderr, "%s: the screenshot is blank\n", argv[1]);
            return 1;
        }
        const double red_fraction = static_cast<double>(red) / static_cast<double>(image.pixels().size());
        if (jelly && red_fraction < 0.01) {
            std::fprintf(stderr, "%s: the jelly sprites are not drawn (%.2f%% red)\n", argv[1],
                         100.0 * red_fraction);
            return 1;
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "check_screenshot: %s\n", e.what());
        return 1;
    }
}
