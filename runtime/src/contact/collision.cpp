#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "contact/orientation_filter.hpp"
#include "meko/internal/collision.hpp"

namespace meko {
namespace {

// The first segment the displacement cur -> target touches.
struct Hit {
    double t = 0.0; // fraction of the displacement at the hit
    int side = 0;   // side of the segment's line the particle comes from (+1 left, -1 right, 0 along it)
    std::uint32_t index = 0; // index of the segment hit
    Segment segment;         // the segment hit
};

// Segments whose boxes lie within resting_distance of a point, in index order, for the resting
// contact response. More than fit here (a point where many segments meet) falls back to a scan.
struct NearSegments {
    static constexpr int capacity = 16;
    std::uint32_t index[capacity];
    int count = 0;
    bool overflow = false;

    void add(std::uint32_t k)
    {
        if (count == capacity) {
            overflow = true;
            return;
        }
        int at = count++;
        for (; at > 0 && index[at - 1] > k; --at) index[at] = index[at - 1];
        index[at] = k;
    }
};

bool box_near_point(const double* box, Vec2 p, double reach)
{
    return p.x >= box[0] - reach && p.x <= box[2] + reach && p.y >= box[1] - reach && p.y <= box[3] + reach;
}

bool box_overlaps_path(const double* box, Vec2 p, Vec2 q)
{
    return std::max(p.x, q.x) >= box[0] && std::min(p.x, q.x) <= box[2] && std::max(p.y, q.y) >= box[1] &&
           std::min(p.y, q.y) <= box[3];
}

// Where along cur -> target the segment is first touched, in floating point; exactness is not
// needed here because the final path check decides what is allowed.
double hit_fraction(Vec2 cur, Vec2 target, const Segment& s)
{
    const Vec2 d = target - cur;
    const Vec2 e = s.b - s.a;
    const double denom = cross(d, e);
    const double dd = length_squared(d);
    double t = 0.0;
    if (denom != 0.0) {
        t = cross(s.a - cur, e) / denom;
    } else if (dd > 0.0) {
        t = std::min(dot(s.a - cur, d), dot(s.b - cur, d)) / dd; // head-on along the line: nearer end
    }
    return std::clamp(t, 0.0, 1.0);
}

// One query of the broad phase for the path cur -> target (its box grown by the resting
// distance): the first segment hit (ties to the lowest index, so the visiting order does not
// matter) and the segments near `target` for the resting response. No hit means the path is clear.
bool first_hit(const Obstacles& obstacles, const ContactModel& model, Vec2 cur, Vec2 target, Vec2 reference,
               Hit& best, NearSegments& near)
{
    bool found = false;
    const auto segments = obstacles.segments();
    const auto boxes = obstacles.boxes();
    const double reach = model.resting_distance;
    near.count = 0;
    near.overflow = false;
    const Vec2 lo{std::min(cur.x, target.x) - reach, std::min(cur.y, target.y) - reach};
    const Vec2 hi{std::max(cur.x, target.x) + reach, std::max(cur.y, target.y) + reach};
    obstacles.visit_near(lo, hi, [&](std::uint32_t k) {
        const double* box = &boxes[4 * static_cast<std::size_t>(k)];
        if (box_near_point(box, target, reach)) near.add(k);
        if (!box_overlaps_path(box, cur, target)) return true;
        const Segment& s = segments[k];
        if (!predicates::segments_touch(cur, target, s.a, s.b)) return true;
        Hit hit{0.0, 0, k, s};
        if (predicates::point_on_segment(cur, s.a, s.b)) {
            if (!enters_segment(s, cur, target, reference)) return true;
            // Starting on the segment and entering it: a hit at the start, pushed back to the
            // reference's side (either side, fixed, when the reference is on the line).
            hit.side = predicates::orientation(s.a, s.b, reference);
            if (hit.side == 0) hit.side = 1;
        } else {
            hit.t = hit_fraction(cur, target, s);
            hit.side = predicates::orientation(s.a, s.b, cur);
        }
        if (!found || hit.t < best.t || (hit.t == best.t && hit.index < best.index)) {
            best = hit;
            found = true;
        }
        return true;
    });
    return found;
}

// The segments near p, for a final position the last query did not end at.
void collect_near(const Obstacles& obstacles, const ContactModel& model, Vec2 p, NearSegments& near)
{
    const auto boxes = obstacles.boxes();
    const double reach = model.resting_distance;
    near.count = 0;
    near.overflow = false;
    obstacles.visit_near({p.x - reach, p.y - reach}, {p.x + reach, p.y + reach}, [&](std::uint32_t k) {
        if (box_near_point(&boxes[4 * static_cast<std::size_t>(k)], p, reach)) near.add(k);
        return true;
    });
}

// Normal of the hit segment pointing to the side the particle comes from.
Vec2 contact_normal(const Hit& hit, Vec2 displacement)
{
    if (hit.side == 0) return -displacement / length(displacement); // head-on along the line: back off
    const Vec2 e = hit.segment.b - hit.segment.a;
    const Vec2 left = perp(e) / length(e);
    return hit.side > 0 ? left : -left;
}

// The hit point moved off the segment to the particle's side, if that move is itself clear;
// otherwise the particle stays where it is.
Vec2 pushed_off(const Obstacles& obstacles, const ContactModel& model, const Hit& hit, Vec2 cur, Vec2 h,
                Vec2 n, double scale, Vec2 reference)
{
    // The margin must exceed rounding at the coordinates' magnitude, or the point could land on the line.
    double offset = std::max(model.offset, 1e-10 * scale);
    for (int attempt = 0; attempt < 4; ++attempt, offset *= 16.0) {
        const Vec2 p = h + n * offset;
        const bool right_side =
            hit.side == 0 || predicates::orientation(hit.segment.a, hit.segment.b, p) == hit.side;
        if (right_side && path_is_clear(obstacles, cur, p, reference)) return p;
    }
    return cur;
}

// The resting response of one segment: restitution above the threshold, Coulomb friction, so the
// velocity no longer points into the segment.
Vec2 settle_on(const Segment& s, const ContactModel& model, Vec2 p, Vec2 v)
{
    const double reach = model.resting_distance;
    const Vec2 e = s.b - s.a;
    const double along = dot(p - s.a, e) / length_squared(e);
    const double t = std::clamp(along, 0.0, 1.0);
    const Vec2 away = p - (s.a + e * t);
    const double distance = length(away);
    if (distance == 0.0 || distance > reach) return v;
    // Beside the segment its own normal (the projection's rounding would tilt it); past an end the
    // direction from that end point.
    const Vec2 left = perp(e) / length(e);
    const Vec2 n = along > 0.0 && along < 1.0 ? (predicates::orientation(s.a, s.b, p) > 0 ? left : -left)
                                              : away / distance;
    const double vn = dot(v, n);
    if (vn >= 0.0) return v;
    const double restitution = -vn >= model.restitution_threshold ? model.restitution : 0.0;
    const Vec2 vt = v - n * vn;
    const double vt_len = length(vt);
    const double normal_change = -(1.0 + restitution) * vn;
    const double tangential =
        vt_len > 0.0 ? std::max(0.0, 1.0 - model.friction * normal_change / vt_len) : 0.0;
    return vt * tangential - n * (restitution * vn);
}

// Gives a particle left next to segments the resting response of each, in index order.
Vec2 settle_velocity(const Obstacles& obstacles, const ContactModel& model, Vec2 p, Vec2 v,
                     const NearSegments& near)
{
    const auto segments = obstacles.segments();
    if (near.overflow) {
        const auto boxes = obstacles.boxes();
        const auto polylines = obstacles.segment_polylines();
        for (std::size_t k = 0; k < segments.size(); ++k) {
            if (box_near_point(&boxes[4 * k], p, model.resting_distance) &&
                !obstacles.is_moving(polylines[k]))
                v = settle_on(segments[k], model, p, v);
        }
        return v;
    }
    for (int i = 0; i < near.count; ++i) v = settle_on(segments[near.index[i]], model, p, v);
    return v;
}

double magnitude(Vec2 a, Vec2 b)
{
    return std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
}

} // namespace

ParticleMove resolve_particle_move(const Obstacles& obstacles, const ContactModel& model, Vec2 from, Vec2 to,
                                   Vec2 velocity, Vec2 reference)
{
    ParticleMove move{to, velocity, 0};
    if (!std::isfinite(to.x) || !std::isfinite(to.y) || !std::isfinite(velocity.x) ||
        !std::isfinite(velocity.y)) {
        // A blown-up integration step must not teleport the particle; it stops where it was.
        return {from, {0.0, 0.0}, 0};
    }
    if (obstacles.empty()) return move;
    Vec2 cur = from;
    Vec2 target = to;
    Vec2 v = velocity;
    Hit hit;
    NearSegments near;
    bool near_target = true; // `near` holds the segments near `target`
    while (first_hit(obstacles, model, cur, target, reference, hit, near)) {
        if (move.bounces == model.max_bounces) {
            target = cur; // recursion bound reached: stop at the last clear point
            near_target = false;
            break;
        }
        ++move.bounces;
        const Vec2 d = target - cur;
        const Vec2 n = contact_normal(hit, d);
        const Vec2 h = cur + d * hit.t;

        const double vn = dot(v, n);
        const Vec2 vt = v - n * vn;
        double restitution = 0.0;
        double tangential = 1.0;
        if (vn < 0.0) {
            if (-vn >= model.restitution_threshold) restitution = model.restitution;
            // Coulomb: the tangential speed drops by friction times the normal speed change.
            const double normal_change = -(1.0 + restitution) * vn;
            const double vt_len = length(vt);
            tangential = vt_len > 0.0 ? std::max(0.0, 1.0 - model.friction * normal_change / vt_len) : 0.0;
            v = vt * tangential - n * (restitution * vn);
        }
        const Vec2 r = target - h;
        const double rn = dot(r, n);
        const Vec2 rt = r - n * rn;
        const Vec2 reflected = rt * tangential + n * (rn < 0.0 ? -restitution * rn : rn);

        cur = pushed_off(obstacles, model, hit, cur, h, n, magnitude(h, r), reference);
        target = cur + reflected;
    }
    // The paper's final check, exact here: never accept a straight path that touches a segment.
    // Without a bounce the query above already found from -> to clear.
    if (move.bounces > 0 && target != from && !path_is_clear(obstacles, from, target, reference)) {
        target = from;
        near_target = false;
    }
    if (!near_target) collect_near(obstacles, model, target, near);
    move.position = target;
    move.velocity = settle_velocity(obstacles, model, target, v, near);
    return move;
}

} // namespace meko
