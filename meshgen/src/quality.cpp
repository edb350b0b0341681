#include "quality.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "meko/meshgen/meshgen.hpp"
#include "polygon.hpp"

namespace meko::meshgen {
namespace {

constexpr double degrees = 180.0 / std::numbers::pi;

struct AngleRange {
    double min = 0.0;
    double max = 0.0;
};

// The outward direction at hull corner `k`: the gap between springs that contains it faces away
// from the body, so it is left out of the spring angles.
Vec2 outward(const Asset& asset, std::size_t k)
{
    const std::size_t n = asset.hull.size();
    const Vec2 p = asset.positions[asset.hull[k]];
    const Vec2 prev = asset.positions[asset.hull[(k + n - 1) % n]] - p;
    const Vec2 next = asset.positions[asset.hull[(k + 1) % n]] - p;
    const double a = std::atan2(next.y, next.x);
    double b = std::atan2(prev.y, prev.x);
    // Counter-clockwise from next to prev sweeps the interior; its opposite bisector points out.
    while (b <= a) b += 2.0 * std::numbers::pi;
    const double mid = 0.5 * (a + b) + std::numbers::pi;
    return {std::cos(mid), std::sin(mid)};
}

bool direction_between(double from, double to, double direction)
{
    while (direction < from) direction += 2.0 * std::numbers::pi;
    return direction < to;
}

AngleRange spring_angles(const Asset& asset)
{
    std::vector<std::vector<double>> directions(asset.positions.size());
    for (const AssetSpring& s : asset.springs) {
        const Vec2 d = asset.positions[s.j] - asset.positions[s.i];
        directions[s.i].push_back(std::atan2(d.y, d.x));
        directions[s.j].push_back(std::atan2(-d.y, -d.x));
    }
    std::vector<double> outward_angle(asset.positions.size(), NAN);
    for (std::size_t k = 0; k < asset.hull.size(); ++k) {
        const Vec2 o = outward(asset, k);
        outward_angle[asset.hull[k]] = std::atan2(o.y, o.x);
    }
    AngleRange range{INFINITY, 0.0};
    for (std::size_t p = 0; p < directions.size(); ++p) {
        std::vector<double>& d = directions[p];
        if (d.size() < 2) continue;
        std::sort(d.begin(), d.end());
        for (std::size_t k = 0; k < d.size(); ++k) {
            const double from = d[k];
            const double to = k + 1 < d.size() ? d[k + 1] : d[0] + 2.0 * std::numbers::pi;
            if (!std::isnan(outward_angle[p]) && direction_between(from, to, outward_angle[p])) continue;
            const double gap = (to - from) * degrees;
            range.min = std::min(range.min, gap);
            range.max = std::max(range.max, gap);
        }
    }
    if (std::isinf(range.min)) range.min = 0.0;
    return range;
}

double circumradius(Vec2 a, Vec2 b, Vec2 c)
{
    const double area = std::abs(triangle_area(a, b, c));
    return length(b - a) * length(c - b) * length(a - c) / (4.0 * area);
}

void triangle_angles(const Asset& asset, QualityMetrics& metrics)
{
    std::vector<double> min_angles;
    min_angles.reserve(asset.triangles.size());
    double lo = INFINITY;
    double hi = 0.0;
    double worst_ratio = 0.0;
    for (const AssetTriangle& t : asset.triangles) {
        const Vec2 a = asset.positions[t.a];
        const Vec2 b = asset.positions[t.b];
        const Vec2 c = asset.positions[t.c];
        const double angles[3] = {corner_angle(c, a, b), corner_angle(a, b, c), corner_angle(b, c, a)};
        const double smallest = *std::min_element(angles, angles + 3) * degrees;
        lo = std::min(lo, smallest);
        hi = std::max(hi, *std::max_element(angles, angles + 3) * degrees);
        min_angles.push_back(smallest);
        const double shortest = std::min({length(b - a), length(c - b), length(a - c)});
        worst_ratio = std::max(worst_ratio, circumradius(a, b, c) / shortest);
    }
    if (min_angles.empty()) return;
    // Nearest-rank 5th percentile.
    std::sort(min_angles.begin(), min_angles.end());
    const auto rank = static_cast<std::size_t>(std::ceil(0.05 * static_cast<double>(min_angles.size())));
    metrics.p5_min_angle_deg = min_angles[std::max<std::size_t>(rank, 1) - 1];
    metrics.min_triangle_angle_deg = lo;
    metrics.max_triangle_angle_deg = hi;
    metrics.worst_radius_edge = worst_ratio;
}

} // namespace

void count_elements(const Asset& asset, QualityMetrics& metrics)
{
    metrics.hull_particles = static_cast<std::uint32_t>(asset.hull.size());
    metrics.added_particles = static_cast<std::uint32_t>(asset.positions.size() - asset.hull.size());
    metrics.hull_springs = metrics.internal_springs = metrics.external_springs = 0;
    for (const AssetSpring& s : asset.springs) {
        if (s.kind == SpringKind::hull) ++metrics.hull_springs;
        if (s.kind == SpringKind::internal) ++metrics.internal_springs;
        if (s.kind == SpringKind::external) ++metrics.external_springs;
    }
    metrics.triangles = static_cast<std::uint32_t>(asset.triangles.size());
}

void measure_angles(const Asset& asset, QualityMetrics& metrics)
{
    const AngleRange springs = spring_angles(asset);
    metrics.min_spring_angle_deg = springs.min;
    metrics.max_spring_angle_deg = springs.max;
    triangle_angles(asset, metrics);
}

QualityMetrics measure_quality(const Asset& asset)
{
    QualityMetrics metrics;
    metrics.build_ms = asset.metrics.build_ms;
    count_elements(asset, metrics);
    measure_angles(asset, metrics);
    metrics.floppy_modes = floppy_modes(asset);
    measure_stable_step(asset, metrics);
    return metrics;
}

} // namespace meko::meshgen
