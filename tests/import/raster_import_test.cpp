// Tracing sprites: a glyph polygon drawn by the test (anti-aliased, on a transparent background)
// comes back as a hull of the same area, through the same vertices, not mirrored.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "import_oracles.hpp"
#include "meko/error.hpp"
#include "meko/import/import.hpp"
#include "meko/raster/canvas.hpp"
#include "meko/raster/png.hpp"

namespace meko::import {
namespace {

using test::polygon_area;

constexpr int image_size = 256;

// A "7" in image pixels (rows grow downwards): a chiral shape, so a mirrored trace cannot match.
const std::vector<Vec2> seven_pixels{{40, 30},  {220, 30}, {220, 80}, {130, 226},
                                     {75, 226}, {160, 80}, {40, 80}};

// The same polygon in hull coordinates: y up, origin at the image's bottom-left corner.
std::vector<Vec2> seven_hull()
{
    std::vector<Vec2> hull;
    for (const Vec2 p : seven_pixels) hull.push_back({p.x, image_size - p.y});
    return hull;
}

std::filesystem::path draw_sprite(const std::filesystem::path& dir, const std::vector<Vec2>& polygon,
                                  raster::Rgba background, raster::Rgba ink)
{
    raster::Image image(image_size, image_size, background);
    raster::Canvas(image).fill_polygon(polygon, ink);
    const auto path = dir / "seven.png";
    raster::write_png(path, image);
    return path;
}

Imported import_at_pixel_scale(const std::filesystem::path& path, double tolerance = 1.0)
{
    ImportOptions options;
    options.scale = 1.0;
    options.trace.tolerance = tolerance;
    return import_file(path, options);
}

void expect_matches_seven(const std::vector<Vec2>& hull)
{
    const std::vector<Vec2> truth = seven_hull();
    const double true_area = std::abs(polygon_area(truth)); // the y flip turned it clockwise
    EXPECT_NEAR(polygon_area(hull), true_area, 0.01 * true_area);
    for (const Vec2 v : truth) EXPECT_LE(test::distance_to_outline(v, hull), 2.0) << v.x << ", " << v.y;
    EXPECT_LT(hull.size(), 30u); // simplified, not one vertex per pixel step
}

TEST(RasterImport, GlyphWithTransparencyKeepsAreaAndVertices)
{
    const auto dir = test::scratch_dir("glyph");
    const auto path = draw_sprite(dir, seven_pixels, {0, 0, 0, 0}, {200, 40, 40, 255});
    const Imported imported = import_at_pixel_scale(path);
    ASSERT_EQ(imported.hulls.size(), 1u);
    EXPECT_EQ(imported.hulls[0].name, "seven");
    EXPECT_GT(polygon_area(imported.hulls[0].hull), 0.0); // counter-clockwise
    expect_matches_seven(imported.hulls[0].hull);
}

TEST(RasterImport, OpaqueImageIsTracedByLuminance)
{
    const auto dir = test::scratch_dir("luminance");
    const auto path = draw_sprite(dir, seven_pixels, {255, 255, 255, 255}, {10, 10, 10, 255});
    const Imported imported = import_at_pixel_scale(path);
    ASSERT_EQ(imported.hulls.size(), 1u);
    expect_matches_seven(imported.hulls[0].hull);
}

TEST(RasterImport, IsNotMirrored)
{
    // A square in the image's top-left corner lies at small x and large y in the hull.
    const auto dir = test::scratch_dir("orientation");
    const auto path =
        draw_sprite(dir, {{20, 20}, {80, 20}, {80, 60}, {20, 60}}, {0, 0, 0, 0}, {0, 0, 0, 255});
    const Imported imported = import_at_pixel_scale(path);
    const Vec2 c = test::centroid(imported.hulls.at(0).hull);
    EXPECT_NEAR(c.x, 50.0, 1.0);
    EXPECT_NEAR(c.y, image_size - 40.0, 1.0);
}

TEST(RasterImport, DefaultScaleMakesTheShapeOneMetreAcross)
{
    const auto dir = test::scratch_dir("scale");
    const auto path = draw_sprite(dir, seven_pixels, {0, 0, 0, 0}, {0, 0, 0, 255});
    const Imported imported = import_file(path, ImportOptions{});
    double lo = 1e9, hi = -1e9, bottom = 1e9, top = -1e9;
    for (const Vec2 p : imported.hulls.at(0).hull) {
        lo = std::min(lo, p.x), hi = std::max(hi, p.x), bottom = std::min(bottom, p.y),
        top = std::max(top, p.y);
    }
    EXPECT_NEAR(std::max(hi - lo, top - bottom), 1.0, 1e-9);
    EXPECT_NEAR(imported.scale, 1.0 / 196.0, 1e-4); // the seven is 196 pixels tall
}

TEST(RasterImport, TracedHullBakes)
{
    const auto dir = test::scratch_dir("bake");
    const auto path = draw_sprite(dir, seven_pixels, {0, 0, 0, 0}, {0, 0, 0, 255});
    const Imported imported = import_file(path, ImportOptions{});
    for (const auto algorithm : {meshgen::Algorithm::greedy, meshgen::Algorithm::cdt}) {
        const Asset asset = meshgen::bake(imported.hulls.at(0), algorithm);
        EXPECT_GE(asset.positions.size(), imported.hulls[0].hull.size());
        EXPECT_EQ(asset.hull.size(), imported.hulls[0].hull.size());
    }
}

TEST(RasterImport, LargestShapeByDefaultAllWithFlagAndHolesCounted)
{
    raster::Image image(image_size, image_size, {0, 0, 0, 0});
    raster::Canvas canvas(image);
    canvas.fill_polygon(std::vector<Vec2>{{10, 10}, {110, 10}, {110, 110}, {10, 110}}, {0, 0, 0, 255});
    canvas.fill_polygon(std::vector<Vec2>{{150, 150}, {200, 150}, {200, 200}, {150, 200}}, {0, 0, 0, 255});
    // Punch a hole into the big square.
    for (int y = 40; y < 80; ++y)
        for (int x = 40; x < 80; ++x) image.at(x, y) = {0, 0, 0, 0};
    const auto dir = test::scratch_dir("shapes");
    raster::write_png(dir / "shapes.png", image);

    ImportOptions options;
    options.scale = 1.0;
    const Imported largest = import_file(dir / "shapes.png", options);
    ASSERT_EQ(largest.hulls.size(), 1u);
    EXPECT_NEAR(polygon_area(largest.hulls[0].hull), 100.0 * 100.0, 100.0); // the hole is dropped
    EXPECT_EQ(largest.holes_dropped, 1u);

    options.all = true;
    const Imported all = import_file(dir / "shapes.png", options);
    ASSERT_EQ(all.hulls.size(), 2u);
    EXPECT_EQ(all.hulls[0].name, "shapes-1");
    EXPECT_EQ(all.hulls[1].name, "shapes-2");
    EXPECT_NEAR(polygon_area(all.hulls[1].hull), 50.0 * 50.0, 50.0);
}

TEST(RasterImport, ThresholdChoosesTheOutline)
{
    // A soft-edged disc: a lower threshold gives a larger hull.
    raster::Image image(image_size, image_size, {0, 0, 0, 0});
    for (int y = 0; y < image_size; ++y)
        for (int x = 0; x < image_size; ++x) {
            const double r = std::hypot(x + 0.5 - 128.0, y + 0.5 - 128.0);
            const double alpha = std::clamp((100.0 - r) / 40.0, 0.0, 1.0); // 1 inside r 60, 0 beyond r 100
            image.at(x, y) = {0, 0, 0, static_cast<std::uint8_t>(std::lround(255.0 * alpha))};
        }
    const auto dir = test::scratch_dir("threshold");
    raster::write_png(dir / "disc.png", image);
    ImportOptions options;
    options.scale = 1.0;
    options.trace.tolerance = 0.25; // an inscribed polygon loses about (4/3) tolerance / r of a disc
    options.trace.threshold = 0.25; // alpha 0.25 at r = 90
    const double low = polygon_area(import_file(dir / "disc.png", options).hulls.at(0).hull);
    options.trace.threshold = 0.75; // at r = 70
    const double high = polygon_area(import_file(dir / "disc.png", options).hulls.at(0).hull);
    EXPECT_NEAR(low, M_PI * 90.0 * 90.0, 0.02 * M_PI * 90.0 * 90.0);
    EXPECT_NEAR(high, M_PI * 70.0 * 70.0, 0.02 * M_PI * 70.0 * 70.0);
}

TEST(RasterImport, FullyTransparentImageIsRefused)
{
    const auto dir = test::scratch_dir("transparent");
    raster::write_png(dir / "clear.png", raster::Image(16, 16, {0, 0, 0, 0}));
    try {
        import_file(dir / "clear.png", ImportOptions{});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("fully transparent"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("clear.png"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace meko::import
