#include "meko/internal/shape_keeping.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "meko/internal/collision.hpp"
#include "meko/internal/parabola.hpp"

namespace meko {
namespace {

std::uint64_t pair_key(std::uint32_t i, std::uint32_t j)
{
    if (i > j) std::swap(i, j);
    return (std::uint64_t{i} << 32) | j;
}

Vec2 next_point(std::span<const Vec2> points, std::size_t k)
{
    return points[k + 1 == points.size() ? 0 : k + 1];
}

// Relative length change below which a spring counts as at rest length: rounding in positions
// must not make one spring the sole carrier of the whole area error.
constexpr double rest_tolerance = 1e-9;

bool is_stretched(double chord, double rest)
{
    return chord - rest > rest_tolerance * rest;
}

bool is_compressed(double chord, double rest)
{
    return rest - chord > rest_tolerance * rest;
}

// A spring shrunk to (almost) nothing cannot hold area, however much it is compressed.
bool holds_area(double chord, double rest)
{
    return chord > rest_tolerance * rest;
}

// The steepest a bend may leave its chord: a parabola of height h over a chord c leaves it at
// atan(4 h / c), and it lies inside the triangle of its chord and its two end tangents. h <= c
// (76 degrees): a spring squashed to a micrometre gets a micrometre-sized bend, not the kilometre
// the paper's share of the area would ask for, while ordinary squashes (an octagon at 80% of its
// size needs h = c / 2) keep the paper's distribution.
constexpr double max_bend_per_chord = 1.0;
// At a corner, the two bends meeting there on the same side stay inside disjoint wedges when each
// takes less than half the corner's angle on that side (0.45: the slack covers the drawn outline's
// s^2 / (s^2 - 1) scale, 1.016 at 8 segments).
constexpr double corner_share = 0.45;
constexpr double two_pi = 6.283185307179586;

// The angle of the hull's inside at point `at` (between its edges to `before` and `after`), in
// [0, 2 pi).
double inside_angle(Vec2 before, Vec2 at, Vec2 after)
{
    const Vec2 out = after - at;
    const Vec2 back = before - at;
    const double angle = std::atan2(cross(out, back), dot(out, back));
    return angle < 0.0 ? angle + two_pi : angle;
}

// The nearest hull point before point k (or after it, step = n - 1 or 1) at another position: a
// collapsed spring has no direction, the corner is made by the springs beside it. Itself when
// every point is there.
Vec2 neighbour(std::span<const Vec2> points, std::size_t k, std::size_t step)
{
    const std::size_t n = points.size();
    for (std::size_t i = (k + step) % n; i != k; i = (i + step) % n)
        if (!(points[i] == points[k])) return points[i];
    return points[k];
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b)
{
    const Vec2 e = b - a;
    const double e2 = length_squared(e);
    const double t = e2 > 0.0 ? std::clamp(dot(p - a, e) / e2, 0.0, 1.0) : 0.0;
    return length(p - (a + e * t));
}

// Whether hull springs k and j meet at an end point (neighbours, or across collapsed springs):
// their bends are kept apart by the corner rule, not by distance.
bool share_an_end(std::span<const Vec2> points, std::size_t k, std::size_t j)
{
    const Vec2 a = points[k];
    const Vec2 b = next_point(points, k);
    const Vec2 c = points[j];
    const Vec2 d = next_point(points, j);
    return c == a || c == b || d == a || d == b;
}

// The distance between the chords of springs k and j (0 when they touch).
double chord_distance(std::span<const Vec2> points, std::size_t k, std::size_t j)
{
    const Vec2 a = points[k];
    const Vec2 b = next_point(points, k);
    const Vec2 c = points[j];
    const Vec2 d = next_point(points, j);
    if (segments_touch(a, b, c, d)) return 0.0;
    return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                     point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

// Half the distance from spring k's chord to the nearest chord it shares no end with, or `limit`
// if none is nearer than twice that. A bend lies within its height of its chord, so two bends each
// under half the distance between their chords cannot meet.
double clearance(std::span<const Vec2> points, std::size_t k, double limit)
{
    const Vec2 a = points[k];
    const Vec2 b = next_point(points, k);
    const Vec2 lo{std::min(a.x, b.x) - 2.0 * limit, std::min(a.y, b.y) - 2.0 * limit};
    const Vec2 hi{std::max(a.x, b.x) + 2.0 * limit, std::max(a.y, b.y) + 2.0 * limit};
    double nearest = 2.0 * limit;
    for (std::size_t j = 0; j < points.size(); ++j) {
        if (j == k || share_an_end(points, k, j)) continue;
        const Vec2 c = points[j];
        const Vec2 d = next_point(points, j);
        if (std::max(c.x, d.x) < lo.x || std::min(c.x, d.x) > hi.x || std::max(c.y, d.y) < lo.y ||
            std::min(c.y, d.y) > hi.y)
            continue;
        nearest = std::min(nearest, chord_distance(points, k, j));
    }
    return 0.5 * nearest;
}

// The drawn outline is the parabola scaled by up to s^2 / (s^2 - 1) (1.016 at 8 segments); boxes
// and clearances allow for 1.02.
constexpr double drawn_scale = 1.02;

// The rectangle a bend of signed height h (> 0 to the right of the chord) lies in: the chord and
// the chord moved h along its normal.
std::array<Vec2, 4> bend_box(std::span<const Vec2> points, std::size_t k, double height)
{
    const Vec2 a = points[k];
    const Vec2 b = next_point(points, k);
    const double chord = length(b - a);
    const Vec2 right = chord > 0.0 ? -perp(b - a) / chord : Vec2{};
    const Vec2 up = right * (drawn_scale * height);
    return {a, b, b + up, a + up};
}

// Whether two quadrilaterals' projections onto `axis` are more than `margin` apart (in units of the
// axis's length); a zero axis separates nothing.
bool apart_along(const std::array<Vec2, 4>& p, const std::array<Vec2, 4>& q, Vec2 axis, double margin)
{
    if (length_squared(axis) == 0.0) return false;
    double p_lo = dot(p[0], axis), p_hi = p_lo, q_lo = dot(q[0], axis), q_hi = q_lo;
    for (int i = 1; i < 4; ++i) {
        p_lo = std::min(p_lo, dot(p[i], axis));
        p_hi = std::max(p_hi, dot(p[i], axis));
        q_lo = std::min(q_lo, dot(q[i], axis));
        q_hi = std::max(q_hi, dot(q[i], axis));
    }
    return p_hi + margin < q_lo || q_hi + margin < p_lo;
}

// Separating-axis test of two rectangles (either may be flat).
bool boxes_overlap(const std::array<Vec2, 4>& p, const std::array<Vec2, 4>& q)
{
    for (const auto* box : {&p, &q}) {
        const Vec2 along = (*box)[1] - (*box)[0];
        if (apart_along(p, q, along, 0.0) || apart_along(p, q, perp(along), 0.0)) return false;
    }
    return true;
}

// The tallest bend spring k may have on one side (outward > 0, inward < 0), as a magnitude: no
// taller than its chord, and with end angles that fit the corners at both of its ends.
double tallest_bend(std::span<const Vec2> points, std::size_t k, double rest, bool outward)
{
    const std::size_t n = points.size();
    const Vec2 a = points[k];
    const Vec2 b = next_point(points, k);
    const double chord = length(b - a);
    if (!holds_area(chord, rest)) return 0.0;
    const double inside_a = inside_angle(neighbour(points, k, n - 1), a, b);
    const double inside_b = inside_angle(a, b, neighbour(points, (k + 1) % n, 1));
    const double corner_a = outward ? two_pi - inside_a : inside_a;
    const double corner_b = outward ? two_pi - inside_b : inside_b;
    const double steepest =
        std::min({std::atan(4.0 * max_bend_per_chord), corner_share * corner_a, corner_share * corner_b});
    return 0.25 * chord * std::tan(steepest);
}

// The area of spring k's tallest bend on one side, (2/3) c h; with `clear`, also clear of every
// other spring's bend however it is bent (what the spread of the area cut off may use).
double bend_capacity(std::span<const Vec2> points, std::size_t k, double rest, bool outward, bool clear)
{
    const double chord = length(next_point(points, k) - points[k]);
    double height = tallest_bend(points, k, rest, outward);
    if (clear && height > 0.0) height = std::min(height, clearance(points, k, height) / drawn_scale);
    return (2.0 / 3.0) * chord * height;
}

// Last pass: a bend whose box overlaps that of a spring it shares no end with (the paper's share
// on a hull that nearly touches itself) is lowered to under half the distance between their
// chords. Each spring is lowered at most once and later ones only get lower, so afterwards every
// such pair is apart or both under half their distance: no two bends meet.
void keep_bends_apart(std::span<const Vec2> points, std::span<double> heights)
{
    const std::size_t n = points.size();
    for (std::size_t k = 0; k < n; ++k) {
        if (heights[k] == 0.0) continue;
        for (std::size_t j = 0; j < n; ++j) {
            if (j == k || share_an_end(points, k, j)) continue;
            if (!boxes_overlap(bend_box(points, k, heights[k]), bend_box(points, j, heights[j]))) continue;
            const double most = 0.5 * chord_distance(points, k, j) / drawn_scale;
            heights[k] = std::clamp(heights[k], -most, most);
        }
    }
}

// The sums of the source paper's section 7 (docs/paper.md) over the hull springs that can hold area.
struct PaperSums {
    double stretched = 0.0;  // Si: sum of |L - d| over stretched springs
    double compressed = 0.0; // Sk: sum of |L - d| over compressed springs
    double length = 0.0;     // sum of L

    void add(double chord, double rest)
    {
        if (!holds_area(chord, rest)) return;
        length += chord;
        if (is_stretched(chord, rest)) stretched += chord - rest;
        if (is_compressed(chord, rest)) compressed += rest - chord;
    }
};

// The area (signed, > 0 outward) the paper's section 7 gives one spring: its rule when the springs it
// names exist; otherwise the other kind alone, bent against its habit; otherwise every spring in
// proportion to its length. The shares sum to dP.
double paper_area(const PaperSums& sums, double area_error, double chord, double rest)
{
    if (area_error == 0.0 || !holds_area(chord, rest)) return 0.0;
    const double missing = std::fabs(area_error);
    const bool too_large = area_error < 0.0;
    const double main_sum = too_large ? sums.stretched : sums.compressed; // springs that carry dP
    const double other_sum = too_large ? sums.compressed : sums.stretched;
    const double direction = too_large ? -1.0 : 1.0; // the sign of the net area to add
    const double x = std::fabs(chord - rest);
    const bool is_main = too_large ? is_stretched(chord, rest) : is_compressed(chord, rest);
    const bool is_other = too_large ? is_compressed(chord, rest) : is_stretched(chord, rest);
    if (main_sum > 0.0) {
        // The main kind takes dP plus the excess (other/main)|dP| that the other kind gives back
        // bending its habitual way.
        if (is_main) return direction * (x / main_sum) * (missing + (other_sum / main_sum) * missing);
        if (is_other) return -direction * (x / main_sum) * missing;
        return 0.0;
    }
    if (other_sum > 0.0) return is_other ? direction * (x / other_sum) * missing : 0.0;
    if (sums.length > 0.0) return direction * (chord / sums.length) * missing;
    return 0.0;
}

// ---- The drawn outline never crosses itself (docs/rendering.md, "The drawn outline is simple") ----

// Two bends meeting at a hull point on the same side take together at most this much of the
// angle on that side; a bend alone at most this much of the angle on its side.
constexpr double corner_fill = 0.95;
// Two bends of springs that are not next to each other, when their regions overlap, together take at
// most this much of the distance between their chords.
constexpr double gap_fill = 0.95;

// The nearest spring of non-zero length after spring k (step 1) or before it (step n - 1); k when
// there is none. Zero-length springs are points: the springs on either side of them meet there.
std::size_t drawn_neighbour(std::span<const Vec2> points, std::size_t k, std::size_t step)
{
    const std::size_t n = points.size();
    for (std::size_t i = (k + step) % n; i != k; i = (i + step) % n)
        if (!(points[i] == next_point(points, i))) return i;
    return k;
}

// The angle a bend of (drawn) height h leaves its chord c with.
double end_angle(double chord, double height)
{
    return std::atan(4.0 * std::fabs(height) / chord);
}

// The height over chord c whose end angle is `angle`, with the sign of `height`.
double height_at_angle(double chord, double height, double angle)
{
    return std::copysign(0.25 * chord * std::tan(angle), height);
}

// The convex quadrilateral a bend of drawn height h over spring k lies in: the chord, and at
// height h the middle half of it (the parabola y = h (1 - x^2) lies under both y = h and the end
// tangents y = 2 h (1 - |x|)). Flat (the chord) when h = 0.
std::array<Vec2, 4> bend_region(Vec2 a, Vec2 b, double chord, double height)
{
    const Vec2 right = -perp(b - a) / chord;
    const Vec2 up = right * height;
    const Vec2 quarter = (b - a) * 0.25;
    return {a, b, b - quarter + up, a + quarter + up};
}

// Whether two convex quadrilaterals come within `margin` of each other (separating axes along
// their edges' normals; either may be flat).
bool regions_meet(const std::array<Vec2, 4>& p, const std::array<Vec2, 4>& q, double margin)
{
    for (const auto* region : {&p, &q})
        for (int i = 0; i < 4; ++i) {
            const Vec2 edge = (*region)[(i + 1) % 4] - (*region)[i];
            const double norm = length(edge);
            if (norm > 0.0 && apart_along(p, q, perp(edge) / norm, margin)) return false;
        }
    return true;
}

struct Box {
    Vec2 lo;
    Vec2 hi;
};

Box box_of(const std::array<Vec2, 4>& region)
{
    Box box{region[0], region[0]};
    for (const Vec2 p : region) {
        box.lo = {std::min(box.lo.x, p.x), std::min(box.lo.y, p.y)};
        box.hi = {std::max(box.hi.x, p.x), std::max(box.hi.y, p.y)};
    }
    return box;
}

bool boxes_meet(const Box& p, const Box& q, double margin)
{
    return p.lo.x <= q.hi.x + margin && q.lo.x <= p.hi.x + margin && p.lo.y <= q.hi.y + margin &&
           q.lo.y <= p.hi.y + margin;
}

// How near (m) two regions may come before they count as meeting: far above the rounding of the
// drawn points, far below anything visible.
double meeting_margin(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double chords)
{
    const double extent = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y),
                                    std::fabs(c.x), std::fabs(c.y), std::fabs(d.x), std::fabs(d.y)});
    return 1e-9 * chords + 64.0 * std::numeric_limits<double>::epsilon() * extent;
}

// Springs k < j, not next to each other, whose bends' boxes overlap: drawn straight when their
// chords touch (a folded hull), else both bends lowered by one factor until their regions are apart.
void separate_bends(std::span<const Vec2> hull_points, std::span<double> heights, std::size_t k,
                    std::size_t j)
{
    const std::size_t n = hull_points.size();
    const Vec2 a = hull_points[k], b = next_point(hull_points, k);
    const Vec2 c = hull_points[j], d = next_point(hull_points, j);
    const double chord_k = length(b - a), chord_j = length(d - c);
    if (chord_k == 0.0 || chord_j == 0.0) return;
    if (j == drawn_neighbour(hull_points, k, 1) || j == drawn_neighbour(hull_points, k, n - 1)) return;
    const double margin = meeting_margin(a, b, c, d, chord_k + chord_j);
    const auto region_k = [&](double factor) { return bend_region(a, b, chord_k, factor * heights[k]); };
    const auto region_j = [&](double factor) { return bend_region(c, d, chord_j, factor * heights[j]); };
    if (!boxes_meet(box_of(region_k(1.0)), box_of(region_j(1.0)), margin)) return;
    if (segments_touch(a, b, c, d)) {
        heights[k] = heights[j] = 0.0;
        return;
    }
    const double total = std::fabs(heights[k]) + std::fabs(heights[j]);
    if (total == 0.0 || !regions_meet(region_k(1.0), region_j(1.0), margin)) return;
    // Each region lies within its height of its chord: below gap_fill of the distance together
    // they are apart. Between that and 1, the largest factor found apart.
    double apart = std::min(1.0, gap_fill * chord_distance(hull_points, k, j) / total);
    double meet = 1.0;
    for (int i = 0; i < 10; ++i) {
        const double factor = 0.5 * (apart + meet);
        (regions_meet(region_k(factor), region_j(factor), margin) ? meet : apart) = factor;
    }
    heights[k] *= apart;
    heights[j] *= apart;
}

} // namespace

void keep_outline_simple(std::span<const Vec2> hull_points, std::span<double> heights, double height_scale,
                         std::span<double> boxes, std::span<std::uint32_t> order)
{
    const std::size_t n = hull_points.size();
    const auto start = [&](std::size_t k) { return hull_points[k]; };
    const auto end = [&](std::size_t k) { return next_point(hull_points, k); };
    const auto chord_of = [&](std::size_t k) { return length(end(k) - start(k)); };
    // Drawn heights (what tessellate_outline places the points at), finite and of a parabola no
    // taller than its chord (area keeping's cap too): a spring of zero length is drawn as a point.
    for (std::size_t k = 0; k < n; ++k) {
        const double most = max_bend_per_chord * chord_of(k) * height_scale;
        const double height = heights[k] * height_scale;
        heights[k] = std::isfinite(height) && most > 0.0 ? std::clamp(height, -most, most) : 0.0;
    }
    // Corners: at the hull point where spring j ends and spring k starts, bends on the same side
    // share that side's angle, a bend alone stays within its side's angle. A hull folding back
    // onto itself there draws both springs straight.
    for (std::size_t k = 0; k < n; ++k) {
        const double chord_k = chord_of(k);
        if (chord_k == 0.0) continue;
        const std::size_t j = drawn_neighbour(hull_points, k, n - 1);
        if (j == k) continue;
        const Vec2 before = start(j), at = start(k), after = end(k);
        // (The cheap test first: only a spring turning back can fold onto the one before it.)
        if (dot(at - before, after - at) < 0.0 && orientation(before, at, after) == 0) {
            heights[j] = heights[k] = 0.0;
            continue;
        }
        if (heights[k] == 0.0 && heights[j] == 0.0) continue; // two straight springs fit any corner
        const double left = inside_angle(before, at, after);
        const double right = two_pi - left;
        const double chord_j = chord_of(j);
        const double height_k = heights[k], height_j = heights[j];
        const double sector_k = height_k > 0.0 ? right : left;
        const double sector_j = height_j > 0.0 ? right : left;
        double angle_k = end_angle(chord_k, height_k);
        double angle_j = end_angle(chord_j, height_j);
        const double wanted_k = angle_k, wanted_j = angle_j;
        if (height_k != 0.0 && height_j != 0.0 && (height_k > 0.0) == (height_j > 0.0)) {
            const double most = corner_fill * sector_k;
            if (angle_k + angle_j > most) {
                const double share = most / (angle_k + angle_j);
                angle_k *= share;
                angle_j *= share;
            }
        } else {
            angle_k = std::min(angle_k, corner_fill * sector_k);
            angle_j = std::min(angle_j, corner_fill * sector_j);
        }
        if (angle_k < wanted_k) heights[k] = height_at_angle(chord_k, height_k, angle_k);
        if (angle_j < wanted_j) heights[j] = height_at_angle(chord_j, height_j, angle_j);
    }
    // Springs that are not next to each other: chords that touch (a folded hull) are drawn straight;
    // bends whose regions meet are lowered together, by the same factor, until they are apart.
    // Heights only ever go down, and the regions shrink with them, so a pair found apart stays apart
    // (and boxes taken before any lowering stay around the regions: the sweep may use them).
    for (std::size_t k = 0; k < n; ++k) {
        const double chord_k = chord_of(k);
        // Grown by the spring's share of any pair's meeting margin (meeting_margin is below the sum).
        const Vec2 a = start(k), b = end(k);
        const double grow = meeting_margin(a, b, a, b, 2.0 * chord_k);
        const auto b_k =
            box_of(bend_region(a, b, chord_k == 0.0 ? 1.0 : chord_k, chord_k == 0.0 ? 0.0 : heights[k]));
        boxes[4 * k] = b_k.lo.x - grow;
        boxes[4 * k + 1] = b_k.lo.y - grow;
        boxes[4 * k + 2] = b_k.hi.x + grow;
        boxes[4 * k + 3] = b_k.hi.y + grow;
    }
    // Insertion sort by the boxes' left edges: last frame's order is nearly right.
    for (std::size_t i = 1; i < n; ++i) {
        const std::uint32_t moving = order[i];
        std::size_t at = i;
        for (; at > 0 && boxes[4 * order[at - 1]] > boxes[4 * moving]; --at) order[at] = order[at - 1];
        order[at] = moving;
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t m = i + 1; m < n && boxes[4 * order[m]] <= boxes[4 * order[i] + 2]; ++m) {
            const std::size_t k = std::min(order[i], order[m]), j = std::max(order[i], order[m]);
            if (boxes[4 * j + 1] > boxes[4 * k + 3] || boxes[4 * k + 1] > boxes[4 * j + 3]) continue;
            separate_bends(hull_points, heights, k, j);
        }
    }
    for (double& height : heights) height /= height_scale;
}

HullShape make_hull_shape(const Asset& asset, double scale)
{
    std::unordered_map<std::uint64_t, double> hull_spring_rest;
    for (const AssetSpring& spring : asset.springs) {
        if (spring.kind == SpringKind::hull)
            hull_spring_rest.emplace(pair_key(spring.i, spring.j), spring.rest_length);
    }
    HullShape shape;
    const std::size_t n = asset.hull.size();
    shape.rest_lengths.resize(n);
    std::vector<Vec2> rest_points(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t i = asset.hull[k];
        const std::uint32_t j = asset.hull[k + 1 == n ? 0 : k + 1];
        rest_points[k] = asset.positions[i] * scale;
        const auto found = hull_spring_rest.find(pair_key(i, j));
        shape.rest_lengths[k] = found != hull_spring_rest.end()
                                    ? found->second * scale
                                    : length(asset.positions[j] - asset.positions[i]) * scale;
    }
    shape.rest_area = polygon_area(rest_points);
    return shape;
}

double polygon_area(std::span<const Vec2> points)
{
    if (points.empty()) return 0.0;
    // Relative to the first point, so that a polygon far from the origin keeps its precision.
    const Vec2 origin = points[0];
    double twice_area = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k)
        twice_area += cross(points[k] - origin, next_point(points, k) - origin);
    return 0.5 * twice_area;
}

void compute_bend_heights(ShapeKeeping keeping, std::span<const Vec2> hull_points, const HullShape& shape,
                          std::span<double> heights)
{
    switch (keeping) {
    case ShapeKeeping::none:
        for (double& height : heights) height = 0.0;
        return;
    case ShapeKeeping::perimeter: perimeter_bend_heights(hull_points, shape, heights); return;
    case ShapeKeeping::area: area_bend_heights(hull_points, shape, heights); return;
    }
}

void perimeter_bend_heights(std::span<const Vec2> hull_points, const HullShape& shape,
                            std::span<double> heights)
{
    for (std::size_t k = 0; k < hull_points.size(); ++k) {
        const double chord = length(next_point(hull_points, k) - hull_points[k]);
        heights[k] = parabola_for_arc_length(chord, shape.rest_lengths[k]).height;
    }
}

void area_bend_heights(std::span<const Vec2> hull_points, const HullShape& shape, std::span<double> heights)
{
    const std::size_t n = hull_points.size();
    const auto chord_of = [&](std::size_t k) { return length(next_point(hull_points, k) - hull_points[k]); };
    PaperSums sums;
    for (std::size_t k = 0; k < n; ++k) sums.add(chord_of(k), shape.rest_lengths[k]);
    const double area_error = shape.rest_area - polygon_area(hull_points); // dP = P0 - P
    // `heights` holds each spring's area until the heights are known, so no scratch memory is needed.
    double kept = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const double rest = shape.rest_lengths[k];
        const double wanted = paper_area(sums, area_error, chord_of(k), rest);
        heights[k] = std::clamp(wanted, -bend_capacity(hull_points, k, rest, false, false),
                                bend_capacity(hull_points, k, rest, true, false));
        kept += heights[k];
    }
    // What the caps cut off goes to the springs with room left in its direction (within their
    // clearance), in proportion to that room.
    const double deficit = area_error - kept;
    const bool outward = deficit > 0.0;
    const double direction = outward ? 1.0 : -1.0;
    const auto room_of = [&](std::size_t k) {
        const double cap = bend_capacity(hull_points, k, shape.rest_lengths[k], outward, true);
        return std::max(0.0, cap - direction * heights[k]);
    };
    double room = 0.0;
    if (deficit != 0.0)
        for (std::size_t k = 0; k < n; ++k) room += room_of(k);
    const double share = room > 0.0 ? std::min(1.0, std::fabs(deficit) / room) : 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const double area = share > 0.0 ? heights[k] + direction * share * room_of(k) : heights[k];
        heights[k] = parabola_height_for_area(chord_of(k), area);
    }
    keep_bends_apart(hull_points, heights);
}

} // namespace meko
