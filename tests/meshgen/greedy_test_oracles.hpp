#pragma once

// Independent oracles for the greedy spring mesh tests: exact CGAL checks of a mesh, a naive
// reference greedy, the constrained Delaunay minimum angle, and random simple polygons.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <list>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "../../meshgen/src/spring_mesh.hpp"

namespace greedy_test {

using meko::SpringKind;
using meko::Vec2;
using meko::meshgen::MeshSpring;
using meko::meshgen::SpringMesh;

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

inline Epick::Point_2 ipoint(Vec2 p)
{
    return {p.x, p.y};
}
inline Epeck::Point_2 xpoint(Vec2 p)
{
    return {p.x, p.y};
}

// The polygon in exact arithmetic.
inline CGAL::Polygon_2<Epeck> exact_polygon(std::span<const Vec2> hull)
{
    CGAL::Polygon_2<Epeck> polygon;
    for (Vec2 p : hull) polygon.push_back(xpoint(p));
    return polygon;
}

// Whether two springs conflict: they cross or touch anywhere except at a shared end particle, or
// they overlap along a line.
inline bool springs_conflict(std::span<const Vec2> p, MeshSpring s, MeshSpring t)
{
    const Epick::Segment_2 a(ipoint(p[s.i]), ipoint(p[s.j]));
    const Epick::Segment_2 b(ipoint(p[t.i]), ipoint(p[t.j]));
    std::uint32_t shared = 0;
    std::uint32_t s_other = 0;
    std::uint32_t t_other = 0;
    int shared_count = 0;
    for (std::uint32_t x : {s.i, s.j})
        for (std::uint32_t y : {t.i, t.j})
            if (x == y) {
                shared = x;
                s_other = x == s.i ? s.j : s.i;
                t_other = y == t.i ? t.j : t.i;
                ++shared_count;
            }
    if (shared_count == 2) return true; // the same spring twice
    if (shared_count == 1) {
        const auto o = ipoint(p[shared]);
        if (CGAL::orientation(o, ipoint(p[s_other]), ipoint(p[t_other])) != CGAL::COLLINEAR) return false;
        // Collinear from a shared end: they overlap unless they point in opposite directions.
        return !CGAL::collinear_are_ordered_along_line(ipoint(p[s_other]), o, ipoint(p[t_other]));
    }
    return CGAL::do_intersect(a, b);
}

// Whether particle k lies on the open segment of spring s.
inline bool passes_through(std::span<const Vec2> p, MeshSpring s, std::uint32_t k)
{
    if (k == s.i || k == s.j) return false;
    return Epick::Segment_2(ipoint(p[s.i]), ipoint(p[s.j])).has_on(ipoint(p[k]));
}

// Exact side of the polygon the spring's midpoint is on.
inline CGAL::Bounded_side midpoint_side(const CGAL::Polygon_2<Epeck>& polygon, std::span<const Vec2> p,
                                        MeshSpring s)
{
    return polygon.bounded_side(CGAL::midpoint(xpoint(p[s.i]), xpoint(p[s.j])));
}

// Checks a greedy mesh of `hull` with exact predicates: layout, hull springs first, no crossing,
// kinds by the midpoint's side of the polygon, and fill triangles covering exactly the polygon.
inline void expect_valid_mesh(std::span<const Vec2> hull, const SpringMesh& mesh)
{
    const auto n = static_cast<std::uint32_t>(hull.size());
    ASSERT_EQ(mesh.hull_count, n);
    ASSERT_EQ(mesh.positions.size(), hull.size());
    for (std::uint32_t k = 0; k < n; ++k) ASSERT_EQ(mesh.positions[k], hull[k]);
    ASSERT_GE(mesh.springs.size(), hull.size());
    for (std::uint32_t k = 0; k < n; ++k) {
        EXPECT_EQ(mesh.springs[k].i, k);
        EXPECT_EQ(mesh.springs[k].j, (k + 1) % n);
        EXPECT_EQ(mesh.springs[k].kind, SpringKind::hull);
    }
    const auto polygon = exact_polygon(hull);
    for (std::size_t a = 0; a < mesh.springs.size(); ++a) {
        const MeshSpring s = mesh.springs[a];
        ASSERT_LT(s.i, n);
        ASSERT_LT(s.j, n);
        ASSERT_NE(s.i, s.j);
        for (std::uint32_t k = 0; k < n; ++k)
            EXPECT_FALSE(passes_through(hull, s, k)) << "spring " << a << " through " << k;
        for (std::size_t b = a + 1; b < mesh.springs.size(); ++b)
            EXPECT_FALSE(springs_conflict(hull, s, mesh.springs[b])) << "springs " << a << " and " << b;
        if (a < n) continue;
        const CGAL::Bounded_side side = midpoint_side(polygon, hull, s);
        EXPECT_NE(side, CGAL::ON_BOUNDARY) << "spring " << a;
        EXPECT_EQ(s.kind, side == CGAL::ON_BOUNDED_SIDE ? SpringKind::internal : SpringKind::external)
            << "spring " << a;
    }
    ASSERT_EQ(mesh.triangles.size(), hull.size() - 2);
    Epeck::FT area = 0;
    std::set<std::vector<std::uint32_t>> seen;
    for (const auto& t : mesh.triangles) {
        ASSERT_LT(t.a, n);
        ASSERT_LT(t.b, n);
        ASSERT_LT(t.c, n);
        const auto pa = xpoint(hull[t.a]);
        const auto pb = xpoint(hull[t.b]);
        const auto pc = xpoint(hull[t.c]);
        EXPECT_EQ(CGAL::orientation(pa, pb, pc), CGAL::LEFT_TURN) << t.a << " " << t.b << " " << t.c;
        area += CGAL::area(pa, pb, pc);
        std::vector<std::uint32_t> key{t.a, t.b, t.c};
        std::sort(key.begin(), key.end());
        EXPECT_TRUE(seen.insert(key).second) << "repeated triangle";
        EXPECT_EQ(polygon.bounded_side(CGAL::centroid(pa, pb, pc)), CGAL::ON_BOUNDED_SIDE);
        const Epick::Triangle_2 triangle(ipoint(hull[t.a]), ipoint(hull[t.b]), ipoint(hull[t.c]));
        for (std::uint32_t k = 0; k < n; ++k)
            EXPECT_NE(triangle.bounded_side(ipoint(hull[k])), CGAL::ON_BOUNDED_SIDE)
                << "particle " << k << " in a triangle";
        // Its sides are springs or fill diagonals that cross no spring.
        for (auto [u, v] : {std::pair{t.a, t.b}, std::pair{t.b, t.c}, std::pair{t.c, t.a}}) {
            const MeshSpring side{std::min(u, v), std::max(u, v), SpringKind::internal};
            for (const MeshSpring& s : mesh.springs) {
                const bool same = std::min(s.i, s.j) == side.i && std::max(s.i, s.j) == side.j;
                if (!same) {
                    EXPECT_FALSE(springs_conflict(hull, side, s));
                }
            }
        }
    }
    EXPECT_EQ(area, polygon.area());
}

// Fill triangles whose sides are all hull or internal springs: the interior was fully triangulated.
inline bool triangles_are_spring_faces(const SpringMesh& mesh)
{
    std::set<std::pair<std::uint32_t, std::uint32_t>> springs;
    for (const MeshSpring& s : mesh.springs)
        if (s.kind != SpringKind::external) springs.insert({std::min(s.i, s.j), std::max(s.i, s.j)});
    for (const auto& t : mesh.triangles)
        for (auto [u, v] : {std::pair{t.a, t.b}, std::pair{t.b, t.c}, std::pair{t.c, t.a}})
            if (!springs.count({std::min(u, v), std::max(u, v)})) return false;
    return true;
}

inline std::size_t count_kind(const SpringMesh& mesh, SpringKind kind)
{
    return static_cast<std::size_t>(std::count_if(mesh.springs.begin(), mesh.springs.end(),
                                                  [kind](const MeshSpring& s) { return s.kind == kind; }));
}

// The unsigned angle between two directions in degrees, written out again with the
// implementation's arithmetic (the largest-angle tie-break compares these).
inline double angle_deg(Vec2 u, Vec2 v)
{
    return std::atan2(std::abs(cross(u, v)), dot(u, v)) * (180.0 / std::numbers::pi);
}

// The monotone stand-in for the angle that greedy ranks candidates by, written out again:
// sin / (sin + cos) of the angle below 90 degrees, 2 - sin / (sin - cos) above (identical
// arithmetic to the implementation, so that exact ties break the same way).
inline double pseudo_angle(Vec2 u, Vec2 v)
{
    const double s = std::abs(cross(u, v));
    const double c = dot(u, v);
    return c >= 0.0 ? s / (s + c) : 2.0 - s / (s - c);
}

inline double pseudo_angle_of_deg(double degrees)
{
    const double radians = degrees * (std::numbers::pi / 180.0);
    return pseudo_angle({1.0, 0.0}, {std::cos(radians), std::sin(radians)});
}

// The angle swept from direction u to direction v counter-clockwise, in [0, 360), written out
// again with the unsigned angle formula so that the parts of a sector match bit for bit.
inline double ccw_sweep_deg(Vec2 centre, Vec2 from, Vec2 to)
{
    const double unsigned_deg = angle_deg(from - centre, to - centre);
    const auto turn = CGAL::orientation(ipoint(centre), ipoint(from), ipoint(to));
    return turn == CGAL::RIGHT_TURN ? 360.0 - unsigned_deg : unsigned_deg;
}

// A candidate's angles against the springs at its two particles: the smallest (the paper's
// criterion, as pseudo_angle) and the largest part of a sector it splits (the paper's secondary
// goal, degrees).
struct CandidateAngles {
    double min = 360.0;
    double max = 0.0;
};

// The pair the paper's rule picks next given `springs` (hull springs first), or std::nullopt when
// no pair crosses no spring: the largest minimum angle; among equal ones (with `secondary`) the
// smallest largest angle; then the smallest (i, j). Exact predicates, every angle recomputed.
inline std::optional<std::pair<MeshSpring, CandidateAngles>>
naive_choice(std::span<const Vec2> hull, std::span<const MeshSpring> springs, bool secondary)
{
    const auto n = static_cast<std::uint32_t>(hull.size());
    // At `at`: the nearest spring in angle, and the sector between the nearest springs
    // counter-clockwise and clockwise of the direction, split into two parts.
    const auto angles_at = [&](std::uint32_t at, std::uint32_t towards, CandidateAngles& out) {
        double ccw = 360.0;
        double cw = 360.0;
        for (const MeshSpring& s : springs) {
            if (s.i != at && s.j != at) continue;
            const std::uint32_t other = s.i == at ? s.j : s.i;
            out.min = std::min(out.min, pseudo_angle(hull[towards] - hull[at], hull[other] - hull[at]));
            ccw = std::min(ccw, ccw_sweep_deg(hull[at], hull[towards], hull[other]));
            cw = std::min(cw, ccw_sweep_deg(hull[at], hull[other], hull[towards]));
        }
        out.max = std::max({out.max, ccw, cw});
    };
    const auto allowed = [&](MeshSpring c) {
        for (std::uint32_t k = 0; k < n; ++k)
            if (passes_through(hull, c, k)) return false;
        for (const MeshSpring& s : springs)
            if (springs_conflict(hull, c, s)) return false;
        return true;
    };
    std::optional<std::pair<MeshSpring, CandidateAngles>> best;
    for (std::uint32_t i = 0; i < n; ++i) {
        for (std::uint32_t j = i + 1; j < n; ++j) {
            const MeshSpring c{i, j, SpringKind::internal};
            if (!allowed(c)) continue;
            CandidateAngles a;
            angles_at(i, j, a);
            angles_at(j, i, a);
            if (!best || a.min > best->second.min ||
                (secondary && a.min == best->second.min && a.max < best->second.max))
                best = {c, a};
        }
    }
    return best;
}

// The source paper's section 5 (docs/paper.md) done literally, one naive_choice per step.
inline std::vector<MeshSpring> naive_greedy_springs(std::span<const Vec2> hull, double min_angle_deg)
{
    const auto n = static_cast<std::uint32_t>(hull.size());
    std::vector<MeshSpring> springs;
    for (std::uint32_t k = 0; k < n; ++k) springs.push_back({k, (k + 1) % n, SpringKind::hull});
    const auto polygon = exact_polygon(hull);
    for (;;) {
        const auto choice = naive_choice(hull, springs, true);
        if (!choice || choice->second.min < pseudo_angle_of_deg(min_angle_deg)) break;
        MeshSpring best = choice->first;
        best.kind = midpoint_side(polygon, hull, best) == CGAL::ON_BOUNDED_SIDE ? SpringKind::internal
                                                                                : SpringKind::external;
        springs.push_back(best);
    }
    return springs;
}

// The minimum angle of `candidate` against `springs` at its two particles, as the paper defines it
// (as pseudo_angle).
inline double min_pseudo_angle_against(std::span<const Vec2> hull, std::span<const MeshSpring> springs,
                                       MeshSpring candidate)
{
    double best = 360.0;
    for (const MeshSpring& s : springs) {
        for (auto [at, towards] :
             {std::pair{candidate.i, candidate.j}, std::pair{candidate.j, candidate.i}}) {
            if (s.i != at && s.j != at) continue;
            const std::uint32_t other = s.i == at ? s.j : s.i;
            best = std::min(best, pseudo_angle(hull[towards] - hull[at], hull[other] - hull[at]));
        }
    }
    return best;
}

// When the first spring greedy adds to `hull` is decided by the secondary criterion (several
// candidates share the largest minimum angle and the one with the smallest largest angle is not
// the first of them in (i, j) order), that spring; std::nullopt otherwise.
inline std::optional<MeshSpring> first_choice_decided_by_largest_angle(std::span<const Vec2> hull)
{
    const auto n = static_cast<std::uint32_t>(hull.size());
    std::vector<MeshSpring> springs;
    for (std::uint32_t k = 0; k < n; ++k) springs.push_back({k, (k + 1) % n, SpringKind::hull});
    const auto with = naive_choice(hull, springs, true);
    const auto without = naive_choice(hull, springs, false);
    if (!with || (with->first.i == without->first.i && with->first.j == without->first.j))
        return std::nullopt;
    return with->first;
}

// Smallest corner angle of triangle abc in degrees.
inline double triangle_min_angle_deg(Vec2 a, Vec2 b, Vec2 c)
{
    return std::min({angle_deg(b - a, c - a), angle_deg(c - b, a - b), angle_deg(a - c, b - c)});
}

// Smallest fill-triangle angle of a mesh, degrees.
inline double mesh_min_triangle_angle_deg(const SpringMesh& mesh)
{
    double best = 180.0;
    for (const auto& t : mesh.triangles)
        best = std::min(
            best, triangle_min_angle_deg(mesh.positions[t.a], mesh.positions[t.b], mesh.positions[t.c]));
    return best;
}

// Smallest triangle angle of CGAL's constrained Delaunay triangulation of the polygon's interior
// (faces marked inside by nesting level across the constraints), degrees.
inline double cdt_min_angle_deg(std::span<const Vec2> hull)
{
    using Vb = CGAL::Triangulation_vertex_base_2<Epick>;
    using Fbi = CGAL::Triangulation_face_base_with_info_2<int, Epick>;
    using Fb = CGAL::Constrained_triangulation_face_base_2<Epick, Fbi>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
    using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Epick, Tds, CGAL::Exact_predicates_tag>;
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> vertices;
    for (Vec2 p : hull) vertices.push_back(cdt.insert(ipoint(p)));
    for (std::size_t k = 0; k < hull.size(); ++k)
        cdt.insert_constraint(vertices[k], vertices[(k + 1) % hull.size()]);
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
    std::list<std::pair<Cdt::Face_handle, int>> queue{{cdt.infinite_face(), 0}};
    while (!queue.empty()) {
        auto [face, level] = queue.front();
        queue.pop_front();
        if (face->info() != -1) continue;
        face->info() = level;
        for (int e = 0; e < 3; ++e) {
            const auto next = face->neighbor(e);
            if (next->info() == -1)
                queue.push_back({next, cdt.is_constrained({face, e}) ? level + 1 : level});
        }
    }
    double best = 180.0;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (f->info() % 2 == 0) continue;
        const auto corner = [&](int k) {
            const auto& p = f->vertex(k)->point();
            return Vec2{p.x(), p.y()};
        };
        best = std::min(best, triangle_min_angle_deg(corner(0), corner(1), corner(2)));
    }
    return best;
}

// Whether the polygon is simple (exactly): distinct vertices, no touching or crossing edges, no
// fold-back at a vertex, non-zero area.
inline bool is_simple(std::span<const Vec2> p)
{
    const std::size_t n = p.size();
    if (n < 3) return false;
    std::set<std::pair<double, double>> distinct;
    for (Vec2 q : p) distinct.insert({q.x, q.y});
    if (distinct.size() != n) return false;
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            const MeshSpring s{static_cast<std::uint32_t>(a), static_cast<std::uint32_t>((a + 1) % n),
                               SpringKind::hull};
            const MeshSpring t{static_cast<std::uint32_t>(b), static_cast<std::uint32_t>((b + 1) % n),
                               SpringKind::hull};
            if (springs_conflict(p, s, t)) return false;
        }
    }
    return exact_polygon(p).area() != 0;
}

// A counter-clockwise copy of a simple polygon.
inline std::vector<Vec2> counter_clockwise(std::vector<Vec2> p)
{
    if (exact_polygon(p).area() < 0) std::reverse(p.begin(), p.end());
    return p;
}

// A random simple counter-clockwise polygon with n vertices: random points (on a small integer grid
// when `grid`, which makes collinear particles common) untangled by 2-opt moves.
inline std::vector<Vec2> random_simple_polygon(std::mt19937& rng, std::size_t n, bool grid)
{
    for (;;) {
        std::vector<Vec2> p;
        std::set<std::pair<double, double>> used;
        const int side = std::max(4, static_cast<int>(std::sqrt(static_cast<double>(n)) * 2.0));
        std::uniform_int_distribution<int> cell(0, side - 1);
        std::uniform_real_distribution<double> coord(-1.0, 1.0);
        while (p.size() < n) {
            const Vec2 q = grid ? Vec2{static_cast<double>(cell(rng)), static_cast<double>(cell(rng))}
                                : Vec2{coord(rng), coord(rng)};
            if (used.insert({q.x, q.y}).second) p.push_back(q);
        }
        // Each pass reverses the path between every crossing pair of edges it meets (a 2-opt move
        // shortens the tour, so this ends); a bounded number of passes, then start afresh.
        for (std::size_t pass = 0; pass < 4 * n; ++pass) {
            bool changed = false;
            for (std::size_t a = 0; a < n; ++a) {
                for (std::size_t b = a + 2; b < n; ++b) {
                    if (a == 0 && b == n - 1) continue;
                    const Epick::Segment_2 s(ipoint(p[a]), ipoint(p[a + 1]));
                    const Epick::Segment_2 t(ipoint(p[b]), ipoint(p[(b + 1) % n]));
                    if (!CGAL::do_intersect(s, t)) continue;
                    std::reverse(p.begin() + static_cast<std::ptrdiff_t>(a + 1),
                                 p.begin() + static_cast<std::ptrdiff_t>(b + 1));
                    changed = true;
                }
            }
            if (!changed) break;
        }
        if (is_simple(p)) return counter_clockwise(p);
    }
}

// A random star-shaped counter-clockwise polygon around the origin.
inline std::vector<Vec2> random_star_polygon(std::mt19937& rng, std::size_t n)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> angles;
    for (std::size_t k = 0; k < n; ++k) angles.push_back(unit(rng) * 2.0 * std::numbers::pi);
    std::sort(angles.begin(), angles.end());
    std::vector<Vec2> p;
    for (double a : angles) {
        const double r = 0.3 + 0.7 * unit(rng);
        p.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return p;
}

// A regular polygon with n vertices on the unit circle, counter-clockwise.
inline std::vector<Vec2> regular_polygon(std::size_t n)
{
    std::vector<Vec2> p;
    for (std::size_t k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
        p.push_back({std::cos(a), std::sin(a)});
    }
    return p;
}

// The paper's shapes and a few more, counter-clockwise, with their names.
inline std::vector<std::pair<std::string, std::vector<Vec2>>> paper_shapes()
{
    std::vector<Vec2> star;
    for (int k = 0; k < 10; ++k) {
        const double a = std::numbers::pi / 2.0 + std::numbers::pi * k / 5.0;
        const double r = k % 2 == 0 ? 1.0 : 0.4;
        star.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return {
        {"triangle", {{0, 0}, {2, 0}, {1, 1.7}}},
        {"square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}},
        {"square-with-side-particles", {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}},
        {"plus",
         {{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3}, {1, 2}, {0, 2}, {0, 1}, {1, 1}}},
        {"horseshoe", {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}},
        {"star", star},
        {"letter-c", {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {4, 3}, {4, 4}, {0, 4}}},
        {"comb",
         {{0, 0},
          {7, 0},
          {7, 3},
          {6, 3},
          {6, 1},
          {5, 1},
          {5, 3},
          {4, 3},
          {4, 1},
          {3, 1},
          {3, 3},
          {2, 3},
          {2, 1},
          {1, 1},
          {1, 3},
          {0, 3}}},
        {"circle-32", regular_polygon(32)},
    };
}

} // namespace greedy_test
