// Area keeping's drawn outline never crosses itself: in samples/scenes/terrain.scene.json (whose
// blob used to sprout spikes a body-length long when a hull spring nearly collapsed), in the drop
// of three soft squares, and for a hull with one spring squashed to a micrometre. Crossing is
// judged by the exact segment predicate on the drawn polyline.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "meko/asset.hpp"
#include "meko/internal/collision.hpp"
#include "meko/internal/shape_keeping.hpp"
#include "meko/render_geometry.hpp"
#include "meko/scene.hpp"
#include "meko/world.hpp"

namespace meko {
namespace {

// The closed polyline without repeated consecutive points (a collapsed spring is drawn as a point).
std::vector<Vec2> without_repeats(std::span<const Vec2> loop)
{
    std::vector<Vec2> points;
    for (Vec2 p : loop)
        if (points.empty() || !(points.back() == p)) points.push_back(p);
    while (points.size() > 1 && points.back() == points.front()) points.pop_back();
    return points;
}

// Whether two non-adjacent edges of the closed polyline share a point, or two adjacent ones
// overlap beyond their common vertex (by the exact predicates).
bool crosses_itself(std::span<const Vec2> loop)
{
    const std::vector<Vec2> p = without_repeats(loop);
    const std::size_t n = p.size();
    if (n < 4) return false;
    const auto next = [&](std::size_t k) { return p[(k + 1) % n]; };
    for (std::size_t i = 0; i < n; ++i) {
        // An adjacent edge folding back onto this one: collinear and pointing back.
        const Vec2 a = p[i];
        const Vec2 b = next(i);
        const Vec2 c = next((i + 1) % n);
        if (orientation(a, b, c) == 0 && dot(b - a, c - b) < 0.0) return true;
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue; // adjacent through the closing edge
            if (segments_touch(a, b, p[j], next(j))) return true;
        }
    }
    return false;
}

std::span<const Vec2> outline_of(const RenderGeometry& g, std::size_t body)
{
    const BodyRenderRange& r = g.bodies[body];
    return std::span(g.outline).subspan(r.first_outline_point, r.outline_point_count);
}

std::vector<Vec2> hull_polygon(const World& world, BodyId body)
{
    std::vector<Vec2> points;
    for (std::uint32_t p : world.hull(body)) points.push_back(world.position(p));
    return points;
}

struct CrossingCount {
    int outline_frames = 0;          // frames where a kept body's hull polygon is simple, its outline not
    int folded_hull_frames = 0;      // frames where its hull polygon itself crosses (physics, not drawing)
    double worst_height_ratio = 0.0; // largest |bend height| / chord of its spring
};

// Steps `world` for `steps` steps, drawing it after each, and counts the crossings of the outlines
// of the bodies that keep their area.
CrossingCount count_crossings(World& world, int steps)
{
    RenderGeometryBuilder builder;
    builder.add_world(world);
    CrossingCount count;
    for (int s = 0; s < steps; ++s) {
        world.step();
        builder.update(world);
        for (std::size_t b = 0; b < world.bodies().size(); ++b) {
            if (world.bodies()[b].shape_keeping != ShapeKeeping::area) continue;
            const BodyId id = world.bodies()[b].id;
            const auto rest = world.hull_rest_lengths(id);
            const auto hull = hull_polygon(world, id);
            std::vector<double> heights(hull.size());
            HullShape shape;
            shape.rest_lengths.assign(rest.begin(), rest.end());
            shape.rest_area = world.bodies()[b].rest_area;
            area_bend_heights(hull, shape, heights);
            for (std::size_t k = 0; k < heights.size(); ++k) {
                const double chord = length(hull[(k + 1) % hull.size()] - hull[k]);
                if (chord > 0.0)
                    count.worst_height_ratio =
                        std::max(count.worst_height_ratio, std::abs(heights[k]) / chord);
            }
            // A hull polygon that folds over itself (the physics: body self-contact is off) is
            // drawn crossed whatever the bends; those frames are counted apart.
            if (crosses_itself(hull)) {
                ++count.folded_hull_frames;
                continue;
            }
            count.outline_frames += crosses_itself(outline_of(builder.geometry(), b));
        }
    }
    return count;
}

TEST(OutlineSelfIntersection, TerrainSceneBlobNeverSproutsSpikes)
{
    const Scene scene = read_scene(std::string(MEKO_SAMPLES_DIR) + "/scenes/terrain.scene.json");
    World world = load_world(scene);
    const CrossingCount count = count_crossings(world, 600); // 5 s
    EXPECT_EQ(count.outline_frames, 0);
    EXPECT_LE(count.worst_height_ratio, 1.0 + 1e-12);
    // The blob's hull folds on the slope for a few frames (9 of 600 measured): never for long.
    EXPECT_LT(count.folded_hull_frames, 30);
}

TEST(OutlineSelfIntersection, DroppedBlobsWithAreaKeepingNeverCrossThemselves)
{
    WorldDef def;
    def.dt = 1.0 / 240.0;
    World world(def);
    const Asset blob = read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/blob.refined.meko");
    for (int k = 0; k < 3; ++k) {
        BodyDef body;
        body.position = {3.0 * k, 1.5 + k};
        body.rotation = 0.4 * k;
        body.stiffness_scale = 0.5;
        body.shape_keeping = ShapeKeeping::area;
        world.add_body(blob, body);
    }
    const std::vector<Vec2> ground{{-3.0, 0.0}, {10.0, 0.0}};
    world.add_obstacle(ground);
    const CrossingCount count = count_crossings(world, 480);
    EXPECT_EQ(count.outline_frames, 0);
    EXPECT_LE(count.worst_height_ratio, 1.0 + 1e-12);
    EXPECT_LT(count.folded_hull_frames, 60); // 23 of 3 x 480 measured
}

// A hull whose bottom spring is squashed to 1e-6 m (its two particles pushed together) and which
// has lost area: the paper gives that spring most of it (a bend of 690 km); no bend may be taller
// than its chord, and the other springs bring most of the area back.
TEST(OutlineSelfIntersection, ACollapsedSpringGetsNoSpike)
{
    const std::vector<Vec2> now{{0.5, 0.0}, {0.5 + 1e-6, 0.0}, {1.0, 0.5},
                                {1.0, 1.0}, {0.0, 1.0},        {0.0, 0.5}};
    HullShape shape;
    shape.rest_lengths = {0.5, 0.5, 0.5, 1.0, 0.5, 0.5};
    shape.rest_area = polygon_area(now) + 0.1;
    std::vector<double> heights(now.size());
    area_bend_heights(now, shape, heights);
    for (std::size_t k = 0; k < heights.size(); ++k) {
        const double chord = length(now[(k + 1) % now.size()] - now[k]);
        EXPECT_LE(std::abs(heights[k]), (1.0 + 1e-12) * chord) << "spring " << k;
    }
    std::vector<Vec2> drawn(now.size() * 8);
    tessellate_outline(now, heights, 8, true, drawn);
    // Most of the lost area comes back; not all: the two springs beside the collapsed one nearly
    // touch there, so neither may bend much.
    EXPECT_LT(std::abs(polygon_area(drawn) - shape.rest_area), 0.3 * (shape.rest_area - polygon_area(now)));
    EXPECT_FALSE(crosses_itself(drawn));
}

} // namespace
} // namespace meko
