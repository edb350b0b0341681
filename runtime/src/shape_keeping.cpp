#include "meko/shape_keeping.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "meko/parabola.hpp"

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

} // namespace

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
    double twice_area = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) twice_area += cross(points[k], next_point(points, k));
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
    // Chord lengths are kept in `heights` until the areas are known, so no scratch memory is needed.
    double stretched_sum = 0.0;  // Si: sum of |L - d| over stretched springs
    double compressed_sum = 0.0; // Sk: sum of |L - d| over compressed springs
    double length_sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const double chord = length(next_point(hull_points, k) - hull_points[k]);
        heights[k] = chord;
        const double rest = shape.rest_lengths[k];
        if (!holds_area(chord, rest)) continue;
        length_sum += chord;
        if (is_stretched(chord, rest)) stretched_sum += chord - rest;
        if (is_compressed(chord, rest)) compressed_sum += rest - chord;
    }
    const double area_error = shape.rest_area - polygon_area(hull_points); // dP = P0 - P
    const double missing = std::fabs(area_error);
    // Who carries the correction: the paper's rule when the springs it names exist; otherwise the
    // other kind alone, bent against its habit; otherwise every spring in proportion to its length.
    const bool too_large = area_error < 0.0;
    const double main_sum = too_large ? stretched_sum : compressed_sum; // springs that carry dP
    const double other_sum = too_large ? compressed_sum : stretched_sum;
    const double direction = too_large ? -1.0 : 1.0; // the sign of the net area to add
    for (std::size_t k = 0; k < n; ++k) {
        const double chord = heights[k];
        const double rest = shape.rest_lengths[k];
        double area = 0.0;
        if (area_error != 0.0 && holds_area(chord, rest)) {
            const double x = std::fabs(chord - rest);
            const bool is_main = too_large ? is_stretched(chord, rest) : is_compressed(chord, rest);
            const bool is_other = too_large ? is_compressed(chord, rest) : is_stretched(chord, rest);
            if (main_sum > 0.0) {
                // PAPER 7: the main kind takes dP plus the excess (other/main)|dP| that the other
                // kind gives back bending its habitual way.
                if (is_main) area = direction * (x / main_sum) * (missing + (other_sum / main_sum) * missing);
                if (is_other) area = -direction * (x / main_sum) * missing;
            } else if (other_sum > 0.0) {
                if (is_other) area = direction * (x / other_sum) * missing;
            } else if (length_sum > 0.0) {
                area = direction * (chord / length_sum) * missing;
            }
        }
        heights[k] = parabola_height_for_area(chord, area);
    }
}

} // namespace meko
