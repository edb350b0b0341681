// Checks that a viewer screenshot is not blank: enough pixels differ from the background colour
// (the top-left pixel) and at least three distinct colours appear (fill, springs, outline). With
// --jelly it also checks that the sample sprite's red covers at least 1% of the picture (the
// textured bodies of samples/scenes/sprites.scene.json were drawn with their picture); with --sensor,
// that the sensors' orange covers at least 0.05% (samples/scenes/platformer.scene.json's goal).
#include <cstdio>
#include <exception>
#include <set>
#include <string>

#include "meko/raster/png.hpp"

int main(int argc, char** argv)
{
    const std::string option = argc == 3 ? argv[2] : "";
    const bool jelly = option == "--jelly", sensor = option == "--sensor";
    if (argc != 2 && !jelly && !sensor) {
        std::fprintf(stderr, "usage: check_screenshot IMAGE.png [--jelly | --sensor]\n");
        return 2;
    }
    try {
        const meko::raster::Image image = meko::raster::read_png(argv[1]);
        const meko::raster::Rgba background = image.at(0, 0);
        long drawn = 0, red = 0, orange = 0;
        std::set<unsigned> colors;
        for (const meko::raster::Rgba p : image.pixels()) {
            if (!(p == background)) ++drawn;
            if (p.r > 120 && p.g < 80 && p.b < 90) ++red;
            if (p.r > 190 && p.g > 110 && p.g < 170 && p.b < 70) ++orange;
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
        const double orange_fraction =
            static_cast<double>(orange) / static_cast<double>(image.pixels().size());
        if (sensor && orange_fraction < 0.0005) {
            std::fprintf(stderr, "%s: the sensors are not drawn (%.3f%% orange)\n", argv[1],
                         100.0 * orange_fraction);
            return 1;
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "check_screenshot: %s\n", e.what());
        return 1;
    }
}
