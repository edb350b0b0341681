// The rules that real clip art and sprites needed (bench/real_art.py): a hairline outline gives
// its filled shape, the default tolerance is relative to the picture, equal shapes are chosen
// top-left first, corner-touching pixels are separate shapes, and warnings for pieces the repair
// cuts off and for opaque pictures with no clear shape. Oracles: shapes of known area and place.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "import_oracles.hpp"
#include "meko/import/import.hpp"
#include "meko/raster/canvas.hpp"
#include "meko/raster/png.hpp"

namespace meko::import {
namespace {

using test::polygon_area;

std::filesystem::path write_svg(const std::string& name, const std::string& size, const std::string& body)
{
    const auto path = test::scratch_dir("rules_" + name) / (name + ".svg");
    test::write_text(path, "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" " + size +
                               ">\n" + body + "\n</svg>\n");
    return path;
}

Imported import_at(const std::filesystem::path& path, double tolerance, bool all = false)
{
    ImportOptions options;
    options.scale = 1.0;
    options.trace.tolerance = tolerance;
    options.all = all;
    return import_file(path, options);
}

// A five-pointed star {5/2} drawn as one self-crossing path, stroke 0.1 wide and no fill, as the
// openclipart shapes/stars files are: the area of the pentagram's outline (its points and the
// pentagon inside), R = 40.
std::string hairline_star()
{
    std::string d = "M";
    for (int k = 0; k <= 5; ++k) {
        const double a = M_PI / 2 + 2 * (2 * M_PI / 5) * k;
        d += " " + std::to_string(50 + 40 * std::cos(a)) + "," + std::to_string(50 - 40 * std::sin(a));
    }
    return "<path d=\"" + d + " Z\" fill=\"none\" stroke=\"black\" stroke-width=\"0.1\"/>";
}

double pentagram_area(double outer_radius)
{
    // Ten vertices alternating between R and the inner radius r = R cos(72) / cos(36).
    const double r = outer_radius * std::cos(2 * M_PI / 5) / std::cos(M_PI / 5);
    return 5.0 * outer_radius * r * std::sin(M_PI / 5);
}

TEST(RealArtRules, HairlineStarImportsAsTheFilledStar)
{
    const auto path = write_svg("star", "width=\"100\" height=\"100\"", hairline_star());
    const double truth = pentagram_area(40.0);
    // At the default tolerance and at a coarse one (whose pixel, a quarter of 1 unit, is 2.5
    // times the stroke: rendered again at the finest pixel).
    for (const double tolerance : {0.0, 1.0}) {
        const Imported imported = import_at(path, tolerance);
        const auto& hull = imported.hulls.at(0).hull;
        EXPECT_NEAR(polygon_area(hull), truth, 0.03 * truth) << "tolerance " << tolerance;
        EXPECT_GE(hull.size(), 10u) << "tolerance " << tolerance; // five points, five notches
        const Vec2 c = test::centroid(hull);
        EXPECT_NEAR(c.x, 50.0, 0.5);
        EXPECT_NEAR(c.y, -50.0, 0.5);
    }
}

TEST(RealArtRules, DefaultToleranceIsRelativeToThePicture)
{
    // A 48 x 48 icon: a disc of radius 20. 1 CSS pixel would be 5% of its radius.
    const auto path =
        write_svg("icon", "width=\"48\" height=\"48\"", "<circle cx=\"24\" cy=\"24\" r=\"20\"/>");
    const Imported imported = import_at(path, 0.0);
    EXPECT_NEAR(imported.tolerance, 40.0 * relative_tolerance, 0.01 * 40.0 * relative_tolerance);
    const double truth = M_PI * 400.0;
    EXPECT_NEAR(polygon_area(imported.hulls.at(0).hull), truth, 0.004 * truth);
    EXPECT_NEAR(imported.grid.pixel, imported.tolerance / 4.0, 1e-12);
    // Given, it is used as given, and the area is coarser.
    const Imported coarse = import_at(path, 1.0);
    EXPECT_EQ(coarse.tolerance, 1.0);
    EXPECT_GT(std::abs(polygon_area(coarse.hulls.at(0).hull) - truth), 0.008 * truth);

    EXPECT_EQ(resolved_tolerance(0.0, 100.0, true), 0.2);  // raster: 1/500 ...
    EXPECT_EQ(resolved_tolerance(0.0, 2000.0, true), 1.0); // ... at most a pixel
    EXPECT_EQ(resolved_tolerance(0.0, 2000.0, false), 4.0);
    EXPECT_EQ(resolved_tolerance(0.5, 2000.0, false), 0.5);
}

TEST(RealArtRules, EqualShapesGiveTheTopLeftOne)
{
    // Six identical buttons, 3 x 2, on a 400 x 300 page; their x and y offsets are not whole pixels.
    std::string body;
    for (int row = 0; row < 2; ++row)
        for (int col = 0; col < 3; ++col)
            body += "<rect x=\"" + std::to_string(20.3 + 120 * col) + "\" y=\"" +
                    std::to_string(30.7 + 130 * row) + "\" width=\"90\" height=\"60\" rx=\"10\"/>";
    const auto path = write_svg("buttons", "width=\"400\" height=\"300\"", body);
    const Imported imported = import_at(path, 0.0, true);
    ASSERT_EQ(imported.hulls.size(), 6u);
    const Vec2 c = test::centroid(imported.hulls[0].hull);
    EXPECT_NEAR(c.x, 20.3 + 45.0, 0.5);
    EXPECT_NEAR(c.y, -(30.7 + 30.0), 0.5);
    // A clearly larger shape wins wherever it is.
    const auto bigger = write_svg("bigger", "width=\"400\" height=\"300\"",
                                  body + "<rect x=\"260\" y=\"240\" width=\"120\" height=\"50\"/>");
    const Vec2 b = test::centroid(import_at(bigger, 0.0).hulls.at(0).hull);
    EXPECT_NEAR(b.x, 320.0, 0.5);
}

TEST(RealArtRules, PixelsTouchingAtACornerAreSeparateShapes)
{
    raster::Image image(64, 64, {0, 0, 0, 0});
    for (int y = 10; y < 30; ++y)
        for (int x = 10; x < 30; ++x) image.at(x, y) = {0, 0, 0, 255};
    for (int y = 30; y < 50; ++y)
        for (int x = 30; x < 50; ++x) image.at(x, y) = {0, 0, 0, 255};
    const auto path = test::scratch_dir("rules_corner") / "corner.png";
    raster::write_png(path, image);
    const Imported imported = import_at(path, 0.0, true);
    ASSERT_EQ(imported.hulls.size(), 2u);
    EXPECT_NEAR(polygon_area(imported.hulls[0].hull), 400.0, 4.0);
    // Equal: the top-left one (image rows grow downwards, hull y upwards).
    EXPECT_NEAR(test::centroid(imported.hulls[0].hull).x, 20.0, 0.5);
    EXPECT_TRUE(imported.warnings.empty());
}

TEST(RealArtRules, OpaquePictureWithNoClearShapeWarns)
{
    // A grey gradient, opaque everywhere: darkness gives no shape.
    raster::Image image(100, 100);
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
            const auto v = static_cast<std::uint8_t>(40 + 1.8 * x);
            image.at(x, y) = {v, v, v, 255};
        }
    const auto dir = test::scratch_dir("rules_opaque");
    raster::write_png(dir / "gradient.png", image);
    const Imported imported = import_at(dir / "gradient.png", 0.0);
    ASSERT_EQ(imported.warnings.size(), 1u);
    EXPECT_NE(imported.warnings[0].find("no clear shape"), std::string::npos) << imported.warnings[0];

    // Dark ink on white paper is clear: no warning.
    raster::Image ink(100, 100);
    raster::Canvas(ink).fill_polygon(std::vector<Vec2>{{20, 20}, {80, 20}, {50, 80}}, {10, 10, 10, 255});
    raster::write_png(dir / "ink.png", ink);
    EXPECT_TRUE(import_at(dir / "ink.png", 0.0).warnings.empty());
}

TEST(RealArtRules, RepairCuttingOffAPieceWarns)
{
    // A 20 x 20 square and a 10 x 10 one meeting at a corner, as one outline: the small one is cut.
    Outlines outlines;
    outlines.outer = {{{0, 0}, {20, 0}, {20, 20}, {30, 20}, {30, 30}, {20, 30}, {20, 20}, {0, 20}}};
    ImportOptions options;
    options.scale = 1.0;
    const Imported imported = make_hulls(outlines, options, "pinched.png", "pinched");
    ASSERT_EQ(imported.warnings.size(), 1u);
    EXPECT_NE(imported.warnings[0].find("1 piece(s) cut off"), std::string::npos) << imported.warnings[0];
    EXPECT_NE(imported.warnings[0].find("20% of its area"), std::string::npos) << imported.warnings[0];

    outlines.outer = {{{0, 0}, {20, 0}, {20, 20}, {0, 20}}};
    EXPECT_TRUE(make_hulls(outlines, options, "square.png", "square").warnings.empty());
}

} // namespace
} // namespace meko::import
