// Shoelace areas far from the origin: World::hull_area and polygon_area of a body at (1e7, 1e7)
// against the exact area of the same (rounded) points, from rational arithmetic, and against the
// body's area at the origin.

#include <gtest/gtest.h>

#include <CGAL/Exact_rational.h>

#include <vector>

#include "meko/asset.hpp"
#include "meko/internal/shape_keeping.hpp"
#include "meko/world.hpp"

namespace meko {
namespace {

using Rational = CGAL::Exact_rational;

// Twice the signed area of a closed polygon, exactly, as a double.
double exact_area(const std::vector<Vec2>& points)
{
    Rational twice = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const Vec2 a = points[k];
        const Vec2 b = points[(k + 1) % points.size()];
        twice += Rational(a.x) * Rational(b.y) - Rational(a.y) * Rational(b.x);
    }
    return CGAL::to_double(twice / 2);
}

std::vector<Vec2> hull_points(const World& world, BodyId body)
{
    std::vector<Vec2> points;
    for (std::uint32_t p : world.hull(body)) points.push_back(world.position(p));
    return points;
}

TEST(ShoelacePrecision, AreaOfABodyFarFromTheOriginIsExactToRounding)
{
    const Asset asset = read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/blob.greedy.meko");
    World world;
    BodyDef near;
    BodyDef far;
    far.position = {1e7, 1e7};
    const BodyId at_origin = world.add_body(asset, near);
    const BodyId far_away = world.add_body(asset, far);

    const std::vector<Vec2> points = hull_points(world, far_away);
    const double exact = exact_area(points);
    // Relative to the first point the shoelace's terms are of the body's size, not 1e14.
    EXPECT_NEAR(world.hull_area(far_away), exact, 1e-12 * exact);
    EXPECT_NEAR(polygon_area(points), exact, 1e-12 * exact);
    // Placement rounds each coordinate by up to 1e-9 m there: the area moves by about that times
    // the perimeter.
    const double rounding = 2e-9 * world.hull_perimeter(far_away);
    EXPECT_NEAR(world.hull_area(far_away), world.hull_area(at_origin), rounding);
    EXPECT_NEAR(world.hull_area(at_origin), exact_area(hull_points(world, at_origin)),
                1e-12 * world.hull_area(at_origin));
}

// A tilted quadrilateral of about 0.46 m^2 translated to 1e7 (coordinates that are not short binary
// fractions, so that nothing cancels by luck): polygon_area within rounding of the exact area.
TEST(ShoelacePrecision, PolygonAreaOfATranslatedQuadrilateral)
{
    const double x = 1e7 + 0.1;
    const double y = 1e7 - 0.3;
    const std::vector<Vec2> tilted{{x, y}, {x + 0.7, y + 0.1}, {x + 0.5, y + 0.9}, {x - 0.1, y + 0.5}};
    const double exact = exact_area(tilted);
    EXPECT_NEAR(exact, 0.46, 1e-6);
    EXPECT_NEAR(polygon_area(tilted), exact, 1e-12 * exact);
}

} // namespace
} // namespace meko
