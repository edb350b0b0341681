#include "meko/raster/camera.hpp"

#include <algorithm>

namespace meko::raster {

Camera fit_camera(Vec2 world_min, Vec2 world_max, int width, int height, double margin)
{
    // A degenerate rectangle (a point or a line) still gets a finite scale from its other side or 1 m.
    const double span_x = std::max(world_max.x - world_min.x, 0.0);
    const double span_y = std::max(world_max.y - world_min.y, 0.0);
    const double usable_x = std::max(width - 2.0 * margin, 1.0);
    const double usable_y = std::max(height - 2.0 * margin, 1.0);
    double scale = 0.0;
    if (span_x > 0.0 && span_y > 0.0) {
        scale = std::min(usable_x / span_x, usable_y / span_y);
    } else if (span_x > 0.0 || span_y > 0.0) {
        scale = span_x > 0.0 ? usable_x / span_x : usable_y / span_y;
    } else {
        scale = std::min(usable_x, usable_y);
    }
    return {(world_min + world_max) * 0.5, scale, {0.5 * width, 0.5 * height}};
}

} // namespace meko::raster
