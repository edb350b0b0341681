#include "meko/raster/draw.hpp"

#include <algorithm>

#include "meko/raster/texture.hpp"

namespace meko::raster {

Painter::Painter(Image& image, const Camera& camera) : mCanvas(image), mCamera(camera) {}

std::span<const Vec2> Painter::to_pixels(std::span<const Vec2> world, std::vector<Vec2>& pixels) const
{
    pixels.resize(world.size());
    for (std::size_t k = 0; k < world.size(); ++k) pixels[k] = mCamera.to_pixel(world[k]);
    return pixels;
}

void Painter::clear(const DrawStyle& style)
{
    mCanvas.image().fill(style.background);
}

void Painter::draw_obstacles(std::span<const std::vector<Vec2>> obstacles, const DrawStyle& style)
{
    for (const std::vector<Vec2>& polyline : obstacles)
        mCanvas.stroke_polyline(to_pixels(polyline, mOutlinePixels), false, style.obstacle_width,
                                style.obstacle);
}

void Painter::draw_geometry(const RenderGeometry& geometry, const DrawStyle& style,
                            std::span<const Image* const> textures)
{
    const std::span<const Vec2> particles = to_pixels(geometry.particles, mParticlePixels);
    const std::span<const Vec2> sprites = to_pixels(geometry.sprite_points, mSpritePixels);
    for (const BodyRenderRange& body : geometry.bodies) {
        const Image* picture =
            style.draw_sprites && body.texture < textures.size() ? textures[body.texture] : nullptr;
        if (picture != nullptr) {
            const auto triangles =
                std::span(geometry.sprite_indices).subspan(body.first_sprite_index, body.sprite_index_count);
            fill_textured_triangles(mCanvas.image(), sprites, geometry.sprite_coords, triangles, *picture);
            continue; // a sprite is the body as the game shows it: no springs or outline over it
        }
        if (style.fill_triangles) {
            const auto triangles =
                std::span(geometry.fill_indices).subspan(body.first_fill_index, body.fill_index_count);
            mCanvas.fill_triangles(particles, triangles, style.triangle_fill);
        }
        const auto outline =
            to_pixels(std::span(geometry.outline).subspan(body.first_outline_point, body.outline_point_count),
                      mOutlinePixels);
        if (style.fill_outline) mCanvas.fill_polygon(outline, style.outline_fill);
        if (style.draw_springs) {
            // Internal and external first so that hull springs stay on top.
            for (const int kind : {2, 1, 0}) {
                const auto pairs = std::span(geometry.spring_indices[kind])
                                       .subspan(body.first_spring_index[kind], body.spring_index_count[kind]);
                if (!pairs.empty())
                    mCanvas.stroke_lines(particles, pairs, style.spring_width, style.spring_colors[kind]);
            }
        }
        if (style.outline_width > 0.0)
            mCanvas.stroke_polyline(outline, true, style.outline_width, style.outline);
        if (style.particle_radius > 0.0) {
            for (const Vec2 p : particles.subspan(body.first_particle, body.particle_count))
                mCanvas.fill_disc(p, style.particle_radius, style.particle);
        }
    }
}

std::array<Vec2, 2> bounds_of(std::span<const Vec2> points)
{
    if (points.empty()) return {Vec2{}, Vec2{}};
    Vec2 lo = points.front();
    Vec2 hi = points.front();
    for (const Vec2 p : points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    return {lo, hi};
}

std::vector<std::vector<Vec2>> obstacle_polylines(const Obstacles& obstacles)
{
    const auto segments = obstacles.segments();
    const auto polylines = obstacles.segment_polylines();
    std::vector<std::vector<Vec2>> out;
    for (std::size_t k = 0; k < segments.size(); ++k) {
        if (k == 0 || polylines[k] != polylines[k - 1]) out.push_back({segments[k].a});
        out.back().push_back(segments[k].b);
    }
    return out;
}

} // namespace meko::raster
