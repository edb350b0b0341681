// Checks that a viewer screenshot is not blank: enough pixels differ from the background colour
// (the top-left pixel) and at least three distinct colours appear (fill, springs, outline).
#include <cstdio>
#include <exception>
#include <set>

#include "meko/raster/png.hpp"

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: check_screenshot IMAGE.png\n");
        return 2;
    }
    try {
        const meko::raster::Image image = meko::raster::read_png(argv[1]);
        const meko::raster::Rgba background = image.at(0, 0);
        long drawn = 0;
        std::set<unsigned> colors;
        for (const meko::raster::Rgba p : image.pixels()) {
            if (!(p == background)) ++drawn;
            colors.insert((unsigned{p.r} << 16) | (unsigned{p.g} << 8) | p.b);
        }
        const double fraction = static_cast<double>(drawn) / static_cast<double>(image.pixels().size());
        std::printf("%s: %ld of %zu pixels drawn (%.2f%%), %zu colours\n", argv[1], drawn,
                    image.pixels().size(), 100.0 * fraction, colors.size());
        if (fraction < 0.005 || colors.size() < 3) {
            std::fprintf(stderr, "%s: the screenshot is blank\n", argv[1]);
            return 1;
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "check_screenshot: %s\n", e.what());
        return 1;
    }
}
