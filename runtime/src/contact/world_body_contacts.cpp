#include <algorithm>
#include <bit>
#include <cmath>

#include "contact/edge_contact.hpp"
#include "meko/internal/collision.hpp"
#include "world/particle_bounds.hpp"
#include "world/task_pool.hpp"
#include "world/world_state.hpp"

// Body contact: hull particles of one body against the hull edges of another (and of itself with
// self-contact), and obstacle corners against hull edges. Each step, after the obstacle contacts:
//   1. swept boxes of every body's hull; sweep and prune on x finds the pairs whose boxes overlap;
//   2. per pair, each hull particle is tested against the other body's edges continuously (the
//      particle and the edge both move linearly over the step); a particle that entered no edge but
//      ends inside the other hull (resting contact, spawned overlaps) takes the nearest edge;
//   3. positions are projected out of the edges (Gauss-Seidel, shared by inverse mass and the
//      barycentric weight along the edge, so linear momentum is untouched); a particle whose move
//      would touch an obstacle stays put, so the no-tunneling guarantee holds;
//   4. sequential impulses with accumulated clamping remove approaching normal speed (restitution
//      above the threshold) and apply Coulomb friction; every impulse acts on the particle and the
//      edge's two particles with zero sum, so linear momentum is conserved.

namespace meko {
namespace {

constexpr std::size_t body_grain = 16; // bodies per chunk of the box pass
constexpr int position_iterations = 4;
constexpr int velocity_iterations = 6;
constexpr double contact_skin = 1e-6;   // separation a projected particle is left at (m)
constexpr double tie_distance2 = 1e-24; // squared distances this close count as equal (m^2)
// Most a contact's projection moves one particle, in multiples of the correction itself: free
// particles never need more than about 1.2 (equal masses, the point anywhere on the edge).
constexpr double lever_limit = 2.0;

bool boxes_overlap(const Box& a, const Box& b)
{
    return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

Box path_box(Vec2 p0, Vec2 p1)
{
    return {{std::min(p0.x, p1.x), std::min(p0.y, p1.y)}, {std::max(p0.x, p1.x), std::max(p0.y, p1.y)}};
}

// The edge a contact found: earliest entry, else nearest edge of a hull the point ends inside.
struct EdgeChoice {
    std::uint32_t edge = 0; // index into the hull loop
    bool entered = false;   // found by the continuous test
    double tau = 2.0;       // entry time of the edge chosen so far
    double distance2 = 0.0; // squared distance to the nearest edge at the end of the step
    bool inside = false;    // crossing-number parity of the end point against the hull
    bool has_nearest = false;
    double against = 0.0; // how much the point moved against the nearest edge's outward normal
    bool inner = false;   // the point is on the nearest edge's inner side
};

// Squared distance from p to the segment [a, b], and its closest point (a vertex exactly when the
// closest point is an end).
double segment_distance2(Vec2 p, Vec2 a, Vec2 b, Vec2& closest)
{
    const double s = edge_contact::closest_parameter(p, a, b);
    closest = s <= 0.0 ? a : (s >= 1.0 ? b : a + (b - a) * s);
    return length_squared(p - closest);
}

// Whether an edge at squared distance d2 may replace the nearest so far: nearer, or a tie.
bool may_be_nearest(const EdgeChoice& choice, double d2, bool& tie)
{
    tie = choice.has_nearest && std::abs(d2 - choice.distance2) <= tie_distance2 + 1e-12 * d2;
    return !choice.has_nearest || tie || d2 < choice.distance2;
}

// Keeps edge h (at squared distance d2 from p1, closest point `closest`) as the nearest so far if it
// is nearer. At a tie (the point nearest to a vertex) the edge whose inner side the point is on wins
// (inside a body near a concave vertex, only that edge can push it out), then the edge the point
// moved against most.
void take_if_nearest(EdgeChoice& choice, std::uint32_t h, Vec2 p0, Vec2 p1, Vec2 a1, Vec2 b1, Vec2 closest,
                     double d2)
{
    bool tie = false;
    if (!may_be_nearest(choice, d2, tie)) return; // most edges end here
    const Vec2 n = edge_contact::outward_normal(a1, b1);
    const bool inner = dot(p1 - closest, n) < 0.0;
    const double against = dot(n, p1 - p0);
    if (tie && (inner != choice.inner ? !inner : against >= choice.against)) return;
    choice.edge = h;
    choice.distance2 = d2;
    choice.against = against;
    choice.inner = inner;
    choice.has_nearest = true;
}

void consider_nearest(EdgeChoice& choice, std::uint32_t h, Vec2 p0, Vec2 p1, Vec2 a1, Vec2 b1)
{
    Vec2 closest;
    const double d2 = segment_distance2(p1, a1, b1, closest);
    take_if_nearest(choice, h, p0, p1, a1, b1, closest, d2);
}

// A body's hull edges this step as separate arrays (HullEdgeArrays, from its first edge).
struct EdgeArrays {
    const double *min_x, *min_y, *max_x, *max_y;
    const double *end_ax, *end_ay, *end_bx, *end_by;
};

// A template for World's private HullEdgeArrays.
template <class HullEdgeArrays>
EdgeArrays edge_arrays(const HullEdgeArrays& a, std::uint32_t first)
{
    return {&a.min_x[first],  &a.min_y[first],  &a.max_x[first],  &a.max_y[first],
            &a.end_ax[first], &a.end_ay[first], &a.end_bx[first], &a.end_by[first]};
}

// Bit h - begin is set for each edge h in [begin, end) (at most 64) whose box overlaps `box`.
// Branch-free: which edges are near a point is a coin toss for the branch predictor.
std::uint64_t edges_near(const EdgeArrays& e, std::uint32_t begin, std::uint32_t end, const Box& box)
{
    std::uint64_t mask = 0;
    for (std::uint32_t h = begin; h < end; ++h) {
        const bool hit = (box.min.x <= e.max_x[h]) & (e.min_x[h] <= box.max.x) & (box.min.y <= e.max_y[h]) &
                         (e.min_y[h] <= box.max.y);
        mask |= std::uint64_t{hit} << (h - begin);
    }
    return mask;
}

// Crossing-number parity of p against the closed loop of the edges' end positions. Branch-free,
// over every edge: the division of an edge that does not straddle p's height is discarded.
bool inside_edges(const EdgeArrays& e, std::uint32_t count, Vec2 p)
{
    unsigned crossings = 0;
    for (std::uint32_t h = 0; h < count; ++h) {
        const double ax = e.end_ax[h];
        const double ay = e.end_ay[h];
        const bool straddles = (ay > p.y) != (e.end_by[h] > p.y);
        const double x = ax + (p.y - ay) * (e.end_bx[h] - ax) / (e.end_by[h] - ay);
        crossings ^= static_cast<unsigned>(straddles & (p.x < x));
    }
    return (crossings & 1u) != 0;
}

// segment_distance2 of p to each edge h in [begin, end) at its end position, into out[h - begin];
// the same arithmetic without branches.
void end_distances2(const EdgeArrays& e, std::uint32_t begin, std::uint32_t end, Vec2 p, double* out)
{
    for (std::uint32_t h = begin; h < end; ++h) {
        const double ax = e.end_ax[h];
        const double ay = e.end_ay[h];
        const double ex = e.end_bx[h] - ax;
        const double ey = e.end_by[h] - ay;
        const double e2 = ex * ex + ey * ey;
        const double t = ((p.x - ax) * ex + (p.y - ay) * ey) / e2;
        const double s = e2 > 0.0 ? std::clamp(t, 0.0, 1.0) : 0.0;
        const double dx = p.x - (s <= 0.0 ? ax : (s >= 1.0 ? e.end_bx[h] : ax + ex * s));
        const double dy = p.y - (s <= 0.0 ? ay : (s >= 1.0 ? e.end_by[h] : ay + ey * s));
        out[h - begin] = dx * dx + dy * dy;
    }
}

// consider_nearest over every edge, in order; the distances come from end_distances2.
template <class HullEdge>
void nearest_of_all(EdgeChoice& choice, const HullEdge* edges, const EdgeArrays& arrays, std::uint32_t count,
                    Vec2 p0, Vec2 p1)
{
    double d2[64];
    for (std::uint32_t block = 0; block < count; block += 64) {
        const std::uint32_t end = std::min(count, block + 64);
        end_distances2(arrays, block, end, p1, d2);
        for (std::uint32_t h = block; h < end; ++h) {
            bool tie = false;
            if (!may_be_nearest(choice, d2[h - block], tie)) continue;
            consider_nearest(choice, h, p0, p1, edges[h].a1, edges[h].b1);
        }
    }
}

// A moving point (start p0, end p1) against a body's hull edges (`count` of them, oriented and
// boxed for this step): the edge it entered first during the step (continuous test), else the
// nearest edge if it ends within `reach` of one (resting contact) or inside the hull. `self`: the
// hull is the point's own (no inside test; `skip`, the point itself, leaves out its own two
// edges). Only edges whose swept box comes within reach of the point's path get the detailed
// tests; a point found inside with no edge near takes the nearest edge of the whole hull. The
// inside test (crossing parity) runs only when nothing is near and the end point lies in `hull_box`,
// the box of the hull's end positions (grown by the reach).
template <class HullEdge>
bool choose_edge(Vec2 p0, Vec2 p1, const HullEdge* edges, const EdgeArrays& arrays, std::uint32_t count,
                 std::uint32_t skip, bool self, double reach, const Box& hull_box, EdgeChoice& choice)
{
    const Box moved = grown(path_box(p0, p1), reach);
    for (std::uint32_t block = 0; block < count; block += 64) {
        for (std::uint64_t near = edges_near(arrays, block, std::min(count, block + 64), moved); near != 0;
             near &= near - 1) {
            const auto h = block + static_cast<std::uint32_t>(std::countr_zero(near));
            const HullEdge& e = edges[h];
            if (e.a == skip || e.b == skip) continue; // a particle's own edges (self-contact)
            double tau = 0.0;
            if (edge_contact::enters(p0, p1, e.a0, e.a1, e.b0, e.b1, tau) && tau < choice.tau) {
                choice.edge = h;
                choice.entered = true;
                choice.tau = tau;
            }
            if (!choice.entered) consider_nearest(choice, h, p0, p1, e.a1, e.b1);
        }
    }
    if (choice.entered) return true;
    if (choice.has_nearest && choice.distance2 <= reach * reach) return true;
    if (self || !boxes_overlap(path_box(p1, p1), hull_box)) return false;
    choice.inside = inside_edges(arrays, count, p1);
    if (!choice.inside) return false;
    choice.has_nearest = false;
    nearest_of_all(choice, edges, arrays, count, p0, p1);
    return true;
}

// How far projection may move a contact apart this step. A point that entered the edge during the
// step goes all the way out; otherwise the depth it gained during the step is removed in full and
// the depth it already had at the start (bodies spawned overlapping, or crushed into each other) a
// fifth per step, so untangling a heap does not pump energy into the springs, while a body resting
// under load never sinks step by step. Contacts found at (or just outside) the surface have no
// limit: the solve's other corrections may push them in.
double correction_budget(const EdgeChoice& choice, Vec2 p0, Vec2 a0, Vec2 b0, Vec2 p1, Vec2 a1, Vec2 b1)
{
    constexpr double deep_share = 0.2;
    if (choice.entered) return INFINITY;
    const auto depth = [](Vec2 p, Vec2 a, Vec2 b) {
        return -dot(p - (a + (b - a) * edge_contact::closest_parameter(p, a, b)),
                    edge_contact::outward_normal(a, b));
    };
    const double after = depth(p1, a1, b1);
    if (after <= 10.0 * contact_skin) return INFINITY; // resting: other corrections may push it in
    const double before = std::max(depth(p0, a0, b0), 0.0);
    // Never more than half the edge's length in one step: in a heap of bodies crushed into each
    // other, long pushes against the springs are what would feed energy in.
    const double gained = std::max(after - before, 0.0) + deep_share * before + contact_skin;
    return std::min(gained, 0.5 * length(b1 - a1) + contact_skin);
}

} // namespace

// The pairs of bodies the sweep looks at (when their boxes overlap): filters that let them touch,
// neither a sensor (the event pass sees sensors), and not both asleep (two still bodies: nothing new between
// them). The rooms of bodies apart are kept apart for exactly these pairs.
bool WorldState::sweep_looks_at(std::uint32_t a, std::uint32_t b) const
{
    const Body& p = mBodies[a];
    const Body& q = mBodies[b];
    return (p.category & q.mask) != 0 && (q.category & p.mask) != 0 && !(p.sensor || q.sensor) &&
           !(mSleep.asleep[a] && mSleep.asleep[b]);
}

void WorldState::update_body_boxes(bool pairs)
{
    mPool->parallel_for(mBodies.size(), mPool->grain_for(mBodies.size(), body_grain),
                        [this, pairs](std::size_t begin, std::size_t end, unsigned) {
                            for (std::size_t k = begin; k < end; ++k)
                                update_body_box(static_cast<std::uint32_t>(k), pairs);
                        });
}

// The body's swept and end boxes, grown by the contact reach (the obstacle pass's, when it left the
// body as it was), and whether an obstacle corner lies in the swept box. The boxes hold every
// particle of the body, its hull among them.
void WorldState::update_body_box(std::uint32_t k, bool pairs)
{
    // Far from every obstacle (the obstacle pass skipped it) and so from every corner: without a
    // pair sweep, nothing needs its boxes.
    if (!pairs && mObstacleContact.clear_step[k] == mStepCount && mKinematic.corner_end.empty()) return;
    const Body& body = mBodies[k];
    const std::uint32_t first = body.first_particle;
    const ParticleBounds bounds = mObstacleContact.bounds_step[k] == mStepCount
                                      ? ParticleBounds{mObstacleContact.swept[k], mObstacleContact.end[k]}
                                      : particle_bounds(&mScratch.x0[first], &mScratch.y0[first], &mX[first],
                                                        &mY[first], body.particle_count);
    const double r = mContacts.reach;
    // Grown a little, so that no rounding of the inside test's crossings can reach beyond it.
    mContacts.end_boxes[k] = grown(bounds.end, r);
    mContacts.boxes[k] = grown(bounds.swept, r);
    // An obstacle corner inside the box: the body's edges are needed this step.
    const Box& box = mContacts.boxes[k];
    auto c = std::lower_bound(mContacts.corners.begin(), mContacts.corners.end(), box.min.x,
                              [](Vec2 corner, double x) { return corner.x < x; });
    for (; c != mContacts.corners.end() && c->x <= box.max.x && !mContacts.needs_edges[k]; ++c)
        mContacts.needs_edges[k] = c->y >= box.min.y && c->y <= box.max.y;
    // A kinematic obstacle's corner whose move comes into the box.
    for (std::size_t i = 0; i < mKinematic.corner_end.size() && !mContacts.needs_edges[k]; ++i) {
        const Box moved = path_box(mKinematic.corner_start[i], mKinematic.corner_end[i]);
        mContacts.needs_edges[k] = moved.min.x <= box.max.x && moved.max.x >= box.min.x &&
                                   moved.min.y <= box.max.y && moved.max.y >= box.min.y;
    }
}

// Which way round the hull runs now: counter-clockwise as baked, clockwise when the body has turned
// over (its mirror image has the same spring lengths, so it can stay so), or neither when it is
// crushed nearly flat, and then its edges push nothing out until it recovers.
void WorldState::update_body_turn(std::uint32_t k)
{
    const double area = hull_area(static_cast<std::uint32_t>(k));
    const double flat = 0.1 * mBodies[k].rest_area;
    mContacts.turn[k] = area > flat ? 1 : (area < -flat ? -1 : 0);
}

// The hull edges of a body that may touch something this step, and the obstacles around it.
void WorldState::prepare_body_edges(std::uint32_t k)
{
    const Body& body = mBodies[k];
    // Edges run with the body's inside on their left, so a mirrored hull is walked backwards.
    const bool mirrored = mContacts.turn[k] < 0;
    const std::uint32_t* hull = &mHull[body.first_hull];
    for (std::uint32_t h = 0; h < body.hull_count; ++h) {
        std::uint32_t a = hull[h];
        std::uint32_t b = hull[h + 1 == body.hull_count ? 0 : h + 1];
        if (mirrored) std::swap(a, b);
        const std::uint32_t index = body.first_hull + h;
        const HullEdge& e = mContacts.hull_edges[index] = {{mScratch.x0[a], mScratch.y0[a]},
                                                           {mX[a], mY[a]},
                                                           {mScratch.x0[b], mScratch.y0[b]},
                                                           {mX[b], mY[b]},
                                                           a,
                                                           b};
        HullEdgeArrays& arrays = mContacts.hull_edge_arrays;
        arrays.min_x[index] = std::min({e.a0.x, e.a1.x, e.b0.x, e.b1.x});
        arrays.min_y[index] = std::min({e.a0.y, e.a1.y, e.b0.y, e.b1.y});
        arrays.max_x[index] = std::max({e.a0.x, e.a1.x, e.b0.x, e.b1.x});
        arrays.max_y[index] = std::max({e.a0.y, e.a1.y, e.b0.y, e.b1.y});
        arrays.end_ax[index] = e.a1.x;
        arrays.end_ay[index] = e.a1.y;
        arrays.end_bx[index] = e.b1.x;
        arrays.end_by[index] = e.b1.y;
    }
    // A box around the body, half its size wider, and the obstacles that touch it: a contact move
    // that stays inside the box can touch only those.
    const Box& box = mContacts.boxes[k];
    const Box around = grown(box, 0.5 * std::max(box.max.x - box.min.x, box.max.y - box.min.y));
    ObstaclesAround& near = mContacts.obstacles_around[k];
    near.box = around;
    near.count = 0;
    mObstacles.visit_near(around.min, around.max, [&near](std::uint32_t segment) {
        if (near.count == ObstaclesAround::capacity) {
            near.count = ObstaclesAround::too_many;
            return false;
        }
        near.segments[near.count++] = segment;
        return true;
    });
}

bool WorldState::move_is_clear(std::uint32_t particle, std::uint32_t body, Vec2 moved) const
{
    const Vec2 from{mScratch.x0[particle], mScratch.y0[particle]};
    const ObstaclesAround& near = mContacts.obstacles_around[body];
    const Box& b = near.box; // holds the particle's start position
    if (moved.x >= b.min.x && moved.x <= b.max.x && moved.y >= b.min.y && moved.y <= b.max.y &&
        near.count != ObstaclesAround::too_many) {
        const Box path = path_box(from, moved);
        const auto boxes = mObstacles.boxes();
        bool touches = false;
        for (std::uint32_t k = 0; k < near.count && !touches; ++k) {
            const double* s = &boxes[4 * static_cast<std::size_t>(near.segments[k])];
            touches = s[0] <= path.max.x && s[2] >= path.min.x && s[1] <= path.max.y && s[3] >= path.min.y;
        }
        if (!touches) return true;
    }
    return path_is_clear(mObstacles, from, moved, mObstacleContact.start_centres[body]);
}

// Insertion sort by box min x, ties by index (so the order depends only on this step's boxes):
// nearly sorted from the last step, so close to linear.
void WorldState::sort_bodies_by_box()
{
    const auto after = [this](std::uint32_t a, std::uint32_t b) {
        const double xa = mContacts.boxes[a].min.x;
        const double xb = mContacts.boxes[b].min.x;
        return xa > xb || (xa == xb && a > b);
    };
    for (std::size_t k = 1; k < mContacts.order.size(); ++k) {
        const std::uint32_t body = mContacts.order[k];
        std::size_t j = k;
        while (j > 0 && after(mContacts.order[j - 1], body)) {
            mContacts.order[j] = mContacts.order[j - 1];
            --j;
        }
        mContacts.order[j] = body;
    }
}

void WorldState::detect_particle_contacts(std::uint32_t particle, std::uint32_t own, std::uint32_t other,
                                          std::vector<EdgeContact>& out) const
{
    const Body& body = mBodies[other];
    const Vec2 p0{mScratch.x0[particle], mScratch.y0[particle]};
    const Vec2 p1{mX[particle], mY[particle]};
    const bool self = own == other;
    if (mContacts.turn[other] == 0 || (!self && !boxes_overlap(path_box(p0, p1), mContacts.boxes[other])))
        return;
    const HullEdge* edges = &mContacts.hull_edges[body.first_hull];
    EdgeChoice choice;
    const std::uint32_t skip = self ? particle : no_particle;
    if (!choose_edge(p0, p1, edges, edge_arrays(mContacts.hull_edge_arrays, body.first_hull), body.hull_count,
                     skip, self, mContacts.reach, mContacts.end_boxes[other], choice))
        return;
    const HullEdge& e = edges[choice.edge];
    EdgeContact contact;
    contact.budget = correction_budget(choice, p0, e.a0, e.b0, p1, e.a1, e.b1);
    contact.particle = particle;
    contact.particle_body = own;
    contact.edge_body = other;
    contact.a = e.a;
    contact.b = e.b;
    out.push_back(contact);
}

void WorldState::detect_pair_contacts(std::uint32_t first, std::uint32_t second,
                                      std::vector<EdgeContact>& out) const
{
    const Body& a = mBodies[first];
    if (first == second) {
        for (std::uint32_t h = a.first_hull; h < a.first_hull + a.hull_count; ++h)
            detect_particle_contacts(mHull[h], first, first, out);
        return;
    }
    const Body& b = mBodies[second];
    const std::uint32_t pairs[2][2] = {{first, second}, {second, first}};
    for (const auto& [from, to] : pairs) {
        if (mContacts.turn[to] == 0) continue; // a body crushed flat pushes nothing out
        const Body& body = from == first ? a : b;
        const Box& target = mContacts.boxes[to];
        for (std::uint32_t h = body.first_hull; h < body.first_hull + body.hull_count; ++h) {
            const std::uint32_t p = mHull[h];
            if (!boxes_overlap(path_box({mScratch.x0[p], mScratch.y0[p]}, {mX[p], mY[p]}), target)) continue;
            detect_particle_contacts(p, from, to, out);
        }
    }
}

void WorldState::detect_corner_contacts(std::uint32_t index, std::vector<EdgeContact>& out) const
{
    const Body& body = mBodies[index];
    const Box& box = mContacts.boxes[index];
    if (!mContacts.needs_edges[index] || mContacts.turn[index] == 0 || mSleep.asleep[index])
        return; // no corner in its box
    const HullEdge* edges = &mContacts.hull_edges[body.first_hull];
    const auto first = std::lower_bound(mContacts.corners.begin(), mContacts.corners.end(), box.min.x,
                                        [](Vec2 c, double x) { return c.x < x; });
    for (auto c = first; c != mContacts.corners.end() && c->x <= box.max.x; ++c) {
        if (c->y < box.min.y || c->y > box.max.y) continue;
        EdgeChoice choice;
        if (!choose_edge(*c, *c, edges, edge_arrays(mContacts.hull_edge_arrays, body.first_hull),
                         body.hull_count, no_particle, false, mContacts.reach, mContacts.end_boxes[index],
                         choice))
            continue;
        const HullEdge& e = edges[choice.edge];
        EdgeContact contact;
        contact.budget = correction_budget(choice, *c, e.a0, e.b0, *c, e.a1, e.b1);
        contact.particle = no_particle;
        contact.corner = *c;
        contact.edge_body = index;
        contact.a = e.a;
        contact.b = e.b;
        out.push_back(contact);
    }
    // Kinematic corners: points moving over the step; particle_body is 1 + their index (0 for a
    // static corner), for the solves to find where they started and how fast they move.
    for (std::uint32_t i = 0; i < mKinematic.corner_end.size(); ++i) {
        const Vec2 c0 = mKinematic.corner_start[i], c1 = mKinematic.corner_end[i];
        EdgeChoice choice;
        if (!choose_edge(c0, c1, edges, edge_arrays(mContacts.hull_edge_arrays, body.first_hull),
                         body.hull_count, no_particle, false, mContacts.reach, mContacts.end_boxes[index],
                         choice))
            continue;
        const HullEdge& e = edges[choice.edge];
        EdgeContact contact;
        contact.budget = correction_budget(choice, c0, e.a0, e.b0, c1, e.a1, e.b1);
        contact.particle = no_particle;
        contact.particle_body = i + 1;
        contact.corner = c1;
        contact.edge_body = index;
        contact.a = e.a;
        contact.b = e.b;
        out.push_back(contact);
    }
}

// Runs detect(item, out) for items [0, count) over the workers, each chunk of items into its
// worker's buffer, then joins the chunks into mContacts.contacts in item order: the contact list (and
// so the solve) is the same for any number of workers.
template <class Detect>
void WorldState::collect_contacts(std::size_t count, Detect&& detect)
{
    const std::size_t grain = mPool->grain_for(count, 64);
    mContacts.chunks.resize((count + grain - 1) / grain);
    mPool->parallel_for(count, grain, [&](std::size_t begin, std::size_t end, unsigned worker) {
        std::vector<EdgeContact>& out = mContacts.worker_contacts[worker];
        for (std::size_t chunk = begin; chunk < end; chunk += grain) {
            const std::size_t from = out.size();
            for (std::size_t item = chunk; item < std::min(chunk + grain, end); ++item) detect(item, out);
            mContacts.chunks[chunk / grain] = {worker, from, out.size()};
        }
    });
    for (const ContactChunk& chunk : mContacts.chunks) {
        const std::vector<EdgeContact>& from = mContacts.worker_contacts[chunk.worker];
        mContacts.contacts.insert(mContacts.contacts.end(),
                                  from.begin() + static_cast<std::ptrdiff_t>(chunk.begin),
                                  from.begin() + static_cast<std::ptrdiff_t>(chunk.end));
    }
    for (std::vector<EdgeContact>& out : mContacts.worker_contacts) out.clear();
}

// Moves a particle for contact unless the straight path from its start of step would then touch an
// obstacle; a refused particle is pinned for the rest of this step's solve. The side reference is
// the one the obstacle pass used this step (it matters only for a start exactly on a segment, and
// then that pass has computed it).
void WorldState::move_contact_particle(std::uint32_t particle, std::uint32_t body, Vec2 delta)
{
    const Vec2 moved{mX[particle] + delta.x, mY[particle] + delta.y};
    if (!mObstacles.empty() && (!move_is_clear(particle, body, moved) ||
                                (!mKinematic.empty() && !kinematic_move_is_clear(particle, body, moved)))) {
        mContacts.pinned[particle] = 1;
        return;
    }
    mObstacleContact.clearance[body] = 0.0; // moved past the integrator's drift bound
    mContacts.room_slack[body] = 0.0;
    mX[particle] = moved.x;
    mY[particle] = moved.y;
}

void WorldState::solve_edge_contact_positions()
{
    const std::size_t count = mContacts.contacts.size();
    for (int iteration = 0; iteration < position_iterations; ++iteration) {
        // Forward, then backward: symmetric Gauss-Seidel, so the order of contacts biases no direction.
        for (std::size_t k = 0; k < count; ++k) {
            EdgeContact& c = mContacts.contacts[iteration % 2 == 0 ? k : count - 1 - k];
            correct_contact_position(c);
        }
    }
}

// One projection of a contact out of its edge, within its budget.
void WorldState::correct_contact_position(EdgeContact& c)
{
    const bool corner = c.particle == no_particle;
    const Vec2 p = corner ? c.corner : position(c.particle);
    const Vec2 a = position(c.a);
    const Vec2 b = position(c.b);
    const Vec2 n = edge_contact::outward_normal(a, b);
    const double s = edge_contact::closest_parameter(p, a, b);
    const double depth = std::min(contact_skin - dot(p - (a + (b - a) * s), n), c.budget);
    if (!(depth > 0.0)) return;
    c.budget -= depth;
    const double wp = corner || mContacts.pinned[c.particle] ? 0.0 : mInvMass[c.particle];
    const double wa = mContacts.pinned[c.a] ? 0.0 : (1.0 - s) * mInvMass[c.a];
    const double wb = mContacts.pinned[c.b] ? 0.0 : s * mInvMass[c.b];
    const double w = wp + (1.0 - s) * wa + s * wb;
    if (!(w > 0.0)) return;
    // Normal: out of the edge. Tangential (static friction, Coulomb-bounded): undo the particle's
    // slide along the edge during this step, so projecting onto a tilted edge does not make
    // resting bodies creep.
    const Vec2 t = perp(n);
    const Vec2 p0 = !corner                ? Vec2{mScratch.x0[c.particle], mScratch.y0[c.particle]}
                    : c.particle_body == 0 ? c.corner
                                           : mKinematic.corner_start[c.particle_body - 1];
    const Vec2 a0{mScratch.x0[c.a], mScratch.y0[c.a]};
    const Vec2 b0{mScratch.x0[c.b], mScratch.y0[c.b]};
    const double slide = dot((p - p0) - ((a - a0) * (1.0 - s) + (b - b0) * s), t);
    const double limit = mDef.contact.friction * depth;
    const Vec2 change = n * depth - t * std::clamp(slide, -limit, limit);
    // Shared by generalised inverse mass, a particle moves change * w_x / w. With the contact
    // particle and one end pinned (both blocked by an obstacle) and the point near that end, the
    // free end would have to move change / (1 - s): metres for a millimetre of depth. No particle
    // moves more than lever_limit times the correction; the rest waits for the next passes and steps.
    const double lever = std::max({wp, wa, wb}) / w;
    const Vec2 l = change / w * (lever > lever_limit ? lever_limit / lever : 1.0);
    if (wp > 0.0) move_contact_particle(c.particle, c.particle_body, l * wp);
    if (wa > 0.0) move_contact_particle(c.a, c.edge_body, l * -wa);
    if (wb > 0.0) move_contact_particle(c.b, c.edge_body, l * -wb);
}

void WorldState::solve_edge_contact_velocities()
{
    const ContactModel& model = mDef.contact;
    const auto velocity_of = [this](std::uint32_t i) { return Vec2{mVX[i], mVY[i]}; };
    const double h = mKinematic.moving.duration;
    const auto corner_velocity = [this, h](std::uint32_t i) {
        return (mKinematic.corner_end[i] - mKinematic.corner_start[i]) / h;
    };
    const auto relative_velocity = [&](const EdgeContact& c) {
        const Vec2 vp = c.particle != no_particle ? velocity_of(c.particle)
                        : c.particle_body == 0    ? Vec2{}
                                                  : corner_velocity(c.particle_body - 1);
        return vp - (velocity_of(c.a) * (1.0 - c.s) + velocity_of(c.b) * c.s);
    };
    const auto apply = [this](const EdgeContact& c, Vec2 impulse) {
        if (c.particle != no_particle) {
            mVX[c.particle] += impulse.x * mInvMass[c.particle];
            mVY[c.particle] += impulse.y * mInvMass[c.particle];
        }
        const double ka = (1.0 - c.s) * mInvMass[c.a];
        const double kb = c.s * mInvMass[c.b];
        mVX[c.a] -= impulse.x * ka;
        mVY[c.a] -= impulse.y * ka;
        mVX[c.b] -= impulse.x * kb;
        mVY[c.b] -= impulse.y * kb;
    };
    for (EdgeContact& c : mContacts.contacts) {
        const Vec2 p = c.particle == no_particle ? c.corner : position(c.particle);
        const Vec2 a = position(c.a);
        const Vec2 b = position(c.b);
        c.s = edge_contact::closest_parameter(p, a, b);
        c.normal = edge_contact::outward_normal(a, b);
        const double wp = c.particle == no_particle ? 0.0 : mInvMass[c.particle];
        const double w = wp + (1.0 - c.s) * (1.0 - c.s) * mInvMass[c.a] + c.s * c.s * mInvMass[c.b];
        c.mass = w > 0.0 ? 1.0 / w : 0.0;
        const double vn = dot(relative_velocity(c), c.normal);
        c.target = -vn >= model.restitution_threshold ? -model.restitution * vn : 0.0;
        c.normal_impulse = 0.0;
        c.tangent_impulse = 0.0;
    }
    const double friction = model.friction;
    const std::size_t count = mContacts.contacts.size();
    for (int iteration = 0; iteration < velocity_iterations; ++iteration) {
        for (std::size_t k = 0; k < count; ++k) {
            EdgeContact& c = mContacts.contacts[iteration % 2 == 0 ? k : count - 1 - k];
            // An impulse along the normal changes the relative velocity along the normal only (the
            // three particles take it in one direction), so one relative velocity serves both.
            const Vec2 v = relative_velocity(c);
            const double vn = dot(v, c.normal);
            const double total = std::max(c.normal_impulse + (c.target - vn) * c.mass, 0.0);
            const Vec2 tangent = perp(c.normal);
            const double vt = dot(v, tangent);
            const double limit = friction * total;
            const double tangential = std::clamp(c.tangent_impulse - vt * c.mass, -limit, limit);
            apply(c, c.normal * (total - c.normal_impulse) + tangent * (tangential - c.tangent_impulse));
            c.normal_impulse = total;
            c.tangent_impulse = tangential;
        }
    }
}

void WorldState::resolve_body_contacts(bool pairs)
{
    mLastBodyContacts = 0;
    mContacts.contacts.clear();
    mContacts.pairs.clear();
    std::fill(mContacts.needs_edges.begin(), mContacts.needs_edges.end(), std::uint8_t{0});
    update_body_boxes(pairs);
    if (pairs) {
        sort_bodies_by_box();
        find_body_pairs();
        if (mContacts.pairs.empty()) keep_bodies_apart();
        for (const auto& [a, b] : mContacts.pairs) mContacts.needs_edges[a] = mContacts.needs_edges[b] = 1;
    }
    mPool->parallel_for(mBodies.size(), mPool->grain_for(mBodies.size(), body_grain),
                        [this](std::size_t begin, std::size_t end, unsigned) {
                            for (std::size_t k = begin; k < end; ++k) {
                                if (!mContacts.needs_edges[k]) continue;
                                update_body_turn(static_cast<std::uint32_t>(k));
                                prepare_body_edges(static_cast<std::uint32_t>(k));
                            }
                        });
    // Two bodies crushed flat have no edges that push: nothing between them.
    std::erase_if(mContacts.pairs, [this](const auto& pair) {
        return pair.first != pair.second && mContacts.turn[pair.first] == 0 &&
               mContacts.turn[pair.second] == 0;
    });
    if (!mContacts.pairs.empty()) {
        collect_contacts(mContacts.pairs.size(), [this](std::size_t k, std::vector<EdgeContact>& out) {
            detect_pair_contacts(mContacts.pairs[k].first, mContacts.pairs[k].second, out);
        });
    }
    if (!mContacts.corners.empty() || !mKinematic.corner_end.empty()) {
        collect_contacts(mBodies.size(), [this](std::size_t k, std::vector<EdgeContact>& out) {
            detect_corner_contacts(static_cast<std::uint32_t>(k), out);
        });
    }
    mLastBodyContacts = static_cast<std::uint32_t>(mContacts.contacts.size());
    if (mContacts.contacts.empty()) return;
    if (mSleep.sleeping > 0) {
        // A contact between an awake body and a sleeping one wakes the sleeper's island.
        for (const EdgeContact& c : mContacts.contacts) {
            if (c.particle != no_particle) wake_island(c.particle_body);
            wake_island(c.edge_body);
        }
    }
    solve_edge_contact_positions();
    solve_edge_contact_velocities();
    for (const EdgeContact& c : mContacts.contacts) {
        if (c.particle != no_particle) mContacts.pinned[c.particle] = 0;
        mContacts.pinned[c.a] = 0;
        mContacts.pinned[c.b] = 0;
    }
}

// Sweep and prune on x over the sorted boxes: the pairs of bodies whose boxes overlap and whose
// filters let them touch (and each body with itself under self-contact), in sweep order.
void WorldState::find_body_pairs()
{
    mContacts.pairs.clear();
    const bool self = mDef.contact.self;
    for (std::size_t i = 0; i < mContacts.order.size(); ++i) {
        const std::uint32_t a = mContacts.order[i];
        const Box& box = mContacts.boxes[a];
        if (self) mContacts.pairs.emplace_back(a, a);
        for (std::size_t j = i + 1; j < mContacts.order.size(); ++j) {
            const std::uint32_t b = mContacts.order[j];
            const Box& other = mContacts.boxes[b];
            if (other.min.x > box.max.x) break;
            if (other.min.y > box.max.y || box.min.y > other.max.y) continue;
            if (!sweep_looks_at(a, b)) continue;
            mContacts.pairs.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
}

} // namespace meko
