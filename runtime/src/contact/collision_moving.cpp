// Particles against moving segments (meko/internal/moving_collision.hpp). The particle p(t) and the
// segment's end points a(t), b(t) are linear in t over the step, so with w = p - a, u = b - a and
// v = b - p (all linear in t)
//     f(t) = cross(u(t), w(t))      (twice the signed area: zero when p is on the line)
//     k(t) = -dot(w(t), v(t))       (= dot(a - p, b - p): <= 0 when p is between a and b on it)
// are quadratics, and contact at t is f(t) = 0 and k(t) <= 0. In Bernstein form on [0, 1] a
// product of two linear vectors x(t) = (1-t) x0 + t x1, y(t) likewise has the coefficients
//     [x0 * y0, (x0 * y1 + x1 * y0) / 2, x1 * y1]
// and a quadratic whose coefficients all have one strict sign has that sign on the whole interval
// (convex hull). De Casteljau's halving gives the coefficients on each half, so the test proves an
// interval clear when f's coefficients have one strict sign or k's are all positive, beyond a
// rigorous bound on the rounding, and halves the others up to a fixed depth.

#include <algorithm>
#include <cmath>

#include "contact/orientation_filter.hpp"
#include "meko/internal/moving_collision.hpp"

namespace meko {

void MovingObstacles::clear()
{
    segments.clear();
    boxes.clear();
    polylines.clear();
    motions.clear();
}

void MovingObstacles::add(const MovingSegment& s)
{
    segments.push_back(s);
    const double xs[] = {s.from.a.x, s.from.b.x, s.to.a.x, s.to.b.x};
    const double ys[] = {s.from.a.y, s.from.b.y, s.to.a.y, s.to.b.y};
    boxes.insert(boxes.end(), {*std::min_element(xs, xs + 4), *std::min_element(ys, ys + 4),
                               *std::max_element(xs, xs + 4), *std::max_element(ys, ys + 4)});
    polylines.push_back(static_cast<std::uint32_t>(motions.size() - 1));
}

namespace {

constexpr int max_depth = 40; // halvings: intervals down to 2^-40 of the step

// Bound on the error of every coefficient, in units of u m^2 (u = 2^-53 the unit roundoff, m the
// largest coordinate of the difference vectors): at most about 21 from the differences and
// products, and 2 * 2.1 per halving (two rounded sums of values at most 2.1 m^2), 189 in all.
constexpr double error_units = 512.0;

// The sign the interval's coefficients prove (+1, -1; 0 when they do not). `first` and `last`, when
// not 2, are the exact signs of the first and last coefficients (the values at t = 0 and t = 1).
int proven_sign(const double (&c)[3], double error, int first, int last)
{
    const auto sign = [error](double v) { return v > error ? 1 : (v < -error ? -1 : 0); };
    const int s0 = first != 2 ? first : sign(c[0]);
    const int s1 = sign(c[1]);
    const int s2 = last != 2 ? last : sign(c[2]);
    return s0 != 0 && s0 == s1 && s1 == s2 ? s0 : 0;
}

void halve(const double (&c)[3], double (&left)[3], double (&right)[3])
{
    const double m01 = 0.5 * (c[0] + c[1]);
    const double m12 = 0.5 * (c[1] + c[2]);
    const double mid = 0.5 * (m01 + m12);
    left[0] = c[0];
    left[1] = m01;
    left[2] = mid;
    right[0] = mid;
    right[1] = m12;
    right[2] = c[2];
}

struct Interval {
    double f[3];
    double k[3];
    double lo, hi;
    int depth;
};

double abs_max(std::initializer_list<Vec2> vs)
{
    double m = 0.0;
    for (const Vec2 v : vs) m = std::max({m, std::abs(v.x), std::abs(v.y)});
    return m;
}

} // namespace

MovingTouch moving_segment_touch(const MovingSegment& s, Vec2 from, Vec2 to, Vec2 reference)
{
    MovingTouch touch;
    // Riding an end point exactly (it moves on the same straight line): it stays where it started
    // relative to the segment, the analogue of a particle staying put on a static one.
    if ((from == s.from.a && to == s.to.a) || (from == s.from.b && to == s.to.b)) return touch;
    const bool on_start = predicates::point_on_segment(from, s.from.a, s.from.b);
    const int start_side = predicates::orientation(s.from.a, s.from.b, from);
    const int end_side = predicates::orientation(s.to.a, s.to.b, to);
    int required = 0; // the sign f must keep (0: any)
    if (on_start) {
        required = predicates::orientation(s.from.a, s.from.b, reference);
        touch.side = required != 0 ? required : 1;
    } else {
        touch.side = start_side != 0 ? start_side
                                     : (predicates::orientation(s.from.a, s.from.b, reference) >= 0 ? 1 : -1);
    }
    if (predicates::point_on_segment(to, s.to.a, s.to.b)) {
        touch.touches = true; // ends on it; the search below may find an earlier touch
        touch.t = 1.0;
    }
    const Vec2 u0 = s.from.b - s.from.a, u1 = s.to.b - s.to.a;
    const Vec2 w0 = from - s.from.a, w1 = to - s.to.a;
    const Vec2 v0 = s.from.b - from, v1 = s.to.b - to;
    const double m = abs_max({u0, u1, w0, w1, v0, v1});
    // Outside this range the bound could underflow or the coefficients overflow: undecided.
    if (!(m > 0x1p-450 && m < 0x1p500)) {
        touch.touches = true;
        touch.t = 0.0;
        return touch;
    }
    const double error = error_units * 0x1p-53 * m * m;
    Interval root;
    root.lo = 0.0;
    root.hi = 1.0;
    root.depth = 0;
    const double f01 = cross(u0, w1) + cross(u1, w0);
    if (on_start) {
        // f(0) = 0 exactly: f(t) = t h(t), h linear with h(0) = f01 and h(1) = f(1); h's
        // coefficients raised to degree 2.
        root.f[0] = f01;
        root.f[2] = cross(u1, w1);
        root.f[1] = 0.5 * (root.f[0] + root.f[2]);
    } else {
        root.f[0] = cross(u0, w0);
        root.f[1] = 0.5 * f01;
        root.f[2] = cross(u1, w1);
    }
    root.k[0] = -dot(w0, v0);
    root.k[1] = -0.5 * (dot(w0, v1) + dot(w1, v0));
    root.k[2] = -dot(w1, v1);
    const int first_sign = on_start ? 2 : start_side; // the exact sign of f at t = 0
    Interval stack[max_depth + 2];
    int size = 0;
    stack[size++] = root;
    while (size > 0) {
        const Interval node = stack[--size];
        const int fs =
            proven_sign(node.f, error, node.lo == 0.0 ? first_sign : 2, node.hi == 1.0 ? end_side : 2);
        if (fs != 0 && (required == 0 || fs == required)) continue;
        if (proven_sign(node.k, error, 2, 2) > 0) continue;
        if (node.depth == max_depth) {
            touch.touches = true;
            touch.t = node.lo;
            return touch;
        }
        Interval left, right;
        halve(node.f, left.f, right.f);
        halve(node.k, left.k, right.k);
        const double mid = 0.5 * (node.lo + node.hi);
        left.lo = node.lo;
        left.hi = right.lo = mid;
        right.hi = node.hi;
        left.depth = right.depth = node.depth + 1;
        stack[size++] = right;
        stack[size++] = left; // the earlier half first
    }
    return touch;
}

namespace {

bool box_overlaps_path(const double* box, Vec2 p, Vec2 q)
{
    return std::max(p.x, q.x) >= box[0] && std::min(p.x, q.x) <= box[2] && std::max(p.y, q.y) >= box[1] &&
           std::min(p.y, q.y) <= box[3];
}

struct FirstTouch {
    bool found = false;
    std::uint32_t index = 0;
    MovingTouch touch;
};

// The segment touched first (ties to the lowest index).
FirstTouch first_touch(const MovingObstacles& moving, Vec2 from, Vec2 to, Vec2 reference)
{
    FirstTouch best;
    for (std::size_t k = 0; k < moving.segments.size(); ++k) {
        if (!box_overlaps_path(&moving.boxes[4 * k], from, to)) continue;
        const MovingTouch touch = moving_segment_touch(moving.segments[k], from, to, reference);
        if (!touch.touches) continue;
        if (!best.found || touch.t < best.touch.t) {
            best.found = true;
            best.index = static_cast<std::uint32_t>(k);
            best.touch = touch;
        }
    }
    return best;
}

Vec2 lerp(Vec2 a, Vec2 b, double t)
{
    return a + (b - a) * t;
}

// The unit normal of e on `side` (+1: left), or zero for a zero-length e.
Vec2 side_normal(Vec2 e, int side)
{
    const double len = length(e);
    if (!(len > 0.0)) return {};
    const Vec2 left = perp(e) / len;
    return side > 0 ? left : -left;
}

double magnitude(Vec2 a, Vec2 b)
{
    return std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
}

// Restitution and Coulomb friction on velocity `v` (relative to the surface) against normal n;
// returns the tangential factor and sets the restitution used.
Vec2 respond(const ContactModel& model, Vec2 v, Vec2 n, double& tangential, double& restitution)
{
    const double vn = dot(v, n);
    tangential = 1.0;
    restitution = 0.0;
    if (vn >= 0.0) return v;
    if (-vn >= model.restitution_threshold) restitution = model.restitution;
    const Vec2 vt = v - n * vn;
    const double vt_len = length(vt);
    const double normal_change = -(1.0 + restitution) * vn;
    tangential = vt_len > 0.0 ? std::max(0.0, 1.0 - model.friction * normal_change / vt_len) : 0.0;
    return vt * tangential - n * (restitution * vn);
}

// The resting response against moving segment s at the end of the step, relative to the velocity of
// the segment's point nearest p.
Vec2 settle_on_moving(const MovingSegment& s, const ContactModel& model, double duration, Vec2 p, Vec2 v)
{
    const Vec2 e = s.to.b - s.to.a;
    const double e2 = length_squared(e);
    if (!(e2 > 0.0)) return v;
    const double along = dot(p - s.to.a, e) / e2;
    const double t = std::clamp(along, 0.0, 1.0);
    const Vec2 away = p - (s.to.a + e * t);
    const double distance = length(away);
    if (distance == 0.0 || distance > model.resting_distance) return v;
    const Vec2 left = perp(e) / std::sqrt(e2);
    const Vec2 n = along > 0.0 && along < 1.0
                       ? (predicates::orientation(s.to.a, s.to.b, p) > 0 ? left : -left)
                       : away / distance;
    const Vec2 start = lerp(s.from.a, s.from.b, t);
    const Vec2 end = lerp(s.to.a, s.to.b, t);
    const Vec2 vs = (end - start) / duration;
    double tangential = 1.0, restitution = 0.0;
    return vs + respond(model, v - vs, n, tangential, restitution);
}

Vec2 settle_moving(const MovingObstacles& moving, const ContactModel& model, Vec2 p, Vec2 v)
{
    const double reach = model.resting_distance;
    for (std::size_t k = 0; k < moving.segments.size(); ++k) {
        const double* box = &moving.boxes[4 * k];
        if (p.x < box[0] - reach || p.x > box[2] + reach || p.y < box[1] - reach || p.y > box[3] + reach)
            continue;
        v = settle_on_moving(moving.segments[k], model, moving.duration, p, v);
    }
    return v;
}

} // namespace

bool moving_path_is_clear(const MovingObstacles& moving, Vec2 from, Vec2 to, Vec2 reference)
{
    for (std::size_t k = 0; k < moving.segments.size(); ++k) {
        if (!box_overlaps_path(&moving.boxes[4 * k], from, to)) continue;
        if (moving_segment_touch(moving.segments[k], from, to, reference).touches) return false;
    }
    return true;
}

MovingMove resolve_moving_contact(const MovingObstacles& moving, const ContactModel& model, Vec2 from,
                                  Vec2 to, Vec2 velocity, Vec2 reference)
{
    MovingMove move{to, velocity};
    if (!std::isfinite(to.x) || !std::isfinite(to.y) || !std::isfinite(velocity.x) ||
        !std::isfinite(velocity.y)) {
        to = from; // a blown-up step: treated as staying, then carried if something moves into it
        velocity = {};
    }
    Vec2 target = to;
    Vec2 v = velocity;
    std::uint32_t first_segment = 0;
    int first_side = 0;
    for (;;) {
        const FirstTouch hit = first_touch(moving, from, target, reference);
        if (!hit.found) {
            move.position = target;
            move.velocity = settle_moving(moving, model, target, v);
            return move;
        }
        if (move.bounces == 0) {
            first_segment = hit.index;
            first_side = hit.touch.side;
        }
        if (move.bounces == model.max_bounces) break;
        ++move.bounces;
        const MovingSegment& s = moving.segments[hit.index];
        const double t = hit.touch.t;
        const Vec2 a = lerp(s.from.a, s.to.a, t);
        const Vec2 e = lerp(s.from.b, s.to.b, t) - a;
        const Vec2 p = lerp(from, target, t);
        const double e2 = length_squared(e);
        const double along = e2 > 0.0 ? std::clamp(dot(p - a, e) / e2, 0.0, 1.0) : 0.0;
        // The segment's point at `along`, at the start, at the touch and at the end of the step.
        const Vec2 start = lerp(s.from.a, s.from.b, along);
        const Vec2 end = lerp(s.to.a, s.to.b, along);
        const Vec2 now = lerp(start, end, t);
        const Vec2 n = side_normal(e, hit.touch.side);
        const Vec2 n_end = side_normal(s.to.b - s.to.a, hit.touch.side);
        if (n == Vec2{} || n_end == Vec2{}) break; // collapsed to a point: carried
        const Vec2 vs = (end - start) / moving.duration;
        double tangential = 1.0, restitution = 0.0;
        v = vs + respond(model, v - vs, n, tangential, restitution);
        // The rest of the move relative to the segment's point, with the same response.
        const Vec2 r = (target - p) - (end - now);
        const double rn = dot(r, n_end);
        const Vec2 rt = r - n_end * rn;
        const Vec2 reflected = rt * tangential + n_end * (rn < 0.0 ? -restitution * rn : rn);
        const double offset = std::max(model.offset, 1e-10 * magnitude(end, r));
        target = end + n_end * offset + reflected;
    }
    // Carried by the polyline first met, from where the particle started, then pushed off. The
    // carried path plus an offset o that grows linearly to its end keeps the sign of cross(u0, o)
    // at the start and of cross(u0, R^-1 o) at the end against each segment (R the step's turn):
    // o = R^(1/2) q for a q well inside the allowed side of every segment the particle starts on
    // (the bisector of their inward normals), or of the first segment's normal.
    const RigidStep& motion = moving.motions[moving.polylines[first_segment]];
    const Vec2 carried = motion.apply(from);
    const double half = 0.5 * std::atan2(motion.sin_turn, motion.cos_turn);
    const double c = std::cos(half), sn = std::sin(half);
    const auto half_turned = [&](Vec2 q) {
        const double len = length(q);
        if (!(len > 0.0)) return Vec2{};
        q = q / len;
        return Vec2{c * q.x - sn * q.y, sn * q.x + c * q.y};
    };
    // The segments the carried path touches or starts on, and the sides kept of them: the allowed
    // directions are a cone, the intersection of their half-planes through the start. Its bisector
    // is the bisector of its two extreme rays (each along one of the lines); the sum of the normals
    // can lie outside it when three or more lines meet.
    constexpr int max_sides = 8;
    Vec2 normals[max_sides], lines[max_sides];
    int sides = 0;
    Vec2 inward;
    for (std::size_t k = 0; k < moving.segments.size(); ++k) {
        const MovingSegment& segment = moving.segments[k];
        if (!box_overlaps_path(&moving.boxes[4 * k], from, carried)) continue;
        const Segment& start = segment.from;
        const bool on = predicates::point_on_segment(from, start.a, start.b);
        // Every segment it starts on counts too: leaving one at an end point to its far side is
        // free, but the test cannot prove it (the span quadratic is zero there).
        if (!on && !moving_segment_touch(segment, from, carried, reference).touches) continue;
        const int side = predicates::orientation(start.a, start.b, on ? reference : from);
        const Vec2 normal = side_normal(start.b - start.a, side);
        if (side == 0 || normal == Vec2{}) continue;
        inward += normal;
        if (sides < max_sides) {
            normals[sides] = normal;
            lines[sides++] = perp(normal);
        }
    }
    Vec2 bisector;
    if (sides > 1) {
        double widest = 2.0;
        Vec2 extreme[2 * max_sides];
        int count = 0;
        for (int i = 0; i < sides; ++i) {
            for (const Vec2 ray : {lines[i], -lines[i]}) {
                bool inside = true;
                for (int j = 0; j < sides && inside; ++j) inside = j == i || dot(normals[j], ray) > 0.0;
                if (inside) extreme[count++] = ray;
            }
        }
        for (int i = 0; i < count; ++i) {
            for (int j = i + 1; j < count; ++j) {
                if (dot(extreme[i], extreme[j]) < widest) {
                    widest = dot(extreme[i], extreme[j]);
                    bisector = extreme[i] + extreme[j];
                }
            }
        }
    }
    const Vec2 first_normal = side_normal(
        moving.segments[first_segment].from.b - moving.segments[first_segment].from.a, first_side);
    const Vec2 directions[] = {half_turned(bisector), half_turned(inward), half_turned(first_normal),
                               half_turned(reference - from)};
    double offset = std::max(model.offset, 1e-10 * magnitude(carried, carried));
    move.carried = true;
    move.velocity = (carried - from) / moving.duration;
    move.position = carried;
    if (moving_path_is_clear(moving, from, carried, reference)) return move;
    for (int attempt = 0; attempt < 8; ++attempt, offset *= 16.0) {
        for (const Vec2 direction : directions) {
            if (direction == Vec2{}) continue;
            move.position = carried + direction * offset;
            if (moving_path_is_clear(moving, from, move.position, reference)) return move;
        }
    }
    // At the tip of a wedge narrower than the turn no straight move keeps both sides: one starting
    // exactly on an end point rides it.
    const MovingSegment& met = moving.segments[first_segment];
    for (const auto& [start, end] : {std::pair{met.from.a, met.to.a}, std::pair{met.from.b, met.to.b}}) {
        if (from != start) continue;
        move.position = end;
        move.velocity = (end - start) / moving.duration;
        if (moving_path_is_clear(moving, from, end, reference)) return move;
    }
    move.position = carried;
    move.certified = false;
    return move;
}

} // namespace meko
