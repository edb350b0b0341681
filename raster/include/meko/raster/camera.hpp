#pragma once

#include "meko/vec2.hpp"

namespace meko::raster {

// Maps scene coordinates (m, y up) to pixel coordinates (x right, y down): uniform scale, no rotation.
struct Camera {
    Vec2 world_center; // scene point shown at the image centre (m)
    double pixels_per_metre = 1.0;
    Vec2 image_center; // image centre in pixels (width / 2, height / 2)

    // The pixel position of a scene point.
    Vec2 to_pixel(Vec2 world) const
    {
        return {image_center.x + (world.x - world_center.x) * pixels_per_metre,
                image_center.y - (world.y - world_center.y) * pixels_per_metre};
    }
    // The scene point at a pixel position.
    Vec2 to_world(Vec2 pixel) const
    {
        return {world_center.x + (pixel.x - image_center.x) / pixels_per_metre,
                world_center.y - (pixel.y - image_center.y) / pixels_per_metre};
    }
};

// The camera showing the scene rectangle [world_min, world_max] as large as it fits inside a
// width x height image with `margin` pixels kept free on every side, centred.
Camera fit_camera(Vec2 world_min, Vec2 world_max, int width, int height, double margin = 8.0);

} // namespace meko::raster
