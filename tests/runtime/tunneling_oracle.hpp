#pragma once

// Random-trajectory check of the no-tunneling guarantee, judged by CGAL's exact kernel (an oracle
// independent of the code under test). Shared by tunneling_test and tunneling_slow_test.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "meko/internal/collision.hpp"
#include "meko/internal/moving_collision.hpp"

namespace meko::test {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
// Exact predicates on double input, cheaper than Kernel when no construction is needed.
using PredicateKernel = CGAL::Exact_predicates_inexact_constructions_kernel;

inline Kernel::Point_2 exact(Vec2 p)
{
    return {p.x, p.y};
}

inline PredicateKernel::Point_2 point(Vec2 p)
{
    return {p.x, p.y};
}

// Exactly whether p lies on the closed segment s.
inline bool on_segment(Vec2 p, const Segment& s)
{
    return PredicateKernel::Segment_2(point(s.a), point(s.b)).has_on(point(p));
}

// The start moved toward `reference` by an exact 2^-16384 of the way: far below any distance
// between double coordinates, so it stands for "infinitesimally toward the reference".
inline Kernel::Point_2 lifted_toward(Vec2 from, Vec2 reference)
{
    static const Kernel::FT epsilon = [] {
        Kernel::FT e(0.5);
        for (int k = 0; k < 14; ++k) e = e * e;
        return e;
    }();
    const Kernel::Point_2 p = exact(from);
    return p + (exact(reference) - p) * epsilon;
}

// The start-on-segment exemption alone (the oracle before the side rule): a particle on s may
// leave it in any direction that touches s only at the start, even to the far side.
inline bool path_violates_ignoring_side(Vec2 from, Vec2 to, const Segment& s)
{
    if (from == to) return false;
    const double lo_x = std::min(s.a.x, s.b.x), hi_x = std::max(s.a.x, s.b.x);
    const double lo_y = std::min(s.a.y, s.b.y), hi_y = std::max(s.a.y, s.b.y);
    if (std::max(from.x, to.x) < lo_x || std::min(from.x, to.x) > hi_x || std::max(from.y, to.y) < lo_y ||
        std::min(from.y, to.y) > hi_y)
        return false; // disjoint boxes: exact for double coordinates
    if (!CGAL::do_intersect(PredicateKernel::Segment_2(point(from), point(to)),
                            PredicateKernel::Segment_2(point(s.a), point(s.b))))
        return false;
    if (!on_segment(from, s)) return true;
    const Kernel::Segment_2 path(exact(from), exact(to));
    const Kernel::Segment_2 wall(exact(s.a), exact(s.b));
    const auto where = CGAL::intersection(path, wall);
    const auto* hit = where ? boost::get<Kernel::Point_2>(&*where) : nullptr; // CGAL 5.5: boost::variant
    return !(hit && *hit == exact(from));
}

// True when moving straight from `from` to `to` crosses or touches the obstacle segment [a, b].
// A particle starting on s belongs to the side of s that `reference` is on: it may leave s only
// if the path touches s at `from` alone and the path from the start lifted infinitesimally toward
// the reference does not touch s (the far side is reachable only past an end point). When the
// reference is on s's line any move touching s only at `from` is allowed.
inline bool path_violates(Vec2 from, Vec2 to, const Segment& s, Vec2 reference)
{
    if (path_violates_ignoring_side(from, to, s)) return true;
    if (from == to || !on_segment(from, s)) return false;
    const auto side = CGAL::orientation(point(s.a), point(s.b), point(reference));
    if (side == CGAL::COLLINEAR) return false;
    if (CGAL::orientation(point(s.a), point(s.b), point(to)) != -side) return false; // not the far side
    return CGAL::do_intersect(Kernel::Segment_2(lifted_toward(from, reference), exact(to)),
                              Kernel::Segment_2(exact(s.a), exact(s.b)));
}

// Outcome of a batch of random trajectories.
struct TunnelingReport {
    long moves = 0;               // particle moves checked
    long bounces = 0;             // reflections performed
    long violations = 0;          // moves the oracle rejects
    long starts_on_segment = 0;   // moves that start exactly on an obstacle segment
    long starts_on_corner = 0;    // of those, exactly at a segment's end point
    long old_rule_violations = 0; // moves path_violates_ignoring_side rejects
    long uncertified = 0;         // moving segments: moves whose fallback was not proven clear
    std::string first;            // description of the first violation
};

// Obstacles on a 1/8 grid (exact end points, shared corners, collinear pieces), thin walls and a
// few arbitrary segments.
inline Obstacles random_obstacles(std::mt19937_64& rng)
{
    std::uniform_int_distribution<int> grid(-12, 12);
    std::uniform_real_distribution<double> real(-1.5, 1.5);
    Obstacles obstacles;
    const auto grid_point = [&] { return Vec2{grid(rng) / 8.0, grid(rng) / 8.0}; };
    for (int k = 0; k < 3; ++k) {
        std::vector<Vec2> polyline;
        const int points = 2 + static_cast<int>(rng() % 4);
        for (int p = 0; p < points; ++p) polyline.push_back(grid_point());
        polyline.erase(std::unique(polyline.begin(), polyline.end()), polyline.end());
        if (polyline.size() >= 2) obstacles.add_polyline(polyline);
    }
    const Vec2 a{real(rng), real(rng)};
    const Vec2 b{real(rng), real(rng)};
    const Vec2 arbitrary[] = {a, b, {b.x + real(rng) * 0.1, b.y + real(rng)}};
    obstacles.add_polyline(arbitrary);
    return obstacles;
}

// A start point: free, on a grid point, exactly at an end point, on a segment, or a hair off one.
inline Vec2 random_start(std::mt19937_64& rng, const Obstacles& obstacles)
{
    std::uniform_real_distribution<double> real(-1.5, 1.5);
    std::uniform_int_distribution<int> grid(-12, 12);
    const auto& segments = obstacles.segments();
    const Segment& s = segments[rng() % segments.size()];
    switch (rng() % 6) {
    case 0: return {grid(rng) / 8.0, grid(rng) / 8.0};
    case 1: return rng() % 2 ? s.a : s.b;
    case 2: return (s.a + s.b) * 0.5;
    case 3: {
        const double t = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
        return s.a + (s.b - s.a) * t; // on the segment up to rounding: either side, or exactly on it
    }
    case 4: {
        const Vec2 m = (s.a + s.b) * 0.5;
        return {std::nextafter(m.x, real(rng) * 10.0), std::nextafter(m.y, real(rng) * 10.0)};
    }
    default: return {real(rng), real(rng)};
    }
}

// A target: any direction at speeds from 1e-12 to 1e4 (thousands of obstacle lengths per step),
// or aimed exactly at or through an end point, or onto a segment.
inline Vec2 random_target(std::mt19937_64& rng, const Obstacles& obstacles, Vec2 from)
{
    const auto& segments = obstacles.segments();
    const Segment& s = segments[rng() % segments.size()];
    std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
    switch (rng() % 5) {
    case 0: return rng() % 2 ? s.a : s.b;                // ends exactly at a corner
    case 1: return (rng() % 2 ? s.a : s.b) * 2.0 - from; // grazes through a corner
    case 2: return (s.a + s.b) * 0.5;                    // ends on a segment
    default: {
        const double speed = std::pow(10.0, std::uniform_real_distribution<double>(-12.0, 4.0)(rng));
        const double a = angle(rng);
        return from + Vec2{std::cos(a), std::sin(a)} * speed;
    }
    }
}

// The point deciding the side of a particle that starts exactly on a segment (a body's centre):
// usually a free point, sometimes a grid point (often on a segment's line) or the start itself
// (no side known).
inline Vec2 random_reference(std::mt19937_64& rng, Vec2 from)
{
    std::uniform_real_distribution<double> real(-1.5, 1.5);
    std::uniform_int_distribution<int> grid(-12, 12);
    switch (rng() % 8) {
    case 0: return {grid(rng) / 8.0, grid(rng) / 8.0};
    case 1: return from;
    default: return {real(rng), real(rng)};
    }
}

// A start exactly on a segment: an end point (shared corners included), the midpoint or a
// quarter point (exact for the grid segments).
inline Vec2 random_start_on_segment(std::mt19937_64& rng, const Obstacles& obstacles)
{
    const auto& segments = obstacles.segments();
    for (;;) {
        const Segment& s = segments[rng() % segments.size()];
        Vec2 p;
        switch (rng() % 4) {
        case 0: p = s.a; break;
        case 1: p = s.b; break;
        case 2: p = (s.a + s.b) * 0.5; break;
        default: p = s.a + (s.b - s.a) * 0.25; break;
        }
        if (on_segment(p, s)) return p;
    }
}

// Checks one move against every segment; records the first violation.
inline void check_move(TunnelingReport& report, const Obstacles& obstacles, Vec2 from, Vec2 to,
                       Vec2 reference, const ParticleMove& move, long trajectory, int index)
{
    ++report.moves;
    for (const Segment& s : obstacles.segments()) {
        if (on_segment(from, s)) {
            ++report.starts_on_segment;
            if (from == s.a || from == s.b) ++report.starts_on_corner;
            break;
        }
    }
    report.bounces += move.bounces;
    bool bad = !std::isfinite(move.position.x) || !std::isfinite(move.position.y);
    bool old_bad = bad;
    for (const Segment& s : obstacles.segments()) {
        bad = bad || path_violates(from, move.position, s, reference);
        old_bad = old_bad || path_violates_ignoring_side(from, move.position, s);
    }
    report.old_rule_violations += old_bad;
    if (bad && report.violations++ == 0) {
        char line[320];
        std::snprintf(line, sizeof line,
                      "trajectory %ld move %d: (%.17g, %.17g) -> (%.17g, %.17g) reference (%.17g, %.17g) "
                      "ended at (%.17g, %.17g)",
                      trajectory, index, from.x, from.y, to.x, to.y, reference.x, reference.y,
                      move.position.x, move.position.y);
        report.first = line;
    }
}

inline ContactModel trajectory_model(long t)
{
    ContactModel model;
    model.restitution = (t % 3 == 0) ? 1.0 : (t % 3 == 1 ? 0.0 : 0.5);
    model.friction = (t % 2 == 0) ? 0.0 : 0.7;
    return model;
}

// Runs `trajectories` chains of a few moves each; a chain continues from where the last move ended.
// Each chain has a reference point (its body's centre) deciding the side of starts on segments.
// With resolve = false particles ignore obstacles, which shows that the oracle does catch crossings.
inline TunnelingReport run_random_trajectories(std::uint64_t seed, long trajectories,
                                               int moves_per_trajectory, int obstacle_sets,
                                               bool resolve = true)
{
    std::mt19937_64 rng(seed);
    TunnelingReport report;
    std::vector<Obstacles> worlds;
    for (int k = 0; k < obstacle_sets; ++k) worlds.push_back(random_obstacles(rng));
    for (long t = 0; t < trajectories; ++t) {
        const Obstacles& obstacles = worlds[static_cast<std::size_t>(t % obstacle_sets)];
        const ContactModel model = trajectory_model(t);
        Vec2 from = random_start(rng, obstacles);
        const Vec2 reference = random_reference(rng, from);
        for (int m = 0; m < moves_per_trajectory; ++m) {
            const Vec2 to = random_target(rng, obstacles, from);
            const double dt = 1.0 / 60.0;
            const ParticleMove move =
                resolve ? resolve_particle_move(obstacles, model, from, to, (to - from) / dt, reference)
                        : ParticleMove{to, (to - from) / dt, 0};
            check_move(report, obstacles, from, to, reference, move, t, m);
            from = move.position;
        }
    }
    return report;
}

// `moves` single moves that all start exactly on a segment (at corners a good part of the time),
// each with its own reference point, in every direction and at every speed.
inline TunnelingReport run_on_segment_starts(std::uint64_t seed, long moves, int obstacle_sets,
                                             bool resolve = true)
{
    std::mt19937_64 rng(seed);
    TunnelingReport report;
    std::vector<Obstacles> worlds;
    for (int k = 0; k < obstacle_sets; ++k) worlds.push_back(random_obstacles(rng));
    for (long t = 0; t < moves; ++t) {
        const Obstacles& obstacles = worlds[static_cast<std::size_t>(t % obstacle_sets)];
        const ContactModel model = trajectory_model(t);
        const Vec2 from = random_start_on_segment(rng, obstacles);
        const Vec2 reference = random_reference(rng, from);
        const Vec2 to = random_target(rng, obstacles, from);
        const double dt = 1.0 / 60.0;
        const ParticleMove move =
            resolve ? resolve_particle_move(obstacles, model, from, to, (to - from) / dt, reference)
                    : ParticleMove{to, (to - from) / dt, 0};
        check_move(report, obstacles, from, to, reference, move, t, 0);
    }
    return report;
}

// ---- Moving segments ----------------------------------------------------------------------------
// The exact oracle for a particle moving straight from `from` to `to` against a segment whose end
// points move linearly (MovingSegment), in rational arithmetic: with w = p - a, u = b - a, v = b - p,
// contact at t is f(t) = cross(u, w) = 0 with k(t) = -dot(w, v) <= 0, both quadratics in t. Roots
// of f are x + y sqrt(D) with rational x, y, D; the sign of k there is that of alpha + beta sqrt(D),
// decided by comparing squares.

using Rational = CGAL::Exact_rational;

struct RationalVec {
    Rational x, y;
};

inline RationalVec rational(Vec2 p)
{
    return {Rational(p.x), Rational(p.y)};
}

inline RationalVec operator-(const RationalVec& a, const RationalVec& b)
{
    return {a.x - b.x, a.y - b.y};
}

inline Rational rational_cross(const RationalVec& a, const RationalVec& b)
{
    return a.x * b.y - a.y * b.x;
}

inline Rational rational_dot(const RationalVec& a, const RationalVec& b)
{
    return a.x * b.x + a.y * b.y;
}

// c0 + c1 t + c2 t^2.
struct Quadratic {
    Rational c0, c1, c2;
    Rational at(const Rational& t) const { return c0 + (c1 + c2 * t) * t; }
    bool zero() const { return CGAL::is_zero(c0) && CGAL::is_zero(c1) && CGAL::is_zero(c2); }
};

// The sign of alpha + beta sqrt(d), d >= 0.
inline int sign_with_root(const Rational& alpha, const Rational& beta, const Rational& d)
{
    const int sa = CGAL::sign(alpha), sb = CGAL::is_zero(d) ? 0 : CGAL::sign(beta);
    if (sb == 0) return sa;
    if (sa == 0) return sb;
    if (sa == sb) return sa;
    const int squares = CGAL::sign(alpha * alpha - beta * beta * d); // |alpha| vs |beta| sqrt(d)
    return sa > 0 ? squares : -squares;
}

// Whether k <= 0 somewhere on [0, 1], or on (0, 1] when open_at_zero.
inline bool somewhere_nonpositive(const Quadratic& k, bool open_at_zero)
{
    if (CGAL::sign(k.at(Rational(1))) <= 0) return true;
    if (!CGAL::is_zero(k.c2)) {
        const Rational vertex = -k.c1 / (Rational(2) * k.c2);
        if (CGAL::sign(vertex) > 0 && vertex < Rational(1) && CGAL::sign(k.at(vertex)) <= 0) return true;
    }
    const int s0 = CGAL::sign(k.c0);
    if (!open_at_zero) return s0 <= 0;
    if (s0 != 0) return s0 < 0;
    const int s1 = CGAL::sign(k.c1);
    return s1 != 0 ? s1 < 0 : CGAL::sign(k.c2) <= 0;
}

// Whether f = 0 and k <= 0 at some t in [0, 1] (in (0, 1] when open_at_zero).
inline bool contact_exists(const Quadratic& f, const Quadratic& k, bool open_at_zero)
{
    if (f.zero()) return somewhere_nonpositive(k, open_at_zero);
    // Roots x + y sqrt(d) (y = 0 for a rational root).
    struct Root {
        Rational x, y, d;
    };
    std::vector<Root> roots;
    if (CGAL::is_zero(f.c2)) {
        if (!CGAL::is_zero(f.c1)) roots.push_back({-f.c0 / f.c1, Rational(0), Rational(0)});
    } else {
        const Rational d = f.c1 * f.c1 - Rational(4) * f.c2 * f.c0;
        const Rational x = -f.c1 / (Rational(2) * f.c2);
        const Rational y = Rational(1) / (Rational(2) * f.c2);
        if (CGAL::sign(d) == 0) roots.push_back({x, Rational(0), Rational(0)});
        if (CGAL::sign(d) > 0) {
            roots.push_back({x, y, d});
            roots.push_back({x, -y, d});
        }
    }
    for (const Root& r : roots) {
        const int above_zero = sign_with_root(r.x, r.y, r.d);
        if (above_zero < 0 || (open_at_zero && above_zero == 0)) continue;
        if (sign_with_root(r.x - Rational(1), r.y, r.d) > 0) continue;
        // k(r) with r^2 = x^2 + y^2 d + 2 x y sqrt(d).
        const Rational alpha = k.c0 + k.c1 * r.x + k.c2 * (r.x * r.x + r.y * r.y * r.d);
        const Rational beta = k.c1 * r.y + Rational(2) * k.c2 * r.x * r.y;
        if (sign_with_root(alpha, beta, r.d) <= 0) return true;
    }
    return false;
}

// f and k of the move against s (see above).
inline void moving_quadratics(Vec2 from, Vec2 to, const MovingSegment& s, Quadratic& f, Quadratic& k)
{
    const RationalVec u0 = rational(s.from.b) - rational(s.from.a), u1 = rational(s.to.b) - rational(s.to.a);
    const RationalVec w0 = rational(from) - rational(s.from.a), w1 = rational(to) - rational(s.to.a);
    const RationalVec v0 = rational(s.from.b) - rational(from), v1 = rational(s.to.b) - rational(to);
    const RationalVec du = u1 - u0, dw = w1 - w0, dv = v1 - v0;
    f = {rational_cross(u0, w0), rational_cross(u0, dw) + rational_cross(du, w0), rational_cross(du, dw)};
    k = {-rational_dot(w0, v0), -(rational_dot(w0, dv) + rational_dot(dw, v0)), -rational_dot(dw, dv)};
}

// True when the move touches the moving segment at some t in [0, 1]. A particle starting exactly
// on the segment may leave it: the move then violates only by touching it at some t in (0, 1], or
// by leaving straight into the segment's far side from `reference` (while between its ends; leaving
// past an end is free). With `reference` on the segment's line any side is allowed. A particle
// riding an end point exactly is allowed, as one staying put on a static segment.
inline bool moving_path_violates(Vec2 from, Vec2 to, const MovingSegment& s, Vec2 reference)
{
    // Riding an end point exactly: it stays where it started relative to the segment (a particle
    // staying put on a static one), never crossing it.
    if ((from == s.from.a && to == s.to.a) || (from == s.from.b && to == s.to.b)) return false;
    Quadratic f, k;
    moving_quadratics(from, to, s, f, k);
    if (!on_segment(from, s.from)) return contact_exists(f, k, false);
    const Quadratic h{f.c1, f.c2, Rational(0)}; // f(t) = t h(t): f(0) = 0
    if (contact_exists(h, k, true)) return true;
    const auto side = CGAL::orientation(point(s.from.a), point(s.from.b), point(reference));
    if (side == CGAL::COLLINEAR) return false;
    const int k0 = CGAL::sign(k.c0);
    const int k_after = k0 != 0 ? k0 : (CGAL::sign(k.c1) != 0 ? CGAL::sign(k.c1) : CGAL::sign(k.c2));
    if (k_after > 0) return false; // past an end point
    const int h_after = CGAL::sign(h.c0) != 0 ? CGAL::sign(h.c0) : CGAL::sign(h.c1);
    return h_after == -static_cast<int>(side);
}

// Moving obstacles for the random trajectories: polylines on a 1/8 grid and an arbitrary one, each
// with its own motion per move.
struct MovingWorld {
    std::vector<std::vector<Vec2>> polylines;
};

inline MovingWorld random_moving_world(std::mt19937_64& rng)
{
    const Obstacles obstacles = random_obstacles(rng);
    MovingWorld world;
    const auto segments = obstacles.segments();
    const auto owners = obstacles.segment_polylines();
    for (std::size_t k = 0; k < segments.size(); ++k) {
        if (k == 0 || owners[k] != owners[k - 1]) world.polylines.push_back({segments[k].a});
        world.polylines.back().push_back(segments[k].b);
    }
    return world;
}

// A polyline's motion for one move: still, translated (by a dyadic step, so grid points stay exact,
// or by any amount at speeds up to 10 obstacle lengths per move), rotated about a point (up to
// max_turn rad), or both.
inline RigidStep random_motion(std::mt19937_64& rng, const std::vector<Vec2>& points, double max_turn)
{
    std::uniform_real_distribution<double> real(-1.5, 1.5);
    std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
    RigidStep step;
    const Vec2 pivot = rng() % 2 ? points[rng() % points.size()] : Vec2{real(rng), real(rng)};
    step.from_origin = step.to_origin = pivot;
    const auto kind = rng() % 6;
    if (kind == 0) return step;
    if (kind == 1) {
        std::uniform_int_distribution<int> grid(-8, 8);
        step.to_origin = pivot + Vec2{grid(rng) / 64.0, grid(rng) / 64.0};
        return step;
    }
    if (kind != 2) {
        const double speed = std::pow(10.0, std::uniform_real_distribution<double>(-12.0, 1.0)(rng));
        const double a = angle(rng);
        step.to_origin = pivot + Vec2{std::cos(a), std::sin(a)} * speed;
    }
    if (kind >= 2 && kind != 3) {
        const double turn = std::uniform_real_distribution<double>(-max_turn, max_turn)(rng);
        step.cos_turn = std::cos(turn);
        step.sin_turn = std::sin(turn);
    }
    return step;
}

// The move's MovingObstacles: every polyline from `world` to its moved copy `next`, all by one rigid
// motion (one kinematic body; obstacles moving apart from each other could crush a particle between
// them, which no response can resolve).
inline MovingObstacles moving_obstacles(std::mt19937_64& rng, const MovingWorld& world, MovingWorld& next,
                                        double duration, double max_turn)
{
    MovingObstacles moving;
    moving.duration = duration;
    next.polylines.clear();
    const RigidStep motion = random_motion(rng, world.polylines[rng() % world.polylines.size()], max_turn);
    for (const std::vector<Vec2>& points : world.polylines) {
        moving.motions.push_back(motion);
        std::vector<Vec2> moved;
        for (const Vec2 p : points) moved.push_back(motion.apply(p));
        for (std::size_t k = 0; k + 1 < points.size(); ++k)
            moving.add({{points[k], points[k + 1]}, {moved[k], moved[k + 1]}});
        next.polylines.push_back(std::move(moved));
    }
    return moving;
}

// A start: exactly on a segment at the start of the move (an end point, or the midpoint or quarter
// point when exact), a hair off one, or free.
inline Vec2 random_moving_start(std::mt19937_64& rng, const MovingObstacles& moving)
{
    std::uniform_real_distribution<double> real(-1.5, 1.5);
    const Segment& s = moving.segments[rng() % moving.segments.size()].from;
    switch (rng() % 6) {
    case 0: return rng() % 2 ? s.a : s.b;
    case 1: {
        const Vec2 p = s.a + (s.b - s.a) * (rng() % 2 ? 0.5 : 0.25);
        return p; // exactly on it for grid segments, a hair off otherwise
    }
    case 2: {
        const double t = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
        return s.a + (s.b - s.a) * t;
    }
    case 3: {
        const Vec2 m = (s.a + s.b) * 0.5;
        return {std::nextafter(m.x, real(rng) * 10.0), std::nextafter(m.y, real(rng) * 10.0)};
    }
    default: return {real(rng), real(rng)};
    }
}

// A target: still, carried by the polyline's motion, onto a segment or its end at the end of the
// move, through an end point, or any direction at speeds from 1e-12 to 1e2 per move.
inline Vec2 random_moving_target(std::mt19937_64& rng, const MovingObstacles& moving, Vec2 from)
{
    const std::size_t k = rng() % moving.segments.size();
    const Segment& s = moving.segments[k].to;
    std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
    switch (rng() % 7) {
    case 0: return from;
    case 1: return moving.motions[moving.polylines[k]].apply(from);
    case 2: return rng() % 2 ? s.a : s.b;
    case 3: return (s.a + s.b) * 0.5;
    case 4: return (rng() % 2 ? s.a : s.b) * 2.0 - from;
    default: {
        const double speed = std::pow(10.0, std::uniform_real_distribution<double>(-12.0, 2.0)(rng));
        const double a = angle(rng);
        return from + Vec2{std::cos(a), std::sin(a)} * speed;
    }
    }
}

// Checks one move against every moving segment; records the first violation. A move whose
// fallback could not be certified counts as a violation too.
inline void check_moving_move(TunnelingReport& report, const MovingObstacles& moving, Vec2 from, Vec2 to,
                              Vec2 reference, const MovingMove& move, long trajectory, int index)
{
    ++report.moves;
    for (const MovingSegment& s : moving.segments) {
        if (on_segment(from, s.from)) {
            ++report.starts_on_segment;
            if (from == s.from.a || from == s.from.b) ++report.starts_on_corner;
            break;
        }
    }
    report.bounces += move.bounces;
    report.uncertified += !move.certified;
    bool bad = !move.certified || !std::isfinite(move.position.x) || !std::isfinite(move.position.y);
    for (const MovingSegment& s : moving.segments)
        bad = bad || moving_path_violates(from, move.position, s, reference);
    if (bad && report.violations++ == 0) {
        char line[400];
        std::snprintf(line, sizeof line,
                      "trajectory %ld move %d: (%.17g, %.17g) -> (%.17g, %.17g) reference (%.17g, %.17g) "
                      "ended at (%.17g, %.17g)%s",
                      trajectory, index, from.x, from.y, to.x, to.y, reference.x, reference.y,
                      move.position.x, move.position.y, move.certified ? "" : " (uncertified)");
        report.first = line;
    }
}

// Chains of moves against moving polylines (translating, rotating, both, still); a chain goes on
// from where the last move ended, the polylines from where they were moved. With resolve = false
// particles ignore the obstacles, which shows that the oracle catches crossings.
inline TunnelingReport run_moving_trajectories(std::uint64_t seed, long trajectories,
                                               int moves_per_trajectory, int obstacle_sets,
                                               bool resolve = true, double max_turn = 0.1)
{
    std::mt19937_64 rng(seed);
    TunnelingReport report;
    std::vector<MovingWorld> worlds;
    for (int k = 0; k < obstacle_sets; ++k) worlds.push_back(random_moving_world(rng));
    const double dt = 1.0 / 60.0;
    for (long t = 0; t < trajectories; ++t) {
        MovingWorld world = worlds[static_cast<std::size_t>(t % obstacle_sets)];
        MovingWorld next;
        const ContactModel model = trajectory_model(t);
        MovingObstacles moving = moving_obstacles(rng, world, next, dt, max_turn);
        Vec2 from = random_moving_start(rng, moving);
        const Vec2 reference = random_reference(rng, from);
        for (int m = 0; m < moves_per_trajectory; ++m) {
            if (m > 0) {
                world = next;
                moving = moving_obstacles(rng, world, next, dt, max_turn);
            }
            const Vec2 to = random_moving_target(rng, moving, from);
            const MovingMove move =
                resolve ? resolve_moving_contact(moving, model, from, to, (to - from) / dt, reference)
                        : MovingMove{to, (to - from) / dt};
            check_moving_move(report, moving, from, to, reference, move, t, m);
            from = move.position;
        }
    }
    return report;
}

// Single moves that all start exactly on a moving segment (an end point, or an exact interior
// point of a grid segment), each with its own reference point.
inline TunnelingReport run_moving_on_segment_starts(std::uint64_t seed, long moves, int obstacle_sets,
                                                    bool resolve = true, double max_turn = 0.1)
{
    std::mt19937_64 rng(seed);
    TunnelingReport report;
    std::vector<MovingWorld> worlds;
    for (int k = 0; k < obstacle_sets; ++k) worlds.push_back(random_moving_world(rng));
    const double dt = 1.0 / 60.0;
    for (long t = 0; t < moves; ++t) {
        const MovingWorld& world = worlds[static_cast<std::size_t>(t % obstacle_sets)];
        MovingWorld next;
        const ContactModel model = trajectory_model(t);
        const MovingObstacles moving = moving_obstacles(rng, world, next, dt, max_turn);
        Vec2 from;
        for (;;) {
            const Segment& s = moving.segments[rng() % moving.segments.size()].from;
            const int pick = static_cast<int>(rng() % 4);
            from = pick == 0 ? s.a : pick == 1 ? s.b : s.a + (s.b - s.a) * (pick == 2 ? 0.5 : 0.25);
            if (on_segment(from, s)) break;
        }
        const Vec2 reference = random_reference(rng, from);
        const Vec2 to = random_moving_target(rng, moving, from);
        const MovingMove move =
            resolve ? resolve_moving_contact(moving, model, from, to, (to - from) / dt, reference)
                    : MovingMove{to, (to - from) / dt};
        check_moving_move(report, moving, from, to, reference, move, t, 0);
    }
    return report;
}

} // namespace meko::test
