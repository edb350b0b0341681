// The drawn outline of a kept body never crosses itself (runtime/src/render/outline.cpp and
// shape_keeping.cpp): samples/scenes/terrain.scene.json run for 4 s at 60 frames per second as
// written, and with every body switched to perimeter and to area keeping. At every frame no two
// non-adjacent pieces of any body's drawn outline share a point, by the exact segment predicate;
// the only exception is a hull polygon that itself folds (the physics: body self-contact is off),
// whose crossing springs are drawn straight, so the outline crosses exactly where the hull does.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "meko/internal/collision.hpp"
#include "meko/internal/parabola.hpp"
#include "meko/internal/shape_keeping.hpp"
#include "meko/render_geometry.hpp"
#include "meko/scene.hpp"
#include "meko/world.hpp"

namespace meko {
namespace {

constexpr double frame_seconds = 1.0 / 60.0;
constexpr int frames = 240; // 4 s

// One drawn piece: the straight segment between two consecutive outline points, with the hull
// spring it belongs to.
struct Piece {
    Vec2 a;
    Vec2 b;
    std::size_t spring = 0;
};

// The closed outline as pieces, leaving out the zero-length ones (a collapsed spring drawn as a
// point): a renderer draws nothing there, and two pieces meeting across one are adjacent.
std::vector<Piece> pieces_of(std::span<const Vec2> loop, std::size_t points_per_spring)
{
    std::vector<Piece> pieces;
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const Vec2 a = loop[i];
        const Vec2 b = loop[i + 1 == loop.size() ? 0 : i + 1];
        if (!(a == b)) pieces.push_back({a, b, i / points_per_spring});
    }
    return pieces;
}

// Springs of the hull polygon that touch a spring they are not next to, or fold back onto the
// next one (collinear, pointing back): where the hull polygon itself is not simple. Zero-length
// springs are points: the springs on either side of them are next to each other.
std::vector<bool> folded_springs(std::span<const Vec2> hull)
{
    const std::size_t n = hull.size();
    std::vector<std::size_t> drawn; // springs of non-zero length, in order
    for (std::size_t k = 0; k < n; ++k)
        if (!(hull[k] == hull[(k + 1) % n])) drawn.push_back(k);
    std::vector<bool> folded(n, false);
    const std::size_t m = drawn.size();
    for (std::size_t i = 0; i < m; ++i) {
        const std::size_t k = drawn[i];
        const std::size_t next = drawn[(i + 1) % m];
        const Vec2 a = hull[k], b = hull[(k + 1) % n], c = hull[(next + 1) % n];
        if (m > 1 && orientation(a, b, c) == 0 && dot(b - a, c - b) < 0.0) folded[k] = folded[next] = true;
        for (std::size_t l = i + 2; l < m; ++l) {
            if (i == 0 && l == m - 1) continue; // next to each other through the end of the loop
            const std::size_t j = drawn[l];
            if (segments_touch(a, b, hull[j], hull[(j + 1) % n])) folded[k] = folded[j] = true;
        }
    }
    return folded;
}

// Whether two non-adjacent pieces of the drawn outline share a point, or two adjacent ones overlap
// beyond their common point (by the exact predicates), other than pieces of two springs that are
// `folded` (where the hull polygon itself crosses).
bool crosses_itself(std::span<const Vec2> loop, std::size_t points_per_spring,
                    const std::vector<bool>& folded)
{
    const std::vector<Piece> p = pieces_of(loop, points_per_spring);
    const std::size_t n = p.size();
    const auto excused = [&](const Piece& x, const Piece& y) { return folded[x.spring] && folded[y.spring]; };
    for (std::size_t i = 0; i < n; ++i) {
        // The next piece folding back onto this one (collinear, pointing back) overlaps it.
        const Piece& next = p[(i + 1) % n];
        if (orientation(p[i].a, p[i].b, next.b) == 0 && dot(p[i].b - p[i].a, next.b - next.a) < 0.0 &&
            !excused(p[i], next))
            return true;
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue; // adjacent through the closing piece
            if (segments_touch(p[i].a, p[i].b, p[j].a, p[j].b) && !excused(p[i], p[j])) return true;
        }
    }
    return false;
}

std::vector<Vec2> hull_polygon(const World& world, BodyId body)
{
    std::vector<Vec2> points;
    for (std::uint32_t p : world.hull(body)) points.push_back(world.position(p));
    return points;
}

struct Tally {
    int checked = 0;              // body frames checked
    int crossing_frames = 0;      // body frames whose outline crosses itself other than where the hull does
    int folded_frames = 0;        // body frames whose hull polygon itself is not simple
    int unstraight_folds = 0;     // folded springs drawn bent (the fallback is the straight hull)
    double first_crossing = -1.0; // time (s) of the first crossing frame
    std::string first_crossing_body;
    std::vector<std::pair<std::size_t, int>> crossings; // (body, frame) of every crossing frame
    std::vector<int> folded_per_body;
    double worst_perimeter = 0.0; // largest relative drawn-perimeter shortfall of a perimeter body
    double perimeter_sum = 0.0;   // the sum of that shortfall over frames
    int perimeter_frames = 0;
    double worst_area = 0.0;      // largest relative drawn-area error of an area body
    double worst_hull_area = 0.0; // the same for its hull polygon (what keeping corrects)
};

// Arc length of a parabola of height h over a chord c.
double arc_length(double chord, double height)
{
    if (chord == 0.0) return 2.0 * std::abs(height);
    return chord * (1.0 + parabola_arc_excess(4.0 * height / chord));
}

void check_frame(const World& world, const RenderGeometryBuilder& builder, double time, Tally& tally)
{
    const RenderGeometry& g = builder.geometry();
    for (std::size_t b = 0; b < world.bodies().size(); ++b) {
        const Body& body = world.bodies()[b];
        const BodyOutline& outline = builder.outline(b);
        const std::vector<Vec2> hull = hull_polygon(world, body.id);
        const std::size_t per_spring = body.shape_keeping == ShapeKeeping::none
                                           ? 1
                                           : static_cast<std::size_t>(outline.segments_per_spring());
        const BodyRenderRange& r = g.bodies[b];
        const auto loop = std::span(g.outline).subspan(r.first_outline_point, r.outline_point_count);
        const std::vector<bool> folded = folded_springs(hull);
        const bool hull_folds = std::find(folded.begin(), folded.end(), true) != folded.end();
        ++tally.checked;
        tally.folded_frames += hull_folds;
        tally.folded_per_body.resize(world.bodies().size());
        tally.folded_per_body[b] += hull_folds;
        for (std::size_t k = 0; k < hull.size(); ++k)
            if (folded[k] && !outline.heights().empty() && outline.heights()[k] != 0.0)
                ++tally.unstraight_folds;

        const bool crosses = crosses_itself(loop, per_spring, folded);
        if (crosses) {
            if (tally.crossing_frames == 0) {
                tally.first_crossing = time;
                tally.first_crossing_body =
                    std::to_string(b) + " (" + std::to_string(hull.size()) + " hull springs)";
            }
            ++tally.crossing_frames;
            tally.crossings.emplace_back(b, static_cast<int>(std::lround(time / frame_seconds)));
        }

        // How far keeping holds where a bend was limited.
        if (body.shape_keeping == ShapeKeeping::perimeter && !hull_folds) {
            // Shortened springs should be drawn at their rest length (stretched ones are drawn
            // straight by design): what they fall short by, against the rest perimeter.
            const auto rest = world.hull_rest_lengths(body.id);
            double perimeter = 0.0, short_by = 0.0;
            for (std::size_t k = 0; k < hull.size(); ++k) {
                perimeter += rest[k];
                const double chord = length(hull[(k + 1) % hull.size()] - hull[k]);
                if (chord < rest[k]) short_by += rest[k] - arc_length(chord, outline.heights()[k]);
            }
            tally.worst_perimeter = std::max(tally.worst_perimeter, short_by / perimeter);
            tally.perimeter_sum += short_by / perimeter;
            ++tally.perimeter_frames;
        }
        if (body.shape_keeping == ShapeKeeping::area && !hull_folds) {
            tally.worst_area =
                std::max(tally.worst_area, std::abs(polygon_area(loop) / body.rest_area - 1.0));
            tally.worst_hull_area =
                std::max(tally.worst_hull_area, std::abs(polygon_area(hull) / body.rest_area - 1.0));
        }
    }
}

enum class Keeping { as_written, all_perimeter, all_area };

Tally run_terrain(Keeping keeping)
{
    Scene scene = read_scene(std::string(MEKO_SAMPLES_DIR) + "/scenes/terrain.scene.json");
    for (SceneBody& body : scene.bodies) {
        if (keeping == Keeping::all_perimeter) body.def.shape_keeping = ShapeKeeping::perimeter;
        if (keeping == Keeping::all_area) body.def.shape_keeping = ShapeKeeping::area;
    }
    World world = load_world(scene);
    RenderGeometryBuilder builder;
    builder.add_world(world);
    Tally tally;
    for (int frame = 1; frame <= frames; ++frame) {
        world.update(frame_seconds);
        builder.update(world);
        check_frame(world, builder, frame * frame_seconds, tally);
    }
    std::printf("checked %d body frames: %d cross, %d with a folded hull (first crossing %.3f s, body %s); "
                "perimeter short by up to %.3g (mean %.3g); area off by up to %.3g (hull polygon %.3g)\n",
                tally.checked, tally.crossing_frames, tally.folded_frames, tally.first_crossing,
                tally.first_crossing_body.c_str(), tally.worst_perimeter,
                tally.perimeter_frames > 0 ? tally.perimeter_sum / tally.perimeter_frames : 0.0,
                tally.worst_area, tally.worst_hull_area);
    std::printf("folded hull frames per body:");
    for (const int count : tally.folded_per_body) std::printf(" %d", count);
    std::printf("\ncrossing frames (body@frame):");
    for (const auto& [body, frame] : tally.crossings) std::printf(" %zu@%d", body, frame);
    std::printf("\n");
    return tally;
}

TEST(Outline, TerrainSceneAsWrittenNeverCrossesItself)
{
    const Tally tally = run_terrain(Keeping::as_written);
    EXPECT_EQ(tally.crossing_frames, 0)
        << "first at " << tally.first_crossing << " s, body " << tally.first_crossing_body;
    EXPECT_EQ(tally.unstraight_folds, 0);
    // Where bends are lowered keeping holds only approximately (measured: the gear's drawn
    // perimeter short by up to 1.34%; the blob's area off by up to 4.81%, area keeping's own caps,
    // as before the outline was kept simple).
    EXPECT_LT(tally.worst_perimeter, 0.02);
    EXPECT_LT(tally.worst_area, 0.05);
}

TEST(Outline, TerrainSceneWithPerimeterKeepingNeverCrossesItself)
{
    const Tally tally = run_terrain(Keeping::all_perimeter);
    EXPECT_EQ(tally.crossing_frames, 0)
        << "first at " << tally.first_crossing << " s, body " << tally.first_crossing_body;
    EXPECT_EQ(tally.unstraight_folds, 0);
    EXPECT_LT(tally.worst_perimeter, 0.02);
}

TEST(Outline, TerrainSceneWithAreaKeepingNeverCrossesItself)
{
    const Tally tally = run_terrain(Keeping::all_area);
    EXPECT_EQ(tally.crossing_frames, 0)
        << "first at " << tally.first_crossing << " s, body " << tally.first_crossing_body;
    EXPECT_EQ(tally.unstraight_folds, 0);
    EXPECT_LT(tally.worst_area, 0.05);
}

// A hull loop over particles 0..n-1 whose springs' rest lengths are `stretch` times their chords
// now: perimeter keeping bends every one of them outward. Built once.
struct Compressed {
    std::vector<Vec2> points;
    BodyOutline outline;
    std::vector<Vec2> drawn;

    // `zero_rest`: the rest length of springs of zero length now.
    Compressed(std::vector<Vec2> hull, double stretch, ShapeKeeping keeping, double zero_rest = 0.0)
        : points(std::move(hull))
    {
        HullShape shape;
        std::vector<std::uint32_t> loop;
        for (std::size_t k = 0; k < points.size(); ++k) {
            loop.push_back(static_cast<std::uint32_t>(k));
            const double chord = length(points[(k + 1) % points.size()] - points[k]);
            shape.rest_lengths.push_back(chord > 0.0 ? stretch * chord : zero_rest);
        }
        shape.rest_area = polygon_area(points) * stretch * stretch;
        outline = BodyOutline(loop, shape, keeping);
        drawn.resize(outline.point_count());
        outline.build(points, drawn);
    }
};

// The two flanks of a narrow notch, compressed, bulge into it and would cross each other there.
TEST(Outline, CompressedFlanksOfANarrowNotchStayApart)
{
    const std::vector<Vec2> notch{{0, 0}, {1, 0}, {1, 1}, {0.55, 1}, {0.5, 0.1}, {0.45, 1}, {0, 1}};
    for (const ShapeKeeping keeping : {ShapeKeeping::perimeter, ShapeKeeping::area}) {
        const Compressed body(notch, 1.3, keeping);
        EXPECT_FALSE(crosses_itself(body.drawn, default_segments_per_spring, folded_springs(notch)));
        EXPECT_GT(body.outline.heights()[3], 0.0); // still bent, only lower
        EXPECT_GT(body.outline.heights()[4], 0.0);
    }
}

// A spring squashed to nothing is drawn as a point, not as a spike out and back along itself.
TEST(Outline, ACollapsedSpringIsAPoint)
{
    const std::vector<Vec2> hull{{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}};
    const Compressed body(hull, 1.2, ShapeKeeping::perimeter, 0.25);
    EXPECT_EQ(body.outline.heights()[1], 0.0);
    EXPECT_FALSE(crosses_itself(body.drawn, default_segments_per_spring, folded_springs(hull)));
}

// A folded hull (a bow tie: springs 0 and 2 cross) draws the crossing springs straight; the others
// keep their bends.
TEST(Outline, AFoldedHullDrawsTheCrossingSpringsStraight)
{
    const std::vector<Vec2> bow_tie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    const Compressed body(bow_tie, 1.2, ShapeKeeping::perimeter);
    EXPECT_EQ(body.outline.heights()[0], 0.0);
    EXPECT_EQ(body.outline.heights()[2], 0.0);
    EXPECT_GT(body.outline.heights()[1], 0.0);
    EXPECT_GT(body.outline.heights()[3], 0.0);
    EXPECT_FALSE(crosses_itself(body.drawn, default_segments_per_spring, folded_springs(bow_tie)));
}

} // namespace
} // namespace meko
