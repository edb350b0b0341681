// An import records the picture its hull lies on: a rectangle drawn by the test, in a PNG or as an
// SVG <rect>, baked with every algorithm, puts every particle on the rectangle in the picture's
// pixels and the hull on its outline (0.01 px); an SVG's rendering is written beside the hull file,
// opaque inside the rectangle and transparent outside.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "import_oracles.hpp"
#include "meko/error.hpp"
#include "meko/import/import.hpp"
#include "meko/raster/png.hpp"

namespace meko::import {
namespace {

namespace fs = std::filesystem;

// A rectangle in picture pixels (y down).
struct PixelRect {
    double x0, y0, x1, y1;
};

constexpr double pixel_tolerance = 0.01;

Vec2 in_pixels(const meshgen::HullTexture& texture, Vec2 uv)
{
    return {uv.x * texture.width, uv.y * texture.height};
}

double distance_to_rect_outline(Vec2 p, const PixelRect& r)
{
    const double dx = std::min(std::abs(p.x - r.x0), std::abs(p.x - r.x1));
    const double dy = std::min(std::abs(p.y - r.y0), std::abs(p.y - r.y1));
    const bool within_x = p.x >= r.x0 - pixel_tolerance && p.x <= r.x1 + pixel_tolerance;
    const bool within_y = p.y >= r.y0 - pixel_tolerance && p.y <= r.y1 + pixel_tolerance;
    if (within_x && within_y) return std::min(dx, dy);
    return 1e9;
}

// Every algorithm's bake of `hull` puts each particle inside `rect` (pixels of its picture), each
// hull particle on its outline and a particle on each of its corners.
void expect_baked_onto(const meshgen::HullSource& hull, const PixelRect& rect)
{
    for (const meshgen::Algorithm algorithm : meshgen::all_algorithms()) {
        SCOPED_TRACE(meshgen::to_string(algorithm));
        const Asset asset = meshgen::bake(hull, algorithm);
        ASSERT_EQ(asset.texture.coords.size(), asset.positions.size());
        for (const Vec2 uv : asset.texture.coords) {
            const Vec2 p = in_pixels(hull.texture, uv);
            EXPECT_GE(p.x, rect.x0 - pixel_tolerance);
            EXPECT_LE(p.x, rect.x1 + pixel_tolerance);
            EXPECT_GE(p.y, rect.y0 - pixel_tolerance);
            EXPECT_LE(p.y, rect.y1 + pixel_tolerance);
        }
        for (const std::uint32_t i : asset.hull) {
            const Vec2 p = in_pixels(hull.texture, asset.texture.coords[i]);
            EXPECT_LE(distance_to_rect_outline(p, rect), pixel_tolerance) << p.x << ", " << p.y;
        }
        for (const Vec2 corner : {Vec2{rect.x0, rect.y0}, Vec2{rect.x1, rect.y0}, Vec2{rect.x1, rect.y1},
                                  Vec2{rect.x0, rect.y1}}) {
            double nearest = 1e9;
            for (const std::uint32_t i : asset.hull)
                nearest =
                    std::min(nearest, length(in_pixels(hull.texture, asset.texture.coords[i]) - corner));
            EXPECT_LE(nearest, pixel_tolerance) << corner.x << ", " << corner.y;
        }
    }
}

TEST(TextureImport, SpriteRectangleMapsOntoItsPixels)
{
    const fs::path dir = test::scratch_dir("texture_png");
    raster::Image image(80, 60, {0, 0, 0, 0});
    for (int y = 20; y < 40; ++y)
        for (int x = 10; x < 50; ++x) image.at(x, y) = {40, 120, 200, 255};
    raster::write_png(dir / "box.png", image);
    ImportOptions options;
    options.scale = 0.01;
    Imported imported = import_file(dir / "box.png", options);
    attach_pictures(imported, dir / "box.png", {dir / "hulls" / "box.hull.json"});
    ASSERT_EQ(imported.hulls.size(), 1u);
    const meshgen::HullTexture& texture = imported.hulls[0].texture;
    EXPECT_EQ(texture.image, "../box.png"); // relative to the hull file's folder
    EXPECT_EQ(texture.width, 80u);
    EXPECT_EQ(texture.height, 60u);
    EXPECT_DOUBLE_EQ(texture.metres_per_pixel, 0.01);
    EXPECT_NEAR(texture.skirt, (imported.tolerance + imported.grid.pixel) * 0.01, 1e-15);
    expect_baked_onto(imported.hulls[0], {10, 20, 50, 40});
}

TEST(TextureImport, NoTextureRecordsNone)
{
    const fs::path dir = test::scratch_dir("texture_none");
    raster::Image image(40, 40, {0, 0, 0, 0});
    for (int y = 5; y < 30; ++y)
        for (int x = 5; x < 30; ++x) image.at(x, y) = {0, 0, 0, 255};
    raster::write_png(dir / "plain.png", image);
    ImportOptions options;
    options.texture = false;
    Imported imported = import_file(dir / "plain.png", options);
    attach_pictures(imported, dir / "plain.png", {dir / "plain.hull.json"});
    EXPECT_FALSE(imported.hulls[0].texture.textured());
}

// The rectangle in the written picture: its colour, opaque, 1.5 px inside its edges; clear 1.5 px
// out (up to 30 px away).
void expect_alpha_of_rect(const raster::Image& picture, const PixelRect& r)
{
    int inside = 0, outside = 0;
    for (int y = 0; y < picture.height(); ++y)
        for (int x = 0; x < picture.width(); ++x) {
            const double cx = x + 0.5, cy = y + 0.5;
            const bool in = cx > r.x0 + 1.5 && cx < r.x1 - 1.5 && cy > r.y0 + 1.5 && cy < r.y1 - 1.5;
            // Within 30 px of the card: the dot is farther.
            const bool near = cx < r.x1 + 30.0 && cy < r.y1 + 30.0;
            const bool out =
                near && (cx < r.x0 - 1.5 || cx > r.x1 + 1.5 || cy < r.y0 - 1.5 || cy > r.y1 + 1.5);
            if (in) {
                ++inside;
                EXPECT_EQ(picture.at(x, y), (raster::Rgba{200, 60, 30, 255})) << x << ", " << y;
            }
            if (out) {
                ++outside;
                EXPECT_EQ(picture.at(x, y).a, 0) << x << ", " << y;
            }
        }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 100);
}

TEST(TextureImport, SvgRectangleIsRenderedBesideTheHull)
{
    const fs::path dir = test::scratch_dir("texture_svg");
    // The dot widens the drawing's ink box, so that the picture has clear pixels around the card.
    test::write_text(dir / "card.svg",
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"100\">"
                     "<rect x=\"30\" y=\"20\" width=\"100\" height=\"50\" fill=\"#c83c1e\"/>"
                     "<circle cx=\"180\" cy=\"90\" r=\"5\"/></svg>");
    ImportOptions options;
    options.scale = 0.01;
    options.trace.tolerance = 0.4; // traced at 0.1 SVG unit a pixel: the card's edges on pixel edges
    options.texture_size = 300;
    Imported imported = import_file(dir / "card.svg", options);
    attach_pictures(imported, dir / "card.svg", {dir / "card.hull.json"});
    ASSERT_EQ(imported.hulls.size(), 1u);
    const meshgen::HullTexture& texture = imported.hulls[0].texture;
    EXPECT_EQ(texture.image, "card.png");
    EXPECT_EQ(std::max(texture.width, texture.height), 300u);
    const raster::Image picture = raster::read_png(dir / "card.png");
    EXPECT_EQ(static_cast<std::uint32_t>(picture.width()), texture.width);
    EXPECT_EQ(static_cast<std::uint32_t>(picture.height()), texture.height);
    // The rectangle's corners in hull coordinates: SVG units times the scale, y negated.
    const Vec2 top_left = in_pixels(texture, meshgen::texture_coordinate(texture, {0.30, -0.20}));
    const Vec2 bottom_right = in_pixels(texture, meshgen::texture_coordinate(texture, {1.30, -0.70}));
    const PixelRect rect{top_left.x, top_left.y, bottom_right.x, bottom_right.y};
    EXPECT_NEAR(rect.x1 - rect.x0, 2.0 * (rect.y1 - rect.y0), 1e-9);
    expect_alpha_of_rect(picture, rect);
    expect_baked_onto(imported.hulls[0], rect);
}

TEST(TextureImport, TextureSizeOutOfRangeIsRefused)
{
    ImportOptions options;
    for (const int size : {0, 15, 8193}) {
        options.texture_size = size;
        try {
            validate_options(options);
            ADD_FAILURE() << size << " accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.source(), "--texture-size");
        }
    }
}

} // namespace
} // namespace meko::import
