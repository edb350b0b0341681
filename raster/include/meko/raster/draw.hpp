#pragma once

#include <array>
#include <span>
#include <vector>

#include "meko/asset.hpp"
#include "meko/raster/camera.hpp"
#include "meko/raster/canvas.hpp"
#include "meko/render_geometry.hpp"

namespace meko::raster {

// Colours and widths (pixels) used to draw render geometry.
struct DrawStyle {
    Rgba background{246, 244, 238, 255};
    Rgba obstacle{70, 70, 78, 255};
    double obstacle_width = 3.0;
    Rgba sensor{225, 140, 30, 255}; // sensor obstacles (drawn with draw_obstacles and this colour)
    bool fill_outline = true;       // fill the drawn outline (shows the bends of shape keeping)
    bool fill_triangles = false;    // fill the fill triangles (following the particles)
    bool draw_sprites = true;       // textured bodies whose picture is given: the sprite instead of the fills
    Rgba outline_fill{120, 180, 230, 255};
    Rgba triangle_fill{190, 215, 240, 255};
    Rgba outline{25, 60, 110, 255};
    double outline_width = 2.0;
    bool draw_springs = true;
    std::array<Rgba, spring_kind_count> spring_colors{Rgba{30, 30, 30, 200}, Rgba{200, 90, 40, 170},
                                                      Rgba{60, 150, 70, 170}}; // hull, internal, external
    double spring_width = 1.0;
    double particle_radius = 0.0; // 0 draws no particles
    Rgba particle{20, 20, 20, 255};
};

// Draws scene geometry into an image through a camera, reusing its scratch buffers between frames.
class Painter {
public:
    Painter(Image& image, const Camera& camera);

    const Camera& camera() const { return mCamera; }
    // Clears the image to the style's background.
    void clear(const DrawStyle& style);
    // Draws static obstacle polylines (scene coordinates, m).
    void draw_obstacles(std::span<const std::vector<Vec2>> obstacles, const DrawStyle& style);
    // Draws every body of `geometry`: fill, springs by kind, outline, particles, as the style says.
    // `textures` holds the picture of each of geometry.textures (null when not loaded): a textured
    // body whose picture is given is drawn as its sprite instead of its fills (style.draw_sprites).
    void draw_geometry(const RenderGeometry& geometry, const DrawStyle& style,
                       std::span<const Image* const> textures = {});

private:
    std::span<const Vec2> to_pixels(std::span<const Vec2> world, std::vector<Vec2>& pixels) const;

    Canvas mCanvas;
    Camera mCamera;
    std::vector<Vec2> mParticlePixels;
    std::vector<Vec2> mOutlinePixels;
    std::vector<Vec2> mSpritePixels;
};

// The bounding box of points (m), as {min, max}; {0, 0} for none.
std::array<Vec2, 2> bounds_of(std::span<const Vec2> points);

// Solid obstacles as polylines of their segments' end points, where they are now (for
// draw_obstacles: a world's kinematic obstacles move).
std::vector<std::vector<Vec2>> obstacle_polylines(const Obstacles& obstacles);

} // namespace meko::raster
