// Rays: the segment from -> to, walked in pieces (half a cell of the bodies' index, then a cell of
// the obstacles' grid), each piece's box asking its grid for what is near; the first hit stops the
// walk once the pieces left start past it, and edges beyond it are not looked at. Which hull edges
// and obstacle segments the ray touches is exact (segments_touch), and so is their order along the
// ray (touch_order); the fractions handed back are computed in double.

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "contact/orientation_filter.hpp"
#include "query/hull_tests.hpp"
#include "query/query_state.hpp"
#include "query/world_queries.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

// One edge or segment the ray touches. The tie rule for touches at one point: bodies before
// obstacles, then the lower body position, then the lower hull edge; obstacles by segment index.
struct Touch {
    SegmentTouch place;
    bool obstacle = false;
    std::uint32_t owner = 0; // the body's position in bodies(), or the segment's index
    std::uint32_t edge = 0;  // the hull edge (bodies)
};

// The order along the ray (exact where touch_order is), then the tie rule.
struct Before {
    Vec2 from, to;
    bool operator()(const Touch& x, const Touch& y) const
    {
        const int order = touch_order(x.place, y.place, from, to);
        if (order != 0) return order < 0;
        return std::tie(x.obstacle, x.owner, x.edge) < std::tie(y.obstacle, y.owner, y.edge);
    }
};

constexpr double max_pieces = 65536.0;

// How far (m) each piece's box reaches past the ray: far more than the rounding of its corners.
double piece_pad(Vec2 from, Vec2 to, double step)
{
    const double magnitude = std::max({std::abs(from.x), std::abs(from.y), std::abs(to.x), std::abs(to.y)});
    return 1e-6 * step + 1e-12 * magnitude;
}

// The box of the ray's part up to `fraction` (at most all of it), grown by `pad`.
Box ray_box(Vec2 from, Vec2 to, double fraction, double pad)
{
    const Vec2 end = fraction >= 1.0 ? to : from + (to - from) * fraction;
    return {{std::min(from.x, end.x) - pad, std::min(from.y, end.y) - pad},
            {std::max(from.x, end.x) + pad, std::max(from.y, end.y) + pad}};
}

// The part [t0, t1] of the ray inside `bounds` grown by `pad`; false when it misses them.
bool clip(Vec2 from, Vec2 d, const Box& bounds, double pad, double& t0, double& t1)
{
    t0 = 0.0;
    t1 = 1.0;
    const double start[2] = {from.x, from.y}, dir[2] = {d.x, d.y};
    const double lo[2] = {bounds.min.x - pad, bounds.min.y - pad},
                 hi[2] = {bounds.max.x + pad, bounds.max.y + pad};
    for (int axis = 0; axis < 2; ++axis) {
        if (dir[axis] == 0.0) {
            if (start[axis] < lo[axis] || start[axis] > hi[axis]) return false;
            continue;
        }
        double ta = (lo[axis] - start[axis]) / dir[axis], tb = (hi[axis] - start[axis]) / dir[axis];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    return t0 <= t1;
}

// Calls piece(lo, hi, start) for consecutive pieces of the ray about `step` long along its major
// axis, inside `bounds`, in order from `from`; `start` is a fraction that no point of this piece or
// a later one precedes. Stops when piece returns false.
template <class Piece>
void walk_ray(Vec2 from, Vec2 to, const Box& bounds, double step, Piece&& piece)
{
    const Vec2 d = to - from;
    const double pad = piece_pad(from, to, step);
    double t0 = 0.0, t1 = 1.0;
    if (!clip(from, d, bounds, pad, t0, t1)) return;
    const double major = std::max(std::abs(d.x), std::abs(d.y));
    // A piece per cell, but never so many that a degenerate grid (every body at one point) stalls.
    const double dt = std::max(major > step ? step / major : 1.0, (t1 - t0) / max_pieces);
    const double slack = major > 0.0 ? 2.0 * pad / major : 0.0;
    const auto pieces = static_cast<std::size_t>(std::ceil((t1 - t0) / dt));
    for (std::size_t j = 0; j < std::max<std::size_t>(pieces, 1); ++j) {
        const double ta = t0 + static_cast<double>(j) * dt;
        const double tb = j + 1 >= pieces ? t1 : std::min(t1, ta + dt);
        const Vec2 a = from + d * ta, b = from + d * tb;
        const Vec2 lo{std::min(a.x, b.x) - pad, std::min(a.y, b.y) - pad};
        const Vec2 hi{std::max(a.x, b.x) + pad, std::max(a.y, b.y) + pad};
        if (!piece(lo, hi, ta - slack)) return;
    }
}

// Calls each(touch) for every hull edge of `body` the ray touches.
template <class Each>
void touch_body(const WorldState& world, std::uint32_t body, Vec2 from, Vec2 to, const Box& reach,
                Each&& each)
{
    const auto hull = world.hull(body);
    for (std::uint32_t k = 0; k < hull.size(); ++k) {
        const Vec2 a = world.position(hull[k]);
        const Vec2 b = world.position(hull[k + 1 < hull.size() ? k + 1 : 0]);
        if (std::max(a.x, b.x) < reach.min.x || std::min(a.x, b.x) > reach.max.x ||
            std::max(a.y, b.y) < reach.min.y || std::min(a.y, b.y) > reach.max.y ||
            !predicates::segments_touch(from, to, a, b))
            continue;
        each(Touch{first_touch(from, to, a, b), false, body, k});
    }
}

// The obstacle entry (id, filter, user data) of segment k.
const ObstacleEntry& segment_entry(const WorldState& world, const BodyIndex& index, std::uint32_t k)
{
    return world.mObstacleEntries.entries[index.obstacle_entry(world.mObstacles.segment_polylines()[k])];
}

// Calls each(touch) for segment k when the filter sees it and the ray touches it.
template <class Each>
void touch_segment(const WorldState& world, const BodyIndex& index, std::uint32_t k, Vec2 from, Vec2 to,
                   const QueryFilter& filter, Each&& each)
{
    const Segment& s = world.mObstacles.segments()[k];
    if (!obstacle_seen(segment_entry(world, index, k), filter) ||
        !predicates::segments_touch(from, to, s.a, s.b))
        return;
    each(Touch{first_touch(from, to, s.a, s.b), true, k, 0});
}

bool body_may_touch(const WorldState& world, const BodyIndex& index, std::uint32_t body, Vec2 from, Vec2 to,
                    const QueryFilter& filter)
{
    return body_seen(world.mBodies[body], filter) && segment_touches_box(from, to, index.boxes()[body]);
}

RayHit ray_hit(const WorldState& world, const BodyIndex& index, Vec2 from, Vec2 to, const Touch& t)
{
    RayHit hit;
    const double f = t.place.fraction;
    hit.fraction = f;
    hit.point = t.place.at_point ? t.place.point : from + (to - from) * f;
    hit.normal = t.place.normal;
    if (t.obstacle) {
        const ObstacleEntry& entry = segment_entry(world, index, t.owner);
        hit.obstacle = entry.id;
        hit.segment = t.owner;
        hit.user_data = entry.user_data;
    } else {
        const Body& b = world.mBodies[t.owner];
        hit.body = b.id;
        hit.hull_edge = t.edge;
        hit.user_data = b.user_data;
    }
    return hit;
}

bool finite(Vec2 p)
{
    return std::isfinite(p.x) && std::isfinite(p.y);
}

// The first hull edge along the ray: bodies met in the pieces, each tested once while it is among
// the last few tested.
std::optional<Touch> first_body_touch(const WorldState& world, const BodyIndex& index, Vec2 from, Vec2 to,
                                      const QueryFilter& filter)
{
    std::optional<Touch> best;
    std::array<std::uint32_t, 16> recent;
    recent.fill(0xffffffffu);
    std::size_t next = 0;
    // The part of the ray a touch can still be on to come first (a box grown past rounding).
    const double pad = piece_pad(from, to, index.cell_size());
    Box reach = ray_box(from, to, 1.0, pad);
    const auto offer = [&, before = Before{from, to}](const Touch& t) {
        if (best && !before(t, *best)) return;
        best = t;
        reach = ray_box(from, to, t.place.fraction + t.place.error + 1e-9, pad);
    };
    if (index.empty()) return best;
    walk_ray(from, to, index.bounds(), 0.5 * index.cell_size(), [&](Vec2 lo, Vec2 hi, double start) {
        if (best && start > best->place.fraction) return false;
        index.visit_box(lo, hi, [&](std::uint32_t body) {
            if (std::find(recent.begin(), recent.end(), body) != recent.end()) return true;
            recent[next++ % recent.size()] = body;
            const Box& box = index.boxes()[body];
            if (box.min.x > reach.max.x || box.max.x < reach.min.x || box.min.y > reach.max.y ||
                box.max.y < reach.min.y || !body_may_touch(world, index, body, from, to, filter))
                return true;
            touch_body(world, body, from, to, reach, offer);
            return true;
        });
        return true;
    });
    return best;
}

// The first solid obstacle segment along the ray, when it is not past `limit`.
std::optional<Touch> first_obstacle_touch(const WorldState& world, const BodyIndex& index, Vec2 from, Vec2 to,
                                          const QueryFilter& filter, const std::optional<Touch>& limit)
{
    std::optional<Touch> best = limit;
    const auto offer = [&best, before = Before{from, to}](const Touch& t) {
        if (!best || before(t, *best)) best = t;
    };
    if (!filter.obstacles || index.no_obstacles()) return best;
    const Obstacles& obstacles = world.mObstacles;
    walk_ray(from, to, index.obstacle_bounds(), obstacles.grid_cell_size(),
             [&](Vec2 lo, Vec2 hi, double start) {
                 if (best && start > best->place.fraction) return false;
                 obstacles.visit_near(lo, hi, [&](std::uint32_t k) {
                     touch_segment(world, index, k, from, to, filter, offer);
                     return true;
                 });
                 return true;
             });
    // Kinematic segments are in no grid: each is tested (a level has few).
    obstacles.visit_moving([&](std::uint32_t k) { touch_segment(world, index, k, from, to, filter, offer); });
    return best;
}

} // namespace

std::optional<RayHit> first_ray_hit(const WorldState& world, Vec2 from, Vec2 to, const QueryFilter& filter)
{
    if (!finite(from) || !finite(to)) return std::nullopt;
    const BodyIndex& index = current_index(world);
    const std::optional<Touch> body = first_body_touch(world, index, from, to, filter);
    const std::optional<Touch> first = first_obstacle_touch(world, index, from, to, filter, body);
    if (!first) return std::nullopt;
    return ray_hit(world, index, from, to, *first);
}

std::size_t all_ray_hits(const WorldState& world, Vec2 from, Vec2 to, std::vector<RayHit>& out,
                         const QueryFilter& filter)
{
    out.clear();
    if (!finite(from) || !finite(to)) return 0;
    const BodyIndex& index = current_index(world);
    std::vector<std::uint32_t> bodies, segments;
    if (!index.empty()) {
        walk_ray(from, to, index.bounds(), index.cell_size(), [&](Vec2 lo, Vec2 hi, double) {
            index.visit_box(lo, hi, [&](std::uint32_t body) { return bodies.push_back(body), true; });
            return true;
        });
    }
    if (filter.obstacles && !index.no_obstacles()) {
        const Obstacles& obstacles = world.mObstacles;
        walk_ray(
            from, to, index.obstacle_bounds(), obstacles.grid_cell_size(), [&](Vec2 lo, Vec2 hi, double) {
                obstacles.visit_near(lo, hi, [&](std::uint32_t k) { return segments.push_back(k), true; });
                return true;
            });
        obstacles.visit_moving([&](std::uint32_t k) { segments.push_back(k); });
    }
    for (auto* list : {&bodies, &segments}) {
        std::sort(list->begin(), list->end());
        list->erase(std::unique(list->begin(), list->end()), list->end());
    }
    std::vector<Touch> touches;
    const auto keep = [&touches](const Touch& t) { touches.push_back(t); };
    for (const std::uint32_t body : bodies)
        if (body_may_touch(world, index, body, from, to, filter))
            touch_body(world, body, from, to, ray_box(from, to, 1.0, 0.0), keep);
    for (const std::uint32_t k : segments) touch_segment(world, index, k, from, to, filter, keep);
    // By fraction, then exactly where touch_order is: insertion moves each touch past its
    // neighbours at (nearly) the same place only.
    std::sort(touches.begin(), touches.end(),
              [](const Touch& x, const Touch& y) { return x.place.fraction < y.place.fraction; });
    const Before before{from, to};
    for (std::size_t k = 1; k < touches.size(); ++k)
        for (std::size_t j = k; j > 0 && before(touches[j], touches[j - 1]); --j)
            std::swap(touches[j], touches[j - 1]);
    for (const Touch& t : touches) out.push_back(ray_hit(world, index, from, to, t));
    return out.size();
}

} // namespace meko
