#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/squared_distance_2.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "meko/asset.hpp"
#include "meko/world.hpp"

// Contact events over the benchmarks' 120-body pile, against an independent frame-by-frame check
// with CGAL's exact kernel of which pairs touch (the rule documented in event.hpp), and the same
// events for 1, 2 and 3 workers.

namespace meko {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using ExactSegment = Kernel::Segment_2;

constexpr int bodies = 120;
constexpr double frame_dt = 1.0 / 60.0;
constexpr double release_share = 0.01; // event.hpp: contacts end beyond 1% of the smaller size

Asset sample(const std::string& name)
{
    return read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/" + name);
}

double extent(const Asset& asset)
{
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
    for (const Vec2 p : asset.positions) {
        lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
        lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
    return std::max(hi_x - lo_x, hi_y - lo_y);
}

// The pile of the benchmarks (bench/suites/bench_pile.cpp): stars and squares of 0.5 m, firm,
// poured from a grid of 8 columns into a box; every body reports contacts.
World pile(int workers)
{
    WorldDef def;
    def.dt = frame_dt;
    def.workers = workers;
    World world(def);
    const Vec2 box[] = {{-3.0, 14.0}, {-3.0, 0.0}, {3.0, 0.0}, {3.0, 14.0}};
    world.add_obstacle(box);
    const Asset assets[2] = {sample("star.greedy.meko"), sample("square.greedy.meko")};
    for (int k = 0; k < bodies; ++k) {
        const int column = k % 8, row = k / 8;
        const Asset& asset = assets[(column + row) % 2];
        BodyDef body;
        body.position = {0.7 * (column - 3.5) + 0.05 * (row % 3 - 1), 1.0 + 0.7 * row};
        body.rotation = 0.37 * k;
        body.scale = 0.5 / extent(asset);
        body.stiffness_scale = 8.0;
        body.contact_events = true;
        body.user_data = 1000u + static_cast<std::uint64_t>(k);
        world.add_body(asset, body);
    }
    return world;
}

// A pair as the check names it: body positions (or -1 - obstacle) in bodies() order.
using Pair = std::pair<int, int>;

std::vector<ExactSegment> hull_segments(const World& world, BodyId body)
{
    const auto loop = world.hull(body);
    std::vector<ExactSegment> out;
    for (std::size_t k = 0; k < loop.size(); ++k) {
        const Vec2 a = world.position(loop[k]);
        const Vec2 b = world.position(loop[(k + 1) % loop.size()]);
        out.emplace_back(Point(a.x, a.y), Point(b.x, b.y));
    }
    return out;
}

// Exact non-zero winding (or on the loop) of p against the closed loop of `edges`.
bool inside(const std::vector<ExactSegment>& edges, const Point& p)
{
    int winding = 0;
    for (const ExactSegment& e : edges) {
        if (e.has_on(p)) return true;
        const auto turn = CGAL::orientation(e.source(), e.target(), p);
        if (e.source().y() <= p.y() && e.target().y() > p.y() && turn == CGAL::LEFT_TURN) ++winding;
        if (e.target().y() <= p.y() && e.source().y() > p.y() && turn == CGAL::RIGHT_TURN) --winding;
    }
    return winding != 0;
}

// Whether two shapes (hull loops, or a hull and open segments) come within `reach`, exactly.
bool within(const std::vector<ExactSegment>& a, const std::vector<ExactSegment>& b, bool b_closed,
            double reach)
{
    const Kernel::FT limit = Kernel::FT(reach) * Kernel::FT(reach);
    for (const ExactSegment& s : a) {
        const auto box_s = s.bbox();
        for (const ExactSegment& t : b) {
            const auto box_t = t.bbox();
            if (box_s.xmin() > box_t.xmax() + 2 * reach || box_t.xmin() > box_s.xmax() + 2 * reach ||
                box_s.ymin() > box_t.ymax() + 2 * reach || box_t.ymin() > box_s.ymax() + 2 * reach)
                continue;
            if (CGAL::squared_distance(s, t) <= limit) return true;
        }
    }
    return inside(a, b.front().source()) || (b_closed && inside(b, a.front().source()));
}

double size_of(const Box& box)
{
    return std::max(box.max.x - box.min.x, box.max.y - box.min.y);
}

// Which pairs touch at the end of this frame, given which did at the end of the last.
std::set<Pair> touching_now(const World& world, const std::set<Pair>& before, double body_reach,
                            double obstacle_reach)
{
    std::set<Pair> now;
    const auto all = world.bodies();
    std::vector<std::vector<ExactSegment>> hulls;
    for (const Body& b : all) hulls.push_back(hull_segments(world, b.id));
    const auto& segments = world.obstacles().segments();
    std::vector<ExactSegment> floor;
    for (const Segment& s : segments) floor.emplace_back(Point(s.a.x, s.a.y), Point(s.b.x, s.b.y));
    for (int i = 0; i < static_cast<int>(all.size()); ++i) {
        const Box bi = world.bounding_box(all[i].id);
        for (int j = i + 1; j < static_cast<int>(all.size()); ++j) {
            const bool was = before.count({i, j}) != 0;
            if (world.is_asleep(all[i].id) && world.is_asleep(all[j].id)) {
                if (was) now.insert({i, j});
                continue;
            }
            const Box bj = world.bounding_box(all[j].id);
            const double reach =
                was ? std::max(body_reach, release_share * std::min(size_of(bi), size_of(bj))) : body_reach;
            if (bi.min.x > bj.max.x + reach || bj.min.x > bi.max.x + reach || bi.min.y > bj.max.y + reach ||
                bj.min.y > bi.max.y + reach)
                continue;
            if (within(hulls[i], hulls[j], true, reach)) now.insert({i, j});
        }
        const bool was = before.count({i, -1}) != 0;
        if (world.is_asleep(all[i].id)) {
            if (was) now.insert({i, -1});
            continue;
        }
        const double reach = was ? std::max(obstacle_reach, release_share * size_of(bi)) : obstacle_reach;
        if (within(hulls[i], floor, false, reach)) now.insert({i, -1});
    }
    return now;
}

Pair pair_of(const World& world, const ContactEvent& e)
{
    const int a = static_cast<int>(world.body_index(e.body));
    return {a, e.other == BodyId{} ? -1 : static_cast<int>(world.body_index(e.other))};
}

TEST(EventsPile, BeginsAndEndsMatchAnExactCheckOfWhichPairsTouch)
{
    World world = pile(1);
    const double body_reach = std::max(world.def().contact.resting_distance, 1e-6);
    const double obstacle_reach = world.def().contact.resting_distance;
    std::set<Pair> expected, reported;
    int begins = 0, ends = 0, mismatched_frames = 0;
    for (int frame = 0; frame < 150; ++frame) {
        world.step();
        for (const ContactEvent& e : world.contact_ends()) {
            ASSERT_EQ(reported.erase(pair_of(world, e)), 1u) << "frame " << frame;
            ++ends;
        }
        for (const ContactEvent& e : world.contact_begins()) {
            ASSERT_TRUE(reported.insert(pair_of(world, e)).second) << "frame " << frame;
            EXPECT_EQ(e.user_data, 1000u + world.body_index(e.body));
            ++begins;
        }
        expected = touching_now(world, expected, body_reach, obstacle_reach);
        if (expected == reported) continue;
        ++mismatched_frames;
        std::string difference;
        for (const Pair& p : expected)
            if (reported.count(p) == 0)
                difference += " missing (" + std::to_string(p.first) + "," + std::to_string(p.second) + ")";
        for (const Pair& p : reported)
            if (expected.count(p) == 0)
                difference += " extra (" + std::to_string(p.first) + "," + std::to_string(p.second) + ")";
        ADD_FAILURE() << "frame " << frame << ":" << difference;
    }
    EXPECT_EQ(mismatched_frames, 0);
    EXPECT_GT(begins, 200); // the pile lands and settles: many contacts begin
    EXPECT_GT(ends, 10);
    EXPECT_GT(reported.size(), 150u);
}

// An event as worlds of different worker counts can compare it (ids without their world's number).
using EventKey = std::tuple<int, std::uint32_t, std::uint32_t, std::uint32_t, double, double, double>;

std::vector<EventKey> events_of(int workers)
{
    World world = pile(workers);
    std::vector<EventKey> out;
    for (int frame = 0; frame < 90; ++frame) {
        world.step();
        for (const ContactEvent& e : world.contact_begins())
            out.emplace_back(frame, e.body.slot, e.other.slot, e.obstacle.generation, e.point.x, e.point.y,
                             e.approach_speed);
        for (const ContactEvent& e : world.contact_ends())
            out.emplace_back(-frame, e.body.slot, e.other.slot, e.obstacle.generation, 0.0, 0.0, 0.0);
    }
    return out;
}

TEST(EventsPile, TheSameEventsForOneTwoAndThreeWorkers)
{
    const std::vector<EventKey> one = events_of(1);
    EXPECT_GT(one.size(), 100u);
    EXPECT_TRUE(events_of(2) == one);
    EXPECT_TRUE(events_of(3) == one);
}

} // namespace
} // namespace meko
