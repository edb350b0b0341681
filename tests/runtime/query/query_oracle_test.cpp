// The queries against brute force in CGAL's exact kernel, on the pile of the benchmarks (bench/suites/
// bench_pile.cpp: 120 stars and squares of 0.5 m poured into a box 6 m wide), stepped until the
// bodies are falling onto each other, and again once they lie deformed in a heap: 10^5 random point,
// box and ray queries, a third of them placed exactly on hull corners, along hull edges and through
// the box's corners, where the tie rules decide. The oracle shares no code with the runtime's
// queries: winding numbers by a vertical crossing rule (the runtime's is horizontal), CGAL's
// segment-rectangle and segment-segment intersections, fractions as exact rationals.

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "meko/asset.hpp"
#include "meko/world.hpp"

namespace meko::test {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using P = K::Point_2;
using S = K::Segment_2;
using FT = K::FT;

constexpr int pile_bodies = 120;
constexpr double body_size = 0.5;
constexpr double box_half_width = 3.0;

Asset sample_asset(const char* name)
{
    return read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/" + name + ".greedy.meko");
}

double extent_of(const Asset& asset)
{
    Vec2 lo = asset.positions[0], hi = lo;
    for (const Vec2 p : asset.positions) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    return std::max(hi.x - lo.x, hi.y - lo.y);
}

// bench_pile.cpp's pile_layout(120): 8 columns 0.7 m apart, star and square alternating, each turned.
World pile_world()
{
    WorldDef def = default_world_def();
    def.gravity = {0.0, -9.81};
    def.dt = 1.0 / 60.0;
    def.substeps = auto_substeps;
    def.contact.bodies = true;
    def.contact.self = false;
    World world(def);
    const double top = 1.0 + 0.7 * (pile_bodies / 8) + 2.0;
    const Vec2 box[] = {
        {-box_half_width, top}, {-box_half_width, 0.0}, {box_half_width, 0.0}, {box_half_width, top}};
    world.add_obstacle(box);
    const Asset assets[2] = {sample_asset("star"), sample_asset("square")};
    for (int k = 0; k < pile_bodies; ++k) {
        const int column = k % 8, row = k / 8;
        const Asset& asset = assets[(column + row) % 2];
        BodyDef body;
        body.position = {0.7 * (column - 3.5) + 0.05 * (row % 3 - 1), 1.0 + 0.7 * row};
        body.rotation = 0.37 * k;
        body.stiffness_scale = 8.0;
        body.scale = body_size / extent_of(asset);
        world.add_body(asset, body);
    }
    return world;
}

// The world frozen in exact points, and the brute-force answers.
struct Oracle {
    const World& world;
    std::vector<P> at; // per particle
    std::vector<Box> boxes;

    explicit Oracle(const World& w) : world(w)
    {
        for (std::uint32_t p = 0; p < w.particle_count(); ++p)
            at.emplace_back(w.position(p).x, w.position(p).y);
        for (const Body& b : w.bodies()) {
            const auto hull = w.hull(b.id);
            Box box{w.position(hull[0]), w.position(hull[0])};
            for (const std::uint32_t i : hull) {
                const Vec2 v = w.position(i);
                box.min = {std::min(box.min.x, v.x), std::min(box.min.y, v.y)};
                box.max = {std::max(box.max.x, v.x), std::max(box.max.y, v.y)};
            }
            boxes.push_back(box);
        }
    }

    std::pair<P, P> edge(std::size_t body, std::size_t k) const
    {
        const auto hull = world.hull(world.bodies()[body].id);
        return {at[hull[k]], at[hull[(k + 1) % hull.size()]]};
    }

    // Whether hull edge k's box misses the closed box (compared in doubles, so exactly): then the
    // edge shares no point with anything in the box, and CGAL need not be asked.
    bool edge_misses(std::size_t body, std::size_t k, const Box& box) const
    {
        const auto hull = world.hull(world.bodies()[body].id);
        const Vec2 a = world.position(hull[k]), b = world.position(hull[(k + 1) % hull.size()]);
        return std::max(a.x, b.x) < box.min.x || std::min(a.x, b.x) > box.max.x ||
               std::max(a.y, b.y) < box.min.y || std::min(a.y, b.y) > box.max.y;
    }

    // Nonzero winding by crossings of the vertical ray up from q, or q on an edge.
    bool contains(std::size_t body, const P& q) const
    {
        int winding = 0;
        const std::size_t n = world.hull(world.bodies()[body].id).size();
        const Vec2 qd{CGAL::to_double(q.x()), CGAL::to_double(q.y())}; // q is made of doubles
        for (std::size_t k = 0; k < n; ++k) {
            const auto [a, b] = edge(body, k);
            if (!edge_misses(body, k, {qd, qd}) && (a == b ? q == a : S(a, b).has_on(q))) return true;
            if (a.x() <= q.x()) {
                if (b.x() > q.x() && CGAL::orientation(a, b, q) == CGAL::RIGHT_TURN) ++winding;
            } else if (b.x() <= q.x() && CGAL::orientation(a, b, q) == CGAL::LEFT_TURN) {
                --winding;
            }
        }
        return winding != 0;
    }

    std::uint32_t first_triangle(std::size_t body, const P& q) const
    {
        const auto triangles = world.triangles(world.bodies()[body].id);
        for (std::uint32_t t = 0; t < triangles.size(); ++t) {
            const P& a = at[triangles[t].a];
            const P& b = at[triangles[t].b];
            const P& c = at[triangles[t].c];
            if (CGAL::collinear(a, b, c)) {
                const auto on = [&q](const P& u, const P& v) { return u == v ? q == u : S(u, v).has_on(q); };
                if (on(a, b) || on(b, c) || on(c, a)) return t;
            } else if (K::Triangle_2(a, b, c).bounded_side(q) != CGAL::ON_UNBOUNDED_SIDE) {
                return t;
            }
        }
        return PointHit::no_triangle;
    }

    bool touches_box(std::size_t body, const Box& box) const
    {
        const K::Iso_rectangle_2 rect(P(box.min.x, box.min.y), P(box.max.x, box.max.y));
        const std::size_t n = world.hull(world.bodies()[body].id).size();
        for (std::size_t k = 0; k < n; ++k) {
            if (edge_misses(body, k, box)) continue;
            const auto [a, b] = edge(body, k);
            if (a == b ? !rect.has_on_unbounded_side(a) : CGAL::do_intersect(S(a, b), rect)) return true;
        }
        return contains(body, P(box.min.x, box.min.y));
    }

    // A touch of the ray: its exact fraction, then the tie rule's keys.
    struct Touch {
        FT fraction;
        bool obstacle = false;
        std::uint32_t owner = 0, edge = 0;
    };

    // Where along from -> to the segment [a, b] is first touched, if it is.
    static std::optional<FT> touch(const P& from, const P& to, const P& a, const P& b)
    {
        const K::Vector_2 d = to - from;
        const auto place = [&](const P& x) { return ((x - from) * d) / (d * d); };
        const S ray(from, to);
        if (a == b) return ray.has_on(a) ? std::optional<FT>(place(a)) : std::nullopt;
        const auto crossing = CGAL::intersection(ray, S(a, b));
        if (!crossing) return std::nullopt;
        if (const P* x = boost::get<P>(&*crossing)) return place(*x); // CGAL 5.5: boost::variant
        const S& overlap = boost::get<S>(*crossing);
        return std::min(place(overlap.source()), place(overlap.target()));
    }

    std::vector<Touch> ray(Vec2 from, Vec2 to) const
    {
        const P pf(from.x, from.y), pt(to.x, to.y);
        const Box reach{{std::min(from.x, to.x), std::min(from.y, to.y)},
                        {std::max(from.x, to.x), std::max(from.y, to.y)}};
        std::vector<Touch> touches;
        for (std::size_t body = 0; body < boxes.size(); ++body) {
            const Box& b = boxes[body];
            if (b.min.x > reach.max.x || b.max.x < reach.min.x || b.min.y > reach.max.y ||
                b.max.y < reach.min.y)
                continue;
            const std::size_t n = world.hull(world.bodies()[body].id).size();
            for (std::size_t k = 0; k < n; ++k) {
                if (edge_misses(body, k, reach)) continue;
                const auto [a, c] = edge(body, k);
                if (const auto t = touch(pf, pt, a, c))
                    touches.push_back(
                        {*t, false, static_cast<std::uint32_t>(body), static_cast<std::uint32_t>(k)});
            }
        }
        const auto segments = world.obstacles().segments();
        for (std::uint32_t k = 0; k < segments.size(); ++k) {
            if (const auto t =
                    touch(pf, pt, P(segments[k].a.x, segments[k].a.y), P(segments[k].b.x, segments[k].b.y)))
                touches.push_back({*t, true, k, 0});
        }
        std::sort(touches.begin(), touches.end(), [](const Touch& x, const Touch& y) {
            return std::tie(x.fraction, x.obstacle, x.owner, x.edge) <
                   std::tie(y.fraction, y.obstacle, y.owner, y.edge);
        });
        return touches;
    }
};

bool same_touch(const World& world, const RayHit& hit, const Oracle::Touch& t)
{
    if (std::abs(hit.fraction - CGAL::to_double(t.fraction)) > 1e-9) return false;
    if (t.obstacle) return hit.segment == t.owner && hit.body == BodyId{};
    return hit.obstacle == ObstacleId{} && hit.body == world.bodies()[t.owner].id && hit.hull_edge == t.edge;
}

// Random queries over the heap's region, a third of them exactly on corners and edges.
struct Queries {
    const World& world;
    std::mt19937_64 random;
    Box region;

    Queries(const World& w, std::uint64_t seed) : world(w), random(seed)
    {
        double top = 0.0;
        for (std::uint32_t p = 0; p < w.particle_count(); ++p) top = std::max(top, w.position(p).y);
        region = {{-box_half_width - 0.3, -0.3}, {box_half_width + 0.3, top + 0.3}};
    }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); }
    std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(random); }
    bool exact() { return pick(3) == 0; }
    Vec2 anywhere() { return {uniform(region.min.x, region.max.x), uniform(region.min.y, region.max.y)}; }
    // A hull corner of a random body, and the next one along its hull.
    std::pair<Vec2, Vec2> corner_and_next()
    {
        const Body& b = world.bodies()[pick(world.bodies().size())];
        const auto hull = world.hull(b.id);
        const std::size_t k = pick(hull.size());
        return {world.position(hull[k]), world.position(hull[(k + 1) % hull.size()])};
    }
    Vec2 corner() { return corner_and_next().first; }
    Vec2 box_corner()
    {
        const auto segments = world.obstacles().segments();
        return segments[pick(segments.size())].a;
    }

    Vec2 point() { return exact() ? corner() : anywhere(); }

    Box box()
    {
        const Vec2 size{uniform(0.0, body_size), uniform(0.0, body_size)};
        Vec2 lo = anywhere() - 0.5 * size;
        if (exact()) {
            const Vec2 c = corner();
            switch (pick(5)) {
            case 0: lo = c; break;        // its lower-left corner on a hull corner
            case 1: lo = c - size; break; // its upper-right one (up to rounding)
            case 2: return {c, c};        // the corner alone
            case 3: lo.x = c.x; break;    // its left side through the corner
            default: return {{c.x, c.y - size.y}, {c.x + size.x, c.y}}; // its upper-left corner on it
            }
        }
        return {lo, lo + size};
    }

    std::pair<Vec2, Vec2> ray()
    {
        const Vec2 from = anywhere();
        const double angle = uniform(0.0, 6.283185307179586), reach = uniform(0.0, 4.0 * body_size);
        Vec2 to = from + Vec2{std::cos(angle), std::sin(angle)} * reach;
        if (!exact()) return {from, to};
        const auto [c, next] = corner_and_next();
        switch (pick(6)) {
        case 0: return {c, to};       // from a corner
        case 1: return {from, c};     // to a corner
        case 2: return {c, next};     // along a hull edge
        case 3: return {c, corner()}; // corner to corner
        case 4: return {from, box_corner()};
        default: return {from, c + (c - from)}; // through a corner (up to rounding), on past it
        }
    }
};

struct Mismatches {
    long count = 0;
    std::string first;
    void add(const std::string& what)
    {
        if (count++ < 5) first += what + "\n";
    }
};

std::string text(Vec2 p)
{
    std::ostringstream out;
    out.precision(17);
    out << "(" << p.x << ", " << p.y << ")";
    return out.str();
}

void check_points(const World& world, const Oracle& oracle, Queries& queries, int count, Mismatches& bad)
{
    std::vector<PointHit> out(8);
    for (int q = 0; q < count; ++q) {
        const Vec2 p = queries.point();
        const P exact(p.x, p.y);
        std::vector<std::size_t> expected;
        for (std::size_t b = 0; b < oracle.boxes.size(); ++b) {
            const Box& box = oracle.boxes[b];
            if (p.x >= box.min.x && p.x <= box.max.x && p.y >= box.min.y && p.y <= box.max.y &&
                oracle.contains(b, exact))
                expected.push_back(b);
        }
        const std::size_t n = world.query_point(p, out);
        bool same = n == expected.size();
        for (std::size_t k = 0; same && k < n && k < out.size(); ++k) {
            const std::size_t b = expected[k];
            same = out[k].body == world.bodies()[b].id && out[k].triangle == oracle.first_triangle(b, exact);
        }
        if (!same)
            bad.add("point " + text(p) + ": " + std::to_string(n) + " hits, oracle " +
                    std::to_string(expected.size()));
    }
}

void check_boxes(const World& world, const Oracle& oracle, Queries& queries, int count, Mismatches& bad)
{
    std::vector<BodyHit> out(16);
    for (int q = 0; q < count; ++q) {
        const Box box = queries.box();
        std::vector<std::size_t> expected;
        for (std::size_t b = 0; b < oracle.boxes.size(); ++b) {
            const Box& hull_box = oracle.boxes[b];
            if (hull_box.min.x <= box.max.x && box.min.x <= hull_box.max.x && hull_box.min.y <= box.max.y &&
                box.min.y <= hull_box.max.y && oracle.touches_box(b, box))
                expected.push_back(b);
        }
        const std::size_t n = world.query_box(box, out);
        bool same = n == expected.size();
        for (std::size_t k = 0; same && k < n && k < out.size(); ++k)
            same = out[k].body == world.bodies()[expected[k]].id;
        if (!same)
            bad.add("box " + text(box.min) + " " + text(box.max) + ": " + std::to_string(n) +
                    " hits, oracle " + std::to_string(expected.size()));
    }
}

void check_rays(const World& world, const Oracle& oracle, Queries& queries, int count, Mismatches& bad)
{
    std::vector<RayHit> all;
    for (int q = 0; q < count; ++q) {
        const auto [from, to] = queries.ray();
        if (from == to) continue;
        const std::vector<Oracle::Touch> expected = oracle.ray(from, to);
        const std::optional<RayHit> first = world.ray_cast(from, to);
        world.ray_cast_all(from, to, all);
        bool same = first.has_value() == !expected.empty() && all.size() == expected.size();
        if (same && first) same = same_touch(world, *first, expected[0]);
        std::size_t k = 0;
        while (same && k < all.size() && same_touch(world, all[k], expected[k])) ++k;
        same = same && k == all.size();
        if (!same) {
            std::string where;
            if (k < all.size() && k < expected.size()) {
                std::ostringstream out;
                out.precision(17);
                out << " at " << k << ": fraction " << all[k].fraction << " body "
                    << (all[k].body == BodyId{} ? -1 : static_cast<long>(world.body_index(all[k].body)))
                    << " edge " << all[k].hull_edge << " segment " << all[k].segment << ", oracle "
                    << CGAL::to_double(expected[k].fraction) << " owner " << expected[k].owner << " edge "
                    << expected[k].edge << " obstacle " << expected[k].obstacle;
                where = out.str();
            }
            bad.add("ray " + text(from) + " -> " + text(to) + ": " + std::to_string(all.size()) +
                    " hits, oracle " + std::to_string(expected.size()) + where);
        }
    }
}

// The nearest particle by a plain scan (distances as the runtime computes them: a defined double).
void check_nearest(const World& world, Queries& queries, int count, Mismatches& bad)
{
    for (int q = 0; q < count; ++q) {
        const Vec2 p = queries.point();
        const double reach = queries.uniform(0.0, body_size);
        std::optional<std::uint32_t> expected;
        double best = reach;
        for (std::uint32_t i = 0; i < world.particle_count(); ++i) {
            const double d = length(world.position(i) - p);
            if (d < best || (d == best && !expected)) {
                best = d;
                expected = i;
            }
        }
        const std::optional<ParticleHit> hit = world.closest_particle(p, reach);
        const bool same = hit.has_value() == expected.has_value() &&
                          (!hit || world.body(hit->body).first_particle + hit->particle == *expected);
        if (!same) bad.add("nearest to " + text(p));
    }
}

TEST(QueryOracle, PileQueriesAgreeWithExactBruteForce)
{
    World world = pile_world();
    Mismatches points, boxes, rays, nearest;
    long bodies_touching = 0;
    // Falling onto each other, then lying in a heap.
    for (const double seconds : {1.5, 3.5}) {
        while (world.time() < seconds) world.step();
        bodies_touching += world.last_body_contacts();
        const Oracle oracle(world);
        Queries queries(world, static_cast<std::uint64_t>(seconds * 1000));
        check_points(world, oracle, queries, 17500, points);
        check_boxes(world, oracle, queries, 15000, boxes);
        check_rays(world, oracle, queries, 17500, rays);
        check_nearest(world, queries, 2000, nearest);
    }
    EXPECT_GT(bodies_touching, 0) << "the bodies touch";
    EXPECT_EQ(points.count, 0) << points.first;
    EXPECT_EQ(boxes.count, 0) << boxes.first;
    EXPECT_EQ(rays.count, 0) << rays.first;
    EXPECT_EQ(nearest.count, 0) << nearest.first;
}

} // namespace
} // namespace meko::test
