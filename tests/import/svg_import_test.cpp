// SVG import, rendered (librsvg) and traced: shapes of known area through paths (absolute,
// relative, arcs), basic shapes, transforms, strokes, use/defs and CSS, with y flipped to point up.
// The outline is within the tolerance of the picture, so corners are checked to the tolerance and
// areas to the tolerance times the perimeter.

#include <gtest/gtest.h>

#include <cmath>

#include "import_oracles.hpp"
#include "meko/error.hpp"
#include "meko/import/import.hpp"

namespace meko::import {
namespace {

using test::polygon_area;

Imported import_svg(const std::string& name, const std::string& body, double tolerance, bool all = false)
{
    const auto dir = test::scratch_dir("svg_" + name);
    const auto path = dir / (name + ".svg");
    test::write_text(path, "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400\" "
                           "height=\"400\">\n" +
                               body + "\n</svg>\n");
    ImportOptions options;
    options.scale = 1.0;
    options.trace.tolerance = tolerance;
    options.all = all;
    return import_file(path, options);
}

// A circle of radius r about (cx, cy) as four cubic Beziers (control distance kappa r).
std::string four_bezier_circle(double cx, double cy, double r)
{
    const double k = 0.5522847498 * r;
    char d[512];
    std::snprintf(d, sizeof d,
                  "M %g %g C %g %g %g %g %g %g C %g %g %g %g %g %g C %g %g %g %g %g %g C %g %g %g %g %g %g Z",
                  cx + r, cy, cx + r, cy + k, cx + k, cy + r, cx, cy + r, cx - k, cy + r, cx - r, cy + k,
                  cx - r, cy, cx - r, cy - k, cx - k, cy - r, cx, cy - r, cx + k, cy - r, cx + r, cy - k,
                  cx + r, cy);
    return std::string("<path d=\"") + d + "\"/>";
}

TEST(SvgImport, CircleOfFourCubicBeziers)
{
    const double r = 100.0;
    const Imported imported = import_svg("circle", four_bezier_circle(150, 150, r), 0.2);
    ASSERT_EQ(imported.hulls.size(), 1u);
    const auto& hull = imported.hulls[0].hull;
    EXPECT_NEAR(polygon_area(hull), M_PI * r * r, 0.005 * M_PI * r * r);
    const Vec2 c = test::centroid(hull);
    EXPECT_NEAR(c.x, 150.0, 0.5);
    EXPECT_NEAR(c.y, -150.0, 0.5); // y flipped
    for (const Vec2 p : hull) EXPECT_NEAR(std::hypot(p.x - 150.0, p.y + 150.0), r, 0.25);
    EXPECT_EQ(imported.unit, std::string("SVG unit"));
    EXPECT_NO_THROW(meshgen::bake(imported.hulls[0], meshgen::Algorithm::cdt));
}

TEST(SvgImport, CircleElement)
{
    const Imported imported = import_svg("circle_element", "<circle cx=\"200\" cy=\"200\" r=\"50\"/>", 0.1);
    EXPECT_NEAR(polygon_area(imported.hulls.at(0).hull), M_PI * 2500.0, 0.005 * M_PI * 2500.0);
}

// What the picture shows: a circle centred on the viewport's corner shows a quarter of itself.
TEST(SvgImport, TheViewportClipsAsAViewerDoes)
{
    const Imported imported = import_svg("clipped", "<circle cx=\"0\" cy=\"0\" r=\"50\"/>", 0.1);
    EXPECT_NEAR(polygon_area(imported.hulls.at(0).hull), M_PI * 2500.0 / 4.0, 0.01 * M_PI * 2500.0 / 4.0);
}

TEST(SvgImport, RelativeCommandsAndArcs)
{
    // A 100 x 50 rectangle with a half disc of radius 50 below it (SVG y down): 5000 + 1250 pi.
    const Imported imported = import_svg("arc", "<path d=\"m 0 0 h 100 v 50 a 50 50 0 0 1 -100 0 z\"/>", 0.1);
    const auto& hull = imported.hulls.at(0).hull;
    EXPECT_NEAR(polygon_area(hull), 5000.0 + 1250.0 * M_PI, 0.005 * 8927.0);
    double lowest = 0.0;
    for (const Vec2 p : hull) lowest = std::min(lowest, p.y);
    EXPECT_NEAR(lowest, -100.0, 0.2); // the half disc hangs below the rectangle
}

TEST(SvgImport, NestedTransforms)
{
    const Imported imported =
        import_svg("transform",
                   "<g transform=\"translate(10 20)\"><rect x=\"0\" y=\"0\" width=\"40\" height=\"20\" "
                   "transform=\"scale(2)\"/></g>",
                   0.1);
    const auto& hull = imported.hulls.at(0).hull;
    EXPECT_NEAR(polygon_area(hull), 80.0 * 40.0, 0.1 * 240.0);
    for (const Vec2 p : hull) {
        EXPECT_TRUE(std::abs(p.x - 10.0) < 0.1 || std::abs(p.x - 90.0) < 0.1) << p.x;
        EXPECT_TRUE(std::abs(p.y + 20.0) < 0.1 || std::abs(p.y + 60.0) < 0.1) << p.y;
    }
}

TEST(SvgImport, PolygonEllipseAndAllShapes)
{
    const Imported imported = import_svg(
        "shapes", "<polygon points=\"0,0 100,0 50,80\"/><ellipse cx=\"300\" cy=\"300\" rx=\"60\" ry=\"30\"/>",
        0.1, true);
    ASSERT_EQ(imported.hulls.size(), 2u);
    // Largest first: the ellipse (pi 60 30), then the triangle.
    EXPECT_NEAR(polygon_area(imported.hulls[0].hull), M_PI * 1800.0, 0.005 * M_PI * 1800.0);
    EXPECT_NEAR(polygon_area(imported.hulls[1].hull), 4000.0, 0.1 * 300.0);
}

TEST(SvgImport, HoleIsDroppedAndCounted)
{
    const Imported imported =
        import_svg("hole", "<path d=\"M 0 0 H 100 V 100 H 0 Z M 25 25 V 75 H 75 V 25 Z\"/>", 0.1, true);
    ASSERT_EQ(imported.hulls.size(), 1u);
    EXPECT_EQ(imported.holes_dropped, 1u);
    EXPECT_NEAR(polygon_area(imported.hulls[0].hull), 10000.0, 0.1 * 400.0);
}

// Line art: a stroke with no fill is the band the pen draws, not its centre line.
TEST(SvgImport, StrokeWithoutFillIsTheBandItDraws)
{
    const Imported imported = import_svg(
        "stroke", "<path d=\"M 50 100 H 350\" fill=\"none\" stroke=\"black\" stroke-width=\"40\"/>", 0.1);
    const auto& hull = imported.hulls.at(0).hull;
    EXPECT_NEAR(polygon_area(hull), 300.0 * 40.0, 0.1 * 680.0);
    for (const Vec2 p : hull) {
        EXPECT_NEAR(std::abs(p.y + 100.0), 20.0, 0.1) << p.y;
        EXPECT_TRUE(std::abs(p.x - 50.0) < 0.1 || std::abs(p.x - 350.0) < 0.1) << p.x;
    }
}

// The silhouette of everything drawn: two overlapping shapes are one region, their union.
TEST(SvgImport, OverlappingShapesAreOneSilhouette)
{
    const Imported imported =
        import_svg("union",
                   "<rect x=\"0\" y=\"0\" width=\"100\" height=\"100\"/>"
                   "<rect x=\"50\" y=\"50\" width=\"100\" height=\"100\" fill=\"red\"/>",
                   0.1, true);
    ASSERT_EQ(imported.hulls.size(), 1u);
    EXPECT_NEAR(polygon_area(imported.hulls[0].hull), 17500.0, 0.1 * 600.0);
}

// What Inkscape writes and svgpp refused: xml:space, CSS with properties a renderer ignores,
// shapes reused through use/defs, a viewBox scaling user units to the document's size.
TEST(SvgImport, InkscapeFilesWithCssUseAndViewBox)
{
    const auto dir = test::scratch_dir("svg_inkscape");
    const auto path = dir / "inkscape.svg";
    test::write_text(path,
                     "<?xml version=\"1.0\"?>\n"
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
                     "xml:space=\"preserve\" width=\"200\" height=\"200\" viewBox=\"0 0 100 100\">"
                     "<style>.ink { fill: #123; text-align: center; }</style>"
                     "<defs><circle id=\"dot\" r=\"20\"/></defs>"
                     "<use xlink:href=\"#dot\" x=\"50\" y=\"50\" class=\"ink\"/></svg>\n");
    ImportOptions options;
    options.scale = 1.0;
    options.trace.tolerance = 0.1;
    const Imported imported = import_file(path, options);
    // The viewBox doubles every length: a disc of radius 40 about (100, 100) in CSS pixels.
    const auto& hull = imported.hulls.at(0).hull;
    EXPECT_NEAR(polygon_area(hull), M_PI * 1600.0, 0.005 * M_PI * 1600.0);
    const Vec2 c = test::centroid(hull);
    EXPECT_NEAR(c.x, 100.0, 0.2);
    EXPECT_NEAR(c.y, -100.0, 0.2);
}

TEST(SvgImport, NothingVisibleIsRefused)
{
    try {
        // A rectangle with neither fill nor stroke, a line without a stroke: nothing is drawn.
        import_svg("empty",
                   "<g><rect width=\"50\" height=\"50\" fill=\"none\"/><line x1=\"0\" y1=\"0\" x2=\"9\" "
                   "y2=\"9\"/></g>",
                   1.0);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("draws nothing visible"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("empty.svg"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace meko::import
