#include "outline_repair.hpp"

#include <cmath>
#include <cstddef>
#include <optional>

#include "meko/meshgen/hull_check.hpp"
#include "outline_geometry.hpp"

namespace meko::import {
namespace {

using meshgen::HullProblem;
using meshgen::HullProblemKind;

// The vertices first, first + 1, ..., last of a closed outline, wrapping past its end.
Outline loop(const Outline& outline, std::size_t first, std::size_t last)
{
    const std::size_t n = outline.size();
    Outline part;
    for (std::size_t k = first % n;; k = (k + 1) % n) {
        part.push_back(outline[k]);
        if (k == last % n) break;
    }
    return part;
}

// Where edge `i` meets edge `j` (the lines' intersection), or nothing when they are parallel.
std::optional<Vec2> meeting_point(const Outline& outline, std::size_t i, std::size_t j)
{
    const std::size_t n = outline.size();
    const Vec2 a = outline[i];
    const Vec2 b = outline[(i + 1) % n];
    const Vec2 c = outline[j];
    const Vec2 d = outline[(j + 1) % n];
    const double denominator = cross(b - a, d - c);
    if (denominator == 0.0) return std::nullopt;
    const double t = cross(c - a, d - c) / denominator;
    return a + (b - a) * t;
}

// The loop with `point` put first.
Outline starting_at(std::optional<Vec2> point, Outline loop)
{
    if (point) loop.insert(loop.begin(), *point);
    return loop;
}

// The larger by area of two loops, and the area of the other.
struct Split {
    Outline kept;
    double dropped_area = 0.0;
};

Split larger(Outline one, Outline other)
{
    const double a = std::abs(signed_area(one));
    const double b = std::abs(signed_area(other));
    return a >= b ? Split{std::move(one), b} : Split{std::move(other), a};
}

Outline without_vertex(Outline outline, std::size_t vertex)
{
    outline.erase(outline.begin() + static_cast<std::ptrdiff_t>(vertex));
    return outline;
}

// The outline with `problem` mended, or nothing when splitting cannot mend it.
std::optional<Split> mended(const Outline& outline, const HullProblem& problem)
{
    const auto& v = problem.vertices;
    const auto& e = problem.edges;
    const std::size_t n = outline.size();
    switch (problem.kind) {
    case HullProblemKind::duplicate_vertex: // vertices v0 < v1 coincide: each side keeps one of them
        return larger(loop(outline, v.at(0), v.at(1) - 1), loop(outline, v.at(1), v.at(0) + n - 1));
    case HullProblemKind::zero_length_edge: return Split{without_vertex(outline, v.at(1))};
    case HullProblemKind::overlapping_edges: {
        // The vertex the two edges share is the tip of a spike.
        const std::size_t tip = e.at(0) + 1 == e.at(1) ? e.at(1) : (e.at(1) + 1) % n;
        return Split{without_vertex(outline, tip)};
    }
    case HullProblemKind::crossing_edges:
    case HullProblemKind::touching_edges: { // edges e0 < e1: the sides run between them, from where they meet
        const std::optional<Vec2> x = meeting_point(outline, e.at(0), e.at(1));
        return larger(starting_at(x, loop(outline, e.at(0) + 1, e.at(1))),
                      starting_at(x, loop(outline, e.at(1) + 1, e.at(0))));
    }
    case HullProblemKind::near_touch: // vertex v near edge e: both sides keep v
        return larger(loop(outline, v.at(0), e.at(0)), loop(outline, e.at(0) + 1, v.at(0)));
    default: return std::nullopt;
    }
}

} // namespace

Repair repaired(Outline outline)
{
    Repair repair;
    for (std::size_t budget = outline.size(); budget > 0 && outline.size() >= 3; --budget) {
        const meshgen::HullReport report = meshgen::check_hull(outline, 1);
        if (report.valid()) break;
        std::optional<Split> next = mended(outline, report.problems.front());
        if (!next || next->kept.size() < 3 || next->kept.size() >= outline.size()) break;
        if (next->dropped_area > 0.0) {
            ++repair.pieces_dropped;
            repair.area_dropped += next->dropped_area;
        }
        outline = std::move(next->kept);
    }
    repair.outline = std::move(outline);
    return repair;
}

} // namespace meko::import
