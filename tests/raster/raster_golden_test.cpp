#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "golden_compare.hpp"
#include "meko/raster/camera.hpp"
#include "meko/raster/canvas.hpp"
#include "meko/raster/draw.hpp"
#include "meko/render_geometry.hpp"

namespace {

using meko::Vec2;
using meko::raster::Image;
using meko::raster::Rgba;

TEST(RasterGolden, PrimitiveShapes)
{
    Image image(160, 120, Rgba{250, 250, 250, 255});
    meko::raster::Canvas canvas(image);
    std::vector<Vec2> star;
    for (int k = 0; k < 10; ++k) {
        const double angle = 0.2 + std::numbers::pi * k / 5.0;
        const double r = k % 2 == 0 ? 42.0 : 17.0;
        star.push_back({55.0 + r * std::cos(angle), 60.0 + r * std::sin(angle)});
    }
    canvas.fill_polygon(star, Rgba{40, 110, 200, 255});
    const std::vector<Vec2> square{{90, 20}, {150, 25}, {145, 85}, {95, 80}};
    canvas.fill_polygon(square, Rgba{230, 80, 40, 140}); // translucent, over the star's tip
    const std::vector<Vec2> zigzag{{10, 110}, {40, 95}, {70, 112}, {100, 96}, {150, 108}};
    canvas.stroke_polyline(zigzag, false, 3.0, Rgba{20, 20, 20, 255});
    canvas.stroke_polyline(square, true, 1.0, Rgba{0, 0, 0, 255});
    canvas.fill_disc({130, 100}, 6.5, Rgba{60, 170, 80, 255});
    meko::raster::testing::expect_matches_golden(image, "raster_primitives");
}

// A square soft body with a centre particle, squashed as if it had landed, drawn with area keeping.
TEST(RasterGolden, RenderGeometryOfASquashedBody)
{
    meko::Asset asset;
    asset.positions = {{-0.5, -0.5}, {0.0, -0.5}, {0.5, -0.5}, {0.5, 0.0}, {0.5, 0.5},
                       {0.0, 0.5},   {-0.5, 0.5}, {-0.5, 0.0}, {0.0, 0.0}};
    asset.masses.assign(asset.positions.size(), 1.0);
    asset.hull = {0, 1, 2, 3, 4, 5, 6, 7};
    for (std::uint32_t k = 0; k < 8; ++k) {
        const std::uint32_t next = (k + 1) % 8;
        asset.springs.push_back({k, next, 0.5, 1.0, 0.0, 0.0, 0.0, meko::SpringKind::hull});
        asset.springs.push_back(
            {k, 8, k % 2 == 0 ? std::sqrt(0.5) : 0.5, 1.0, 0.0, 0.0, 0.0, meko::SpringKind::internal});
        asset.triangles.push_back({k, next, 8});
    }
    asset.springs.push_back({1, 3, std::sqrt(0.5), 1.0, 0.0, 0.0, 0.0, meko::SpringKind::external});
    std::vector<Vec2> squashed = asset.positions;
    for (Vec2& p : squashed) p = {p.x * 1.15, (p.y + 0.5) * 0.7};

    meko::RenderGeometryBuilder builder;
    builder.add_body(asset, 1.0, meko::ShapeKeeping::area);
    builder.update_body(0, squashed);
    Image image(160, 120);
    const auto camera = meko::raster::fit_camera({-1.0, -0.1}, {1.0, 1.0}, image.width(), image.height(), 6);
    meko::raster::Painter painter(image, camera);
    meko::raster::DrawStyle style;
    style.particle_radius = 2.0;
    painter.clear(style);
    const std::vector<std::vector<Vec2>> ground{{{-1.0, 0.0}, {1.0, 0.0}}};
    painter.draw_obstacles(ground, style);
    painter.draw_geometry(builder.geometry(), style);
    meko::raster::testing::expect_matches_golden(image, "raster_render_geometry");
}

} // namespace
