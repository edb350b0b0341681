#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "meko/internal/shape_keeping.hpp"
#include "meko/render_geometry.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

namespace {

using meko::Vec2;

// Length of the parabola of height `height` over the segment a-b, by a fine polyline on it.
double drawn_arc_length(Vec2 a, Vec2 b, double height)
{
    constexpr int segments = 4000;
    const std::vector<Vec2> chord{a, b};
    const std::vector<double> heights{height, 0.0};
    std::vector<Vec2> points(2 * segments);
    meko::tessellate_outline(chord, heights, segments, false, points);
    double arc = 0.0;
    for (int i = 0; i < segments; ++i) arc += meko::length(points[i + 1] - points[i]);
    return arc;
}

std::span<const Vec2> outline_of(const meko::RenderGeometry& g, std::size_t body)
{
    const meko::BodyRenderRange& r = g.bodies[body];
    return std::span(g.outline).subspan(r.first_outline_point, r.outline_point_count);
}

// Three soft squares, one per ShapeKeeping, fall side by side onto the ground and squash.
class DropTest : public ::testing::Test {
protected:
    DropTest() : world(meko::test::world_def({0.0, -9.81}, meko::Integrator::symplectic_euler, 1.0 / 240.0))
    {
        meko::test::SpringCoefficients soft;
        soft.stiffness = 60.0;
        soft.damping = 0.05;
        const meko::Asset square = meko::test::grid_square(1.0, 4, 0.05, soft);
        const meko::ShapeKeeping keepings[] = {meko::ShapeKeeping::none, meko::ShapeKeeping::perimeter,
                                               meko::ShapeKeeping::area};
        for (int k = 0; k < 3; ++k) {
            meko::BodyDef def = meko::test::body_at({3.0 * k, 1.2});
            def.shape_keeping = keepings[k];
            world.add_body(square, def);
        }
        const std::vector<Vec2> ground{{-2.0, 0.0}, {9.0, 0.0}};
        world.add_obstacle(ground);
        builder.add_world(world);
    }

    meko::World world;
    meko::RenderGeometryBuilder builder;
};

TEST_F(DropTest, AreaKeepingHoldsTheRestAreaAtEveryStep)
{
    const double rest_area = world.bodies()[2].rest_area;
    double worst_kept = 0.0;
    double worst_unkept = 0.0;
    for (int step = 0; step < 360; ++step) {
        world.step();
        builder.update(world);
        const double kept = meko::polygon_area(outline_of(builder.geometry(), 2));
        const double unkept = meko::polygon_area(outline_of(builder.geometry(), 0));
        worst_kept = std::max(worst_kept, std::fabs(kept - rest_area) / rest_area);
        worst_unkept = std::max(worst_unkept, std::fabs(unkept - rest_area) / rest_area);
        ASSERT_LT(std::fabs(kept - rest_area), 1e-3 * rest_area) << "step " << step;
    }
    // The body did squash: without keeping, the drawn area is visibly off.
    EXPECT_GT(worst_unkept, 0.02) << "worst area error with keeping: " << worst_kept;
    EXPECT_LT(worst_kept, 1e-9);
}

TEST_F(DropTest, PerimeterKeepingBendsEveryShortenedSpringToItsRestLength)
{
    const meko::BodyOutline& outline = builder.outline(1);
    const auto rest = world.hull_rest_lengths(world.bodies()[1].id);
    int bent = 0;
    for (int step = 0; step < 360; ++step) {
        world.step();
        builder.update(world);
        if (step % 20 != 0) continue;
        const auto hull = outline.hull_points();
        const auto heights = outline.heights();
        for (std::size_t k = 0; k < hull.size(); ++k) {
            const Vec2 a = hull[k];
            const Vec2 b = hull[(k + 1) % hull.size()];
            if (meko::length(b - a) >= rest[k]) {
                EXPECT_EQ(heights[k], 0.0);
                continue;
            }
            ++bent;
            EXPECT_NEAR(drawn_arc_length(a, b, heights[k]), rest[k], 1e-6 * rest[k]) << "step " << step;
        }
    }
    EXPECT_GT(bent, 10);
}

} // namespace
