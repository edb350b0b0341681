#pragma once

// Random-trajectory check of the no-tunneling guarantee, judged by CGAL's exact kernel (an oracle
// independent of the code under test). Shared by tunneling_test and tunneling_slow_test.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "meko/internal/collision.hpp"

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

} // namespace meko::test
