#include <algorithm>
#include <cmath>

#include "edge_contact.hpp"
#include "meko/internal/collision.hpp"
#include "meko/world.hpp"
#include "task_pool.hpp"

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

bool filters_match(const Body& a, const Body& b)
{
    return (a.category & b.mask) != 0 && (b.category & a.mask) != 0;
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

// Keeps edge h as the nearest so far if it is nearer. At a tie (the point nearest to a vertex) the
// edge whose inner side the point is on wins (inside a body near a concave vertex, only that edge
// can push it out), then the edge the point moved against most.
void consider_nearest(EdgeChoice& choice, std::uint32_t h, Vec2 p0, Vec2 p1, Vec2 a1, Vec2 b1)
{
    const double s = edge_contact::closest_parameter(p1, a1, b1);
    const Vec2 closest = s <= 0.0 ? a1 : (s >= 1.0 ? b1 : a1 + (b1 - a1) * s); // a vertex exactly
    const double d2 = length_squared(p1 - closest);
    const bool tie = choice.has_nearest && std::abs(d2 - choice.distance2) <= tie_distance2 + 1e-12 * d2;
    if (choice.has_nearest && !tie && d2 >= choice.distance2) return; // most edges end here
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

// A moving point (start p0, end p1) against a body's hull edges (`count` of them, oriented and
// boxed for this step): the edge it entered first during the step (continuous test), else the
// nearest edge if it ends within `reach` of one (resting contact) or inside the hull. `self`: the
// hull is the point's own (no inside test; `skip`, the point itself, leaves out its own two
// edges). Only edges whose swept box comes within reach of the point's path get the detailed
// tests; a point found inside with no edge near takes the nearest edge of the whole hull. The
// inside test (crossing parity) runs only when nothing is near and the end point lies in `hull_box`,
// the box of the hull's end positions (grown by the reach).
template <class HullEdge>
bool choose_edge(Vec2 p0, Vec2 p1, const HullEdge* edges, std::uint32_t count, std::uint32_t skip, bool self,
                 double reach, const Box& hull_box, EdgeChoice& choice)
{
    const Box path = path_box(p0, p1);
    const Box moved{{path.min.x - reach, path.min.y - reach}, {path.max.x + reach, path.max.y + reach}};
    for (std::uint32_t h = 0; h < count; ++h) {
        const HullEdge& e = edges[h];
        if (!boxes_overlap(moved, e.box)) continue;
        if (e.a == skip || e.b == skip) continue; // a particle's own edges (self-contact)
        double tau = 0.0;
        if (edge_contact::enters(p0, p1, e.a0, e.a1, e.b0, e.b1, tau) && tau < choice.tau) {
            choice.edge = h;
            choice.entered = true;
            choice.tau = tau;
        }
        if (!choice.entered) consider_nearest(choice, h, p0, p1, e.a1, e.b1);
    }
    if (choice.entered) return true;
    if (choice.has_nearest && choice.distance2 <= reach * reach) return true;
    if (self || !boxes_overlap(path_box(p1, p1), hull_box)) return false;
    for (std::uint32_t h = 0; h < count; ++h) {
        const HullEdge& e = edges[h];
        if ((e.a1.y > p1.y) != (e.b1.y > p1.y) &&
            p1.x < e.a1.x + (p1.y - e.a1.y) * (e.b1.x - e.a1.x) / (e.b1.y - e.a1.y))
            choice.inside = !choice.inside;
    }
    if (!choice.inside) return false;
    choice.has_nearest = false;
    for (std::uint32_t h = 0; h < count; ++h) consider_nearest(choice, h, p0, p1, edges[h].a1, edges[h].b1);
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

void World::update_body_boxes()
{
    mPool->parallel_for(mBodies.size(), mPool->grain_for(mBodies.size(), body_grain),
                        [this](std::size_t begin, std::size_t end, unsigned) {
                            for (std::size_t k = begin; k < end; ++k)
                                update_body_box(static_cast<std::uint32_t>(k));
                        });
}

void World::update_body_box(std::uint32_t k)
{
    const Body& body = mBodies[k];
    // Which way round the hull runs now: counter-clockwise as baked, clockwise when the body has
    // turned over (its mirror image has the same spring lengths, so it can stay so), or neither
    // when it is crushed nearly flat, and then its edges push nothing out until it recovers.
    const double area = hull_area(BodyId{k});
    const double flat = 0.1 * body.rest_area;
    mBodyTurn[k] = area > flat ? 1 : (area < -flat ? -1 : 0);
    const std::uint32_t* hull = &mHull[body.first_hull];
    Box box{{mX0[hull[0]], mY0[hull[0]]}, {mX0[hull[0]], mY0[hull[0]]}};
    Box end{{mX[hull[0]], mY[hull[0]]}, {mX[hull[0]], mY[hull[0]]}};
    for (std::uint32_t h = 0; h < body.hull_count; ++h) {
        const std::uint32_t p = hull[h];
        box = {{std::min({box.min.x, mX0[p], mX[p]}), std::min({box.min.y, mY0[p], mY[p]})},
               {std::max({box.max.x, mX0[p], mX[p]}), std::max({box.max.y, mY0[p], mY[p]})}};
        end = {{std::min(end.min.x, mX[p]), std::min(end.min.y, mY[p])},
               {std::max(end.max.x, mX[p]), std::max(end.max.y, mY[p])}};
    }
    // Grown a little, so that no rounding of the inside test's crossings can reach beyond it.
    mBodyEndBoxes[k] = {{end.min.x - mContactReach, end.min.y - mContactReach},
                        {end.max.x + mContactReach, end.max.y + mContactReach}};
    const double margin = mContactReach;
    mBodyBoxes[k] = {{box.min.x - margin, box.min.y - margin}, {box.max.x + margin, box.max.y + margin}};
    // An obstacle corner inside the box: the body's edges are needed this step.
    const Box& grown = mBodyBoxes[k];
    auto c = std::lower_bound(mCorners.begin(), mCorners.end(), grown.min.x,
                              [](Vec2 corner, double x) { return corner.x < x; });
    for (; c != mCorners.end() && c->x <= grown.max.x && !mBodyNeedsEdges[k]; ++c)
        mBodyNeedsEdges[k] = c->y >= grown.min.y && c->y <= grown.max.y;
}

// The hull edges of a body that may touch something this step, and the obstacles around it.
void World::prepare_body_edges(std::uint32_t k)
{
    const Body& body = mBodies[k];
    // Edges run with the body's inside on their left, so a mirrored hull is walked backwards.
    const bool mirrored = mBodyTurn[k] < 0;
    const std::uint32_t* hull = &mHull[body.first_hull];
    for (std::uint32_t h = 0; h < body.hull_count; ++h) {
        std::uint32_t a = hull[h];
        std::uint32_t b = hull[h + 1 == body.hull_count ? 0 : h + 1];
        if (mirrored) std::swap(a, b);
        HullEdge& e = mHullEdges[body.first_hull + h];
        e = {{mX0[a], mY0[a]}, {mX[a], mY[a]}, {mX0[b], mY0[b]}, {mX[b], mY[b]}, {}, a, b};
        e.box = {{std::min({e.a0.x, e.a1.x, e.b0.x, e.b1.x}), std::min({e.a0.y, e.a1.y, e.b0.y, e.b1.y})},
                 {std::max({e.a0.x, e.a1.x, e.b0.x, e.b1.x}), std::max({e.a0.y, e.a1.y, e.b0.y, e.b1.y})}};
    }
    // A box around the body, half its size wider, and the obstacles that touch it: a contact move
    // that stays inside the box can touch only those.
    const Box& box = mBodyBoxes[k];
    const double room = 0.5 * std::max(box.max.x - box.min.x, box.max.y - box.min.y);
    const Box around{{box.min.x - room, box.min.y - room}, {box.max.x + room, box.max.y + room}};
    ObstaclesAround& near = mBodyObstacles[k];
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

bool World::move_is_clear(std::uint32_t particle, std::uint32_t body, Vec2 moved) const
{
    const Vec2 from{mX0[particle], mY0[particle]};
    const ObstaclesAround& near = mBodyObstacles[body];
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
    return path_is_clear(mObstacles, from, moved, mBodyStartCentres[body]);
}

// Insertion sort by box min x: nearly sorted from the last step, so close to linear.
void World::sort_bodies_by_box()
{
    for (std::size_t k = 1; k < mBodyOrder.size(); ++k) {
        const std::uint32_t body = mBodyOrder[k];
        const double key = mBodyBoxes[body].min.x;
        std::size_t j = k;
        while (j > 0 && mBodyBoxes[mBodyOrder[j - 1]].min.x > key) {
            mBodyOrder[j] = mBodyOrder[j - 1];
            --j;
        }
        mBodyOrder[j] = body;
    }
}

void World::detect_particle_contacts(std::uint32_t particle, std::uint32_t own, std::uint32_t other,
                                     std::vector<EdgeContact>& out) const
{
    const Body& body = mBodies[other];
    const Vec2 p0{mX0[particle], mY0[particle]};
    const Vec2 p1{mX[particle], mY[particle]};
    const bool self = own == other;
    if (mBodyTurn[other] == 0 || (!self && !boxes_overlap(path_box(p0, p1), mBodyBoxes[other]))) return;
    const HullEdge* edges = &mHullEdges[body.first_hull];
    EdgeChoice choice;
    const std::uint32_t skip = self ? particle : no_particle;
    if (!choose_edge(p0, p1, edges, body.hull_count, skip, self, mContactReach, mBodyEndBoxes[other], choice))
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

void World::detect_pair_contacts(std::uint32_t first, std::uint32_t second,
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
        if (mBodyTurn[to] == 0) continue; // a body crushed flat pushes nothing out
        const Body& body = from == first ? a : b;
        const Box& target = mBodyBoxes[to];
        for (std::uint32_t h = body.first_hull; h < body.first_hull + body.hull_count; ++h) {
            const std::uint32_t p = mHull[h];
            if (!boxes_overlap(path_box({mX0[p], mY0[p]}, {mX[p], mY[p]}), target)) continue;
            detect_particle_contacts(p, from, to, out);
        }
    }
}

void World::detect_corner_contacts(std::uint32_t index, std::vector<EdgeContact>& out) const
{
    const Body& body = mBodies[index];
    const Box& box = mBodyBoxes[index];
    if (mBodyTurn[index] == 0 || mAsleep[index]) return;
    const HullEdge* edges = &mHullEdges[body.first_hull];
    const auto first = std::lower_bound(mCorners.begin(), mCorners.end(), box.min.x,
                                        [](Vec2 c, double x) { return c.x < x; });
    for (auto c = first; c != mCorners.end() && c->x <= box.max.x; ++c) {
        if (c->y < box.min.y || c->y > box.max.y) continue;
        EdgeChoice choice;
        if (!choose_edge(*c, *c, edges, body.hull_count, no_particle, false, mContactReach,
                         mBodyEndBoxes[index], choice))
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
}

// Runs detect(item, out) for items [0, count) over the workers, each chunk of items into its
// worker's buffer, then joins the chunks into mEdgeContacts in item order: the contact list (and
// so the solve) is the same for any number of workers.
template <class Detect>
void World::collect_contacts(std::size_t count, Detect&& detect)
{
    const std::size_t grain = mPool->grain_for(count, 64);
    mContactChunks.resize((count + grain - 1) / grain);
    mPool->parallel_for(count, grain, [&](std::size_t begin, std::size_t end, unsigned worker) {
        std::vector<EdgeContact>& out = mWorkerContacts[worker];
        for (std::size_t chunk = begin; chunk < end; chunk += grain) {
            const std::size_t from = out.size();
            for (std::size_t item = chunk; item < std::min(chunk + grain, end); ++item) detect(item, out);
            mContactChunks[chunk / grain] = {worker, from, out.size()};
        }
    });
    for (const ContactChunk& chunk : mContactChunks) {
        const std::vector<EdgeContact>& from = mWorkerContacts[chunk.worker];
        mEdgeContacts.insert(mEdgeContacts.end(), from.begin() + static_cast<std::ptrdiff_t>(chunk.begin),
                             from.begin() + static_cast<std::ptrdiff_t>(chunk.end));
    }
    for (std::vector<EdgeContact>& out : mWorkerContacts) out.clear();
}

// Moves a particle for contact unless the straight path from its start of step would then touch an
// obstacle; a refused particle is pinned for the rest of this step's solve. The side reference is
// the one the obstacle pass used this step (it matters only for a start exactly on a segment, and
// then that pass has computed it).
void World::move_contact_particle(std::uint32_t particle, std::uint32_t body, Vec2 delta)
{
    const Vec2 moved{mX[particle] + delta.x, mY[particle] + delta.y};
    if (!mObstacles.empty() && !move_is_clear(particle, body, moved)) {
        mPinned[particle] = 1;
        return;
    }
    mX[particle] = moved.x;
    mY[particle] = moved.y;
}

void World::solve_edge_contact_positions()
{
    const double friction = mDef.contact.friction;
    const std::size_t count = mEdgeContacts.size();
    for (int iteration = 0; iteration < position_iterations; ++iteration) {
        // Forward, then backward: symmetric Gauss-Seidel, so the order of contacts biases no direction.
        for (std::size_t k = 0; k < count; ++k) {
            EdgeContact& c = mEdgeContacts[iteration % 2 == 0 ? k : count - 1 - k];
            const bool corner = c.particle == no_particle;
            const Vec2 p = corner ? c.corner : position(c.particle);
            const Vec2 a = position(c.a);
            const Vec2 b = position(c.b);
            const Vec2 n = edge_contact::outward_normal(a, b);
            const double s = edge_contact::closest_parameter(p, a, b);
            const double depth = std::min(contact_skin - dot(p - (a + (b - a) * s), n), c.budget);
            if (!(depth > 0.0)) continue;
            c.budget -= depth;
            const double wp = corner || mPinned[c.particle] ? 0.0 : mInvMass[c.particle];
            const double wa = mPinned[c.a] ? 0.0 : (1.0 - s) * mInvMass[c.a];
            const double wb = mPinned[c.b] ? 0.0 : s * mInvMass[c.b];
            const double w = wp + (1.0 - s) * wa + s * wb;
            if (!(w > 0.0)) continue;
            // Normal: out of the edge. Tangential (static friction, Coulomb-bounded): undo the
            // particle's slide along the edge during this step, so projecting onto a tilted edge
            // does not make resting bodies creep.
            const Vec2 t = perp(n);
            const Vec2 p0 = corner ? c.corner : Vec2{mX0[c.particle], mY0[c.particle]};
            const Vec2 a0{mX0[c.a], mY0[c.a]};
            const Vec2 b0{mX0[c.b], mY0[c.b]};
            const double slide = dot((p - p0) - ((a - a0) * (1.0 - s) + (b - b0) * s), t);
            const double limit = friction * depth;
            const Vec2 change = n * depth - t * std::clamp(slide, -limit, limit);
            // Shared by generalised inverse mass, a particle moves change * w_x / w. With the
            // contact particle and one end pinned (both blocked by an obstacle) and the point near
            // that end, the free end would have to move change / (1 - s): metres for a millimetre
            // of depth. No particle moves more than lever_limit times the correction; the rest
            // waits for the next passes and steps.
            const double lever = std::max({wp, wa, wb}) / w;
            const Vec2 l = change / w * (lever > lever_limit ? lever_limit / lever : 1.0);
            if (wp > 0.0) move_contact_particle(c.particle, c.particle_body, l * wp);
            if (wa > 0.0) move_contact_particle(c.a, c.edge_body, l * -wa);
            if (wb > 0.0) move_contact_particle(c.b, c.edge_body, l * -wb);
        }
    }
}

void World::solve_edge_contact_velocities()
{
    const ContactModel& model = mDef.contact;
    const auto velocity_of = [this](std::uint32_t i) { return Vec2{mVX[i], mVY[i]}; };
    const auto relative_velocity = [&](const EdgeContact& c) {
        const Vec2 vp = c.particle == no_particle ? Vec2{} : velocity_of(c.particle);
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
    for (EdgeContact& c : mEdgeContacts) {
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
    const std::size_t count = mEdgeContacts.size();
    for (int iteration = 0; iteration < velocity_iterations; ++iteration) {
        for (std::size_t k = 0; k < count; ++k) {
            EdgeContact& c = mEdgeContacts[iteration % 2 == 0 ? k : count - 1 - k];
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

void World::resolve_body_contacts()
{
    mLastBodyContacts = 0;
    mEdgeContacts.clear();
    std::fill(mBodyNeedsEdges.begin(), mBodyNeedsEdges.end(), std::uint8_t{0});
    update_body_boxes();
    if (mBodyContact) {
        sort_bodies_by_box();
        find_body_pairs();
        for (const auto& [a, b] : mBodyPairs) mBodyNeedsEdges[a] = mBodyNeedsEdges[b] = 1;
    }
    mPool->parallel_for(mBodies.size(), mPool->grain_for(mBodies.size(), body_grain),
                        [this](std::size_t begin, std::size_t end, unsigned) {
                            for (std::size_t k = begin; k < end; ++k) {
                                if (mBodyNeedsEdges[k]) prepare_body_edges(static_cast<std::uint32_t>(k));
                            }
                        });
    if (mBodyContact) {
        collect_contacts(mBodyPairs.size(), [this](std::size_t k, std::vector<EdgeContact>& out) {
            detect_pair_contacts(mBodyPairs[k].first, mBodyPairs[k].second, out);
        });
    }
    if (!mCorners.empty()) {
        collect_contacts(mBodies.size(), [this](std::size_t k, std::vector<EdgeContact>& out) {
            detect_corner_contacts(static_cast<std::uint32_t>(k), out);
        });
    }
    mLastBodyContacts = static_cast<std::uint32_t>(mEdgeContacts.size());
    if (mEdgeContacts.empty()) return;
    if (mSleepingCount > 0) {
        // A contact between an awake body and a sleeping one wakes the sleeper's island.
        for (const EdgeContact& c : mEdgeContacts) {
            if (c.particle != no_particle) wake_island(c.particle_body);
            wake_island(c.edge_body);
        }
    }
    solve_edge_contact_positions();
    solve_edge_contact_velocities();
    for (const EdgeContact& c : mEdgeContacts) {
        if (c.particle != no_particle) mPinned[c.particle] = 0;
        mPinned[c.a] = 0;
        mPinned[c.b] = 0;
    }
}

// Sweep and prune on x over the sorted boxes: the pairs of bodies whose boxes overlap and whose
// filters let them touch (and each body with itself under self-contact), in sweep order.
void World::find_body_pairs()
{
    mBodyPairs.clear();
    const bool self = mDef.contact.self;
    for (std::size_t i = 0; i < mBodyOrder.size(); ++i) {
        const std::uint32_t a = mBodyOrder[i];
        const Box& box = mBodyBoxes[a];
        if (self) mBodyPairs.emplace_back(a, a);
        for (std::size_t j = i + 1; j < mBodyOrder.size(); ++j) {
            const std::uint32_t b = mBodyOrder[j];
            const Box& other = mBodyBoxes[b];
            if (other.min.x > box.max.x) break;
            if (other.min.y > box.max.y || box.min.y > other.max.y) continue;
            if (!filters_match(mBodies[a], mBodies[b])) continue;
            if (mAsleep[a] && mAsleep[b]) continue; // two still bodies: nothing new between them
            if (mBodyTurn[a] == 0 && mBodyTurn[b] == 0) continue; // neither has edges that push
            mBodyPairs.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
}

} // namespace meko
