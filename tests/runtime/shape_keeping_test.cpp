#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "meko/internal/parabola.hpp"
#include "meko/internal/shape_keeping.hpp"
#include "meko/render_geometry.hpp"

namespace {

using meko::Vec2;

// A regular n-gon of circumradius r, counter-clockwise, as a hull shape at rest.
std::vector<Vec2> regular_polygon(int n, double r)
{
    std::vector<Vec2> points;
    for (int k = 0; k < n; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / n;
        points.push_back({r * std::cos(angle), r * std::sin(angle)});
    }
    return points;
}

meko::HullShape rest_shape_of(const std::vector<Vec2>& points)
{
    meko::HullShape shape;
    for (std::size_t k = 0; k < points.size(); ++k)
        shape.rest_lengths.push_back(meko::length(points[(k + 1) % points.size()] - points[k]));
    shape.rest_area = meko::polygon_area(points);
    return shape;
}

// Area enclosed by the hull with each spring's true parabola, measured by a very fine polyline on
// the parabola (an independent oracle: no closed-form area, converging as 1/segments^2).
double fine_outline_area(const std::vector<Vec2>& hull, const std::vector<double>& heights)
{
    constexpr int segments = 4000;
    std::vector<Vec2> outline(hull.size() * segments);
    meko::tessellate_outline(hull, heights, segments, false, outline);
    return meko::polygon_area(outline);
}

double chord(const std::vector<Vec2>& hull, std::size_t k)
{
    return meko::length(hull[(k + 1) % hull.size()] - hull[k]);
}

TEST(PolygonArea, SquareAndConcaveAndClockwise)
{
    const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    EXPECT_DOUBLE_EQ(meko::polygon_area(square), 4.0);
    const std::vector<Vec2> notch{{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}}; // 16 minus triangle 4*3/2
    EXPECT_DOUBLE_EQ(meko::polygon_area(notch), 10.0);
    const std::vector<Vec2> clockwise{{0, 0}, {0, 2}, {2, 2}, {2, 0}};
    EXPECT_DOUBLE_EQ(meko::polygon_area(clockwise), -4.0);
}

TEST(PerimeterKeeping, ShortenedSpringsBendToTheirRestLengthStretchedStayStraight)
{
    const std::vector<Vec2> rest = regular_polygon(6, 1.0);
    const meko::HullShape shape = rest_shape_of(rest);
    std::vector<Vec2> hull = rest;
    hull[0] = {0.8, 0.05};  // springs 5 and 0 shorter
    hull[3] = {-1.3, -0.1}; // springs 2 and 3 longer
    std::vector<double> heights(hull.size());
    meko::perimeter_bend_heights(hull, shape, heights);
    for (std::size_t k = 0; k < hull.size(); ++k) {
        const double c = chord(hull, k);
        const double d = shape.rest_lengths[k];
        if (c >= d) {
            EXPECT_EQ(heights[k], 0.0) << "spring " << k;
            continue;
        }
        EXPECT_GT(heights[k], 0.0) << "spring " << k;
        // Arc length of the drawn parabola by a fine polyline on it (relative error ~ 1e-9).
        constexpr int segments = 20000;
        const std::vector<Vec2> one{hull[k], hull[(k + 1) % hull.size()]};
        std::vector<Vec2> pts(2 * segments);
        const std::vector<double> h{heights[k], 0.0};
        meko::tessellate_outline(one, h, segments, false, pts);
        double arc = 0.0;
        for (int i = 0; i < segments; ++i) arc += meko::length(pts[i + 1] - pts[i]);
        EXPECT_NEAR(arc, d, 1e-6 * d) << "spring " << k;
    }
}

TEST(PerimeterKeeping, BendsOutward)
{
    const std::vector<Vec2> rest = regular_polygon(4, 1.0);
    const meko::HullShape shape = rest_shape_of(rest);
    std::vector<Vec2> hull = rest;
    for (Vec2& p : hull) p *= 0.9; // everything shorter
    std::vector<double> heights(hull.size());
    meko::perimeter_bend_heights(hull, shape, heights);
    EXPECT_GT(fine_outline_area(hull, heights), meko::polygon_area(hull));
}

class AreaKeeping : public ::testing::Test {
protected:
    void expect_rest_area(const std::vector<Vec2>& hull)
    {
        heights.assign(hull.size(), 0.0);
        meko::area_bend_heights(hull, shape, heights);
        for (const double h : heights) ASSERT_TRUE(std::isfinite(h));
        EXPECT_NEAR(fine_outline_area(hull, heights), shape.rest_area, 1e-6 * shape.rest_area);
        // The drawn outline (default segments, exact_area) encloses the rest area too.
        std::vector<Vec2> drawn(hull.size() * meko::default_segments_per_spring);
        meko::tessellate_outline(hull, heights, meko::default_segments_per_spring, true, drawn);
        EXPECT_NEAR(meko::polygon_area(drawn), shape.rest_area, 1e-9 * shape.rest_area);
    }

    std::vector<Vec2> rest = regular_polygon(8, 1.0);
    meko::HullShape shape = rest_shape_of(rest);
    std::vector<double> heights;
};

TEST_F(AreaKeeping, SquashedBodyFollowsThePaperWhenAreaIsLost)
{
    // Squash vertically: side springs compress, area shrinks (the paper's figure 8, docs/paper.md section 7).
    std::vector<Vec2> hull = rest;
    for (Vec2& p : hull) p = {p.x * 1.1, p.y * 0.7};
    ASSERT_LT(meko::polygon_area(hull), shape.rest_area);
    expect_rest_area(hull);
    // dP > 0: compressed springs bend outward, stretched ones inward, each by x / Sk shares.
    double si = 0.0, sk = 0.0;
    for (std::size_t k = 0; k < hull.size(); ++k) {
        const double x = chord(hull, k) - shape.rest_lengths[k];
        (x > 0 ? si : sk) += std::fabs(x);
    }
    ASSERT_GT(si, 0.0);
    ASSERT_GT(sk, 0.0);
    const double dp = shape.rest_area - meko::polygon_area(hull);
    for (std::size_t k = 0; k < hull.size(); ++k) {
        const double c = chord(hull, k);
        const double x = c - shape.rest_lengths[k];
        const double area = meko::parabola_area(c, heights[k]);
        if (x < 0) {
            EXPECT_NEAR(area, (-x / sk) * (dp + (si / sk) * dp), 1e-12) << k;
        } else {
            EXPECT_NEAR(area, -(x / sk) * dp, 1e-12) << k;
        }
    }
}

TEST_F(AreaKeeping, StretchedBodyFollowsThePaperWhenAreaIsGained)
{
    std::vector<Vec2> hull = rest;
    for (Vec2& p : hull) p = {p.x * 1.3, p.y * 0.95};
    ASSERT_GT(meko::polygon_area(hull), shape.rest_area);
    expect_rest_area(hull);
    double si = 0.0, sk = 0.0;
    for (std::size_t k = 0; k < hull.size(); ++k) {
        const double x = chord(hull, k) - shape.rest_lengths[k];
        (x > 0 ? si : sk) += std::fabs(x);
    }
    const double loss = meko::polygon_area(hull) - shape.rest_area; // |dP|
    for (std::size_t k = 0; k < hull.size(); ++k) {
        const double c = chord(hull, k);
        const double x = c - shape.rest_lengths[k];
        const double area = meko::parabola_area(c, heights[k]);
        if (x > 0) {
            EXPECT_NEAR(area, -(x / si) * (loss + (sk / si) * loss), 1e-12) << k;
        } else {
            EXPECT_NEAR(area, (-x / si) * loss, 1e-12) << k;
        }
    }
}

TEST_F(AreaKeeping, AtRestNothingBends)
{
    std::vector<Vec2> hull = rest;
    for (Vec2& p : hull) p += Vec2{3.0, -2.0};
    heights.assign(hull.size(), 1.0);
    meko::area_bend_heights(hull, shape, heights);
    for (const double h : heights) EXPECT_NEAR(h, 0.0, 1e-12);
}

TEST_F(AreaKeeping, UniformShrinkHasNoStretchedSprings)
{
    // Area lost, every spring compressed: only compressed springs bend, outward.
    std::vector<Vec2> hull = rest;
    for (Vec2& p : hull) p *= 0.8;
    expect_rest_area(hull);
    for (const double h : heights) EXPECT_GT(h, 0.0);
}

TEST_F(AreaKeeping, UniformGrowthHasNoCompressedSprings)
{
    std::vector<Vec2> hull = rest;
    for (Vec2& p : hull) p *= 1.2;
    expect_rest_area(hull);
    for (const double h : heights) EXPECT_LT(h, 0.0);
}

TEST_F(AreaKeeping, AreaTooLargeWithOnlyCompressedSpringsBendsThemInward)
{
    // A shear-free shape change that keeps every spring compressed yet gains area is impossible for
    // a convex hull, so use a concave rest shape: a notched square whose notch springs shorten.
    rest = {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}};
    shape = rest_shape_of(rest);
    std::vector<Vec2> hull = rest;
    hull[3] = {2.0, 3.0}; // notch pulled out: springs 2 and 3 shorter, area larger
    ASSERT_GT(meko::polygon_area(hull), shape.rest_area);
    expect_rest_area(hull);
    EXPECT_LT(heights[2], 0.0);
    EXPECT_LT(heights[3], 0.0);
    // The paper's bend of spring 2 alone would swing past the corner at (4, 4) (67 degrees against its
    // 63.4): capped, it leaves the rest of the area to the others, so spring 0, at rest length, bends
    // inward too instead of the outline crossing itself.
    EXPECT_LE(heights[0], 0.0);
}

TEST_F(AreaKeeping, AllSpringsAtRestLengthButAreaLostUsesLengths)
{
    // A rhombus sheared from a square: same edge lengths, less area.
    rest = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    shape = rest_shape_of(rest);
    const double s = std::sqrt(0.5);
    std::vector<Vec2> hull{{0, 0}, {1, 0}, {1 + s, s}, {s, s}};
    expect_rest_area(hull);
    for (const double h : heights) EXPECT_GT(h, 0.0);
}

TEST_F(AreaKeeping, ZeroLengthSpringsCarryNoArea)
{
    std::vector<Vec2> hull = rest;
    for (Vec2& p : hull) p *= 0.9;
    hull[1] = hull[0]; // spring 0 has zero length
    expect_rest_area(hull);
    EXPECT_EQ(heights[0], 0.0);
}

TEST_F(AreaKeeping, CollapsedBodyStaysFinite)
{
    std::vector<Vec2> hull(rest.size(), Vec2{1.0, 2.0});
    heights.assign(hull.size(), 1.0);
    meko::area_bend_heights(hull, shape, heights);
    for (const double h : heights) EXPECT_EQ(h, 0.0);
    meko::perimeter_bend_heights(hull, shape, heights);
    for (std::size_t k = 0; k < hull.size(); ++k) EXPECT_DOUBLE_EQ(heights[k], 0.5 * shape.rest_lengths[k]);
    std::vector<Vec2> drawn(hull.size() * 4);
    meko::tessellate_outline(hull, heights, 4, false, drawn);
    for (const Vec2 p : drawn) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
}

TEST(ShapeKeepingNone, WritesZerosAndOutlineIsTheHull)
{
    const std::vector<Vec2> rest = regular_polygon(5, 1.0);
    const meko::HullShape shape = rest_shape_of(rest);
    std::vector<double> heights(rest.size(), 7.0);
    meko::compute_bend_heights(meko::ShapeKeeping::none, rest, shape, heights);
    for (const double h : heights) EXPECT_EQ(h, 0.0);

    meko::BodyOutline outline({4, 3, 2, 1, 0}, {}, meko::ShapeKeeping::none);
    EXPECT_EQ(outline.point_count(), 5u);
    EXPECT_TRUE(outline.shape().rest_lengths.empty());
    std::vector<Vec2> drawn(outline.point_count());
    outline.build(rest, drawn);
    for (std::size_t k = 0; k < drawn.size(); ++k) EXPECT_EQ(drawn[k], rest[4 - k]);
    EXPECT_TRUE(outline.heights().empty());
}

TEST(Tessellation, PointsLieOnTheParabola)
{
    const std::vector<Vec2> hull{{0, 0}, {2, 0}}; // spring 0 along +x: outward is -y
    const std::vector<double> heights{0.5, 0.0};
    std::vector<Vec2> pts(2 * 4);
    meko::tessellate_outline(hull, heights, 4, false, pts);
    EXPECT_EQ(pts[0], (Vec2{0, 0}));
    EXPECT_NEAR(pts[1].x, 0.5, 1e-15);
    EXPECT_NEAR(pts[1].y, -0.5 * (1 - 0.25), 1e-15);
    EXPECT_NEAR(pts[2].y, -0.5, 1e-15);
    EXPECT_EQ(pts[4], (Vec2{2, 0}));
    EXPECT_NEAR(pts[6].x, 1.0, 1e-15); // the straight way back
    EXPECT_NEAR(pts[6].y, 0.0, 1e-15);
}

} // namespace
