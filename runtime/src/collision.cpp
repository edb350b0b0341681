#include <algorithm>
#include <cmath>
#include <limits>

#include "meko/collision.hpp"

namespace meko {
namespace {

// The first segment the displacement cur -> target touches.
struct Hit {
    double t = 0.0;  // fraction of the displacement at the hit
    int side = 0;    // side of the segment's line the particle comes from (+1 left, -1 right, 0 along it)
    Segment segment; // the segment hit
};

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

bool first_hit(const Obstacles& obstacles, Vec2 cur, Vec2 target, Hit& best)
{
    bool found = false;
    const auto segments = obstacles.segments();
    const auto boxes = obstacles.boxes();
    for (std::size_t k = 0; k < segments.size(); ++k) {
        if (!box_overlaps_path(&boxes[4 * k], cur, target)) continue;
        const Segment& s = segments[k];
        if (!segments_touch(cur, target, s.a, s.b)) continue;
        Hit hit{0.0, 0, s};
        if (point_on_segment(cur, s.a, s.b)) {
            const int to_side = orientation(s.a, s.b, target);
            if (to_side == 0) continue; // sliding along the segment's own line never crosses it
            // A particle exactly on a segment is taken to come from the side it is not moving to.
            hit.side = -to_side;
        } else {
            hit.t = hit_fraction(cur, target, s);
            hit.side = orientation(s.a, s.b, cur);
        }
        if (!found || hit.t < best.t) {
            best = hit;
            found = true;
        }
    }
    return found;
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
                Vec2 n, double scale)
{
    // The margin must exceed rounding at the coordinates' magnitude, or the point could land on the line.
    double offset = std::max(model.offset, 1e-10 * scale);
    for (int attempt = 0; attempt < 4; ++attempt, offset *= 16.0) {
        const Vec2 p = h + n * offset;
        const bool right_side = hit.side == 0 || orientation(hit.segment.a, hit.segment.b, p) == hit.side;
        if (right_side && path_is_clear(obstacles, cur, p)) return p;
    }
    return cur;
}

// Gives a particle left next to a segment the same velocity response as a bounce (restitution above
// the threshold, Coulomb friction), so its velocity no longer points into the segment.
Vec2 settle_velocity(const Obstacles& obstacles, const ContactModel& model, Vec2 p, Vec2 v)
{
    const auto segments = obstacles.segments();
    const auto boxes = obstacles.boxes();
    const double reach = model.resting_distance;
    for (std::size_t k = 0; k < segments.size(); ++k) {
        const double* box = &boxes[4 * k];
        if (p.x < box[0] - reach || p.x > box[2] + reach || p.y < box[1] - reach || p.y > box[3] + reach)
            continue;
        const Segment& s = segments[k];
        const Vec2 e = s.b - s.a;
        const double along = dot(p - s.a, e) / length_squared(e);
        const double t = std::clamp(along, 0.0, 1.0);
        const Vec2 away = p - (s.a + e * t);
        const double distance = length(away);
        if (distance == 0.0 || distance > reach) continue;
        // Beside the segment its own normal (the projection's rounding would tilt it); past an
        // end the direction from that end point.
        const Vec2 left = perp(e) / length(e);
        const Vec2 n =
            along > 0.0 && along < 1.0 ? (orientation(s.a, s.b, p) > 0 ? left : -left) : away / distance;
        const double vn = dot(v, n);
        if (vn >= 0.0) continue;
        const double restitution = -vn >= model.restitution_threshold ? model.settings.restitution : 0.0;
        const Vec2 vt = v - n * vn;
        const double vt_len = length(vt);
        const double normal_change = -(1.0 + restitution) * vn;
        const double tangential =
            vt_len > 0.0 ? std::max(0.0, 1.0 - model.settings.friction * normal_change / vt_len) : 0.0;
        v = vt * tangential - n * (restitution * vn);
    }
    return v;
}

double magnitude(Vec2 a, Vec2 b)
{
    return std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
}

} // namespace

ParticleMove resolve_particle_move(const Obstacles& obstacles, const ContactModel& model, Vec2 from, Vec2 to,
                                   Vec2 velocity)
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
    while (first_hit(obstacles, cur, target, hit)) {
        if (move.bounces == model.max_bounces) {
            target = cur; // recursion bound reached: stop at the last clear point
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
            if (-vn >= model.restitution_threshold) restitution = model.settings.restitution;
            // Coulomb: the tangential speed drops by friction times the normal speed change.
            const double normal_change = -(1.0 + restitution) * vn;
            const double vt_len = length(vt);
            tangential =
                vt_len > 0.0 ? std::max(0.0, 1.0 - model.settings.friction * normal_change / vt_len) : 0.0;
            v = vt * tangential - n * (restitution * vn);
        }
        const Vec2 r = target - h;
        const double rn = dot(r, n);
        const Vec2 rt = r - n * rn;
        const Vec2 reflected = rt * tangential + n * (rn < 0.0 ? -restitution * rn : rn);

        cur = pushed_off(obstacles, model, hit, cur, h, n, magnitude(h, r));
        target = cur + reflected;
    }
    // The paper's final check, exact here: never accept a straight path that touches a segment.
    if (target != from && !path_is_clear(obstacles, from, target)) target = from;
    move.position = target;
    move.velocity = settle_velocity(obstacles, model, target, v);
    return move;
}

} // namespace meko
