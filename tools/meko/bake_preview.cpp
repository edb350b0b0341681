#include "bake_preview.hpp"

#include <algorithm>
#include <cmath>

#include "meko/palette/spring_palette.hpp"
#include "meko/raster/camera.hpp"
#include "meko/raster/draw.hpp"
#include "meko/raster/png.hpp"
#include "meko/raster/texture.hpp"
#include "meko/render_geometry.hpp"

namespace meko::cli {
namespace {

// Two pictures of one height, left and right.
raster::Image side_by_side(const raster::Image& left, const raster::Image& right)
{
    raster::Image both(left.width() + right.width(), left.height());
    for (int y = 0; y < left.height(); ++y) {
        for (int x = 0; x < left.width(); ++x) both.at(x, y) = left.at(x, y);
        for (int x = 0; x < right.width(); ++x) both.at(left.width() + x, y) = right.at(x, y);
    }
    return both;
}

} // namespace

void write_mesh_preview(const Asset& asset, const std::filesystem::path& png)
{
    constexpr int long_side = 512;
    constexpr double margin = 16.0;
    const auto bounds = raster::bounds_of(asset.positions);
    const Vec2 span = bounds[1] - bounds[0];
    // The picture takes the mesh's aspect ratio, so that it fills the image.
    const double aspect = span.x > 0.0 && span.y > 0.0 ? span.y / span.x : 1.0;
    const int width =
        aspect <= 1.0 ? long_side : std::max(64, static_cast<int>(std::lround(long_side / aspect)));
    const int height =
        aspect <= 1.0 ? std::max(64, static_cast<int>(std::lround(long_side * aspect))) : long_side;

    RenderGeometryBuilder geometry;
    geometry.add_body(asset, 1.0, ShapeKeeping::none);
    raster::Image image(width, height);
    raster::Painter painter(image, raster::fit_camera(bounds[0], bounds[1], width, height, margin));
    raster::DrawStyle style;
    style.fill_outline = false;
    style.fill_triangles = true;
    style.outline_width = 0.0; // hull springs are drawn with the springs
    style.spring_width = 1.5;
    for (int kind = 0; kind < spring_kind_count; ++kind) { // the editor's and the viewer's colours
        const palette::Colour c = palette::spring_colours[static_cast<std::size_t>(kind)];
        style.spring_colors[static_cast<std::size_t>(kind)] = {c.r, c.g, c.b, c.a};
    }
    style.triangle_fill = {palette::triangle_fill.r, palette::triangle_fill.g, palette::triangle_fill.b,
                           palette::triangle_fill.a};
    style.particle_radius = 2.5;
    painter.clear(style);
    painter.draw_geometry(geometry.geometry(), style);
    if (asset.texture.textured()) {
        // The sprite beside the mesh: the same picture again, drawn over a copy of the mesh.
        style.draw_sprites = true;
        const std::vector<std::filesystem::path> folder{png.parent_path()};
        const std::vector<raster::Image> picture =
            raster::read_textures(geometry.geometry().textures, folder);
        const std::vector<const raster::Image*> pictures{&picture[0]};
        raster::Image sprite(width, height);
        raster::Painter sprite_painter(sprite, painter.camera());
        sprite_painter.clear(style);
        sprite_painter.draw_geometry(geometry.geometry(), style, pictures);
        image = side_by_side(image, sprite);
    }
    raster::write_png(png, image);
}

} // namespace meko::cli
