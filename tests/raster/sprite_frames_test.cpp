// The textured sample scene's frames have no holes: every pixel whose centre lies inside a body's
// deformed hull polygon is drawn by its sprite (fill triangles and skirt), at every frame of 4 s.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "meko/raster/camera.hpp"
#include "meko/raster/texture.hpp"
#include "meko/render_geometry.hpp"
#include "meko/scene.hpp"

namespace {

using meko::Vec2;
using meko::raster::Image;
using meko::raster::Rgba;

// Even-odd test of point p against a closed polygon: the oracle.
bool inside(std::span<const Vec2> polygon, Vec2 p)
{
    bool in = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 a = polygon[i], b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
    return in;
}

// The pixels of one body inside its hull polygon that its sprite leaves undrawn, drawn with an opaque
// picture (so that a transparent texel cannot hide a drawn pixel).
int holes(const meko::RenderGeometry& g, const meko::BodyRenderRange& body,
          const meko::raster::Camera& camera, Image& image)
{
    image.fill({0, 0, 0, 0});
    std::vector<Vec2> points;
    for (const Vec2 p : g.sprite_points) points.push_back(camera.to_pixel(p));
    const Image opaque(4, 4, {255, 255, 255, 255});
    meko::raster::fill_textured_triangles(
        image, points, g.sprite_coords,
        std::span(g.sprite_indices).subspan(body.first_sprite_index, body.sprite_index_count), opaque);
    std::vector<Vec2> hull; // shape keeping off: the drawn outline is the hull polygon
    for (std::uint32_t k = 0; k < body.outline_point_count; ++k)
        hull.push_back(camera.to_pixel(g.outline[body.first_outline_point + k]));
    int missing = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (inside(hull, {x + 0.5, y + 0.5}) && image.at(x, y).a == 0) ++missing;
    return missing;
}

TEST(SpriteFrames, EveryPixelInsideABodysHullIsDrawnAtEveryFrame)
{
    const meko::Scene scene = meko::read_scene(std::string(MEKO_SAMPLES_DIR) + "/scenes/sprites.scene.json");
    meko::World world = meko::load_world(scene);
    meko::RenderGeometryBuilder builder;
    builder.add_world(world);
    const meko::raster::Camera camera = meko::raster::fit_camera({-5.0, -0.2}, {5.0, 3.6}, 800, 304);
    Image image(800, 304);
    int textured = 0;
    for (int frame = 0; frame <= 240; ++frame) {
        if (frame > 0) world.update(1.0 / 60.0);
        builder.update(world);
        const meko::RenderGeometry& g = builder.geometry();
        for (std::size_t b = 0; b < g.bodies.size(); ++b) {
            if (g.bodies[b].texture == meko::no_texture) continue;
            ++textured;
            EXPECT_EQ(holes(g, g.bodies[b], camera, image), 0) << "body " << b << " at frame " << frame;
        }
    }
    EXPECT_EQ(textured, 5 * 241);
}

} // namespace
