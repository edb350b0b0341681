#include "bench_drop_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meko::bench {

namespace {

constexpr double body_spacing = 1.5;   // m between body centres in the starting grid
constexpr double lowest_start = 2.0;   // m above y = 0 of the lowest row
constexpr double terrain_sample = 0.5; // m between terrain vertices
constexpr double blow_up_distance = 1000.0;
// A particle may sit exactly on the terrain; only a centre this far below it counts as tunneled.
constexpr double tunnel_tolerance = 1e-6;

double bumps(double x)
{
    return 0.3 * std::sin(1.3 * x) + 0.2 * std::sin(0.37 * x + 1.0);
}

} // namespace

Asset scaled_to_size(const Asset& asset, double size)
{
    double lo_x = std::numeric_limits<double>::infinity();
    double lo_y = lo_x;
    double hi_x = -lo_x;
    double hi_y = -lo_x;
    for (const Vec2 p : asset.positions) {
        lo_x = std::min(lo_x, p.x);
        hi_x = std::max(hi_x, p.x);
        lo_y = std::min(lo_y, p.y);
        hi_y = std::max(hi_y, p.y);
    }
    const double extent = std::max(hi_x - lo_x, hi_y - lo_y);
    const double factor = extent > 0.0 ? size / extent : 1.0;
    Asset scaled = asset;
    for (Vec2& p : scaled.positions) p *= factor;
    for (AssetSpring& s : scaled.springs) s.rest_length *= factor;
    return scaled;
}

DropProblem make_drop_problem(const Asset& body, int bodies, double seconds, double step_dt)
{
    DropProblem problem;
    problem.body = body;
    problem.step_dt = step_dt;
    problem.steps = std::max(1, static_cast<int>(std::lround(seconds / step_dt)));
    double shortest = std::numeric_limits<double>::infinity();
    for (const AssetSpring& s : body.springs) shortest = std::min(shortest, s.rest_length);
    problem.particle_radius = std::min(0.05, 0.25 * shortest);

    // A wide, shallow grid: more columns than rows keeps the drop height (and run time) modest.
    const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(4.0 * bodies))));
    const int rows = (bodies + columns - 1) / columns;
    const double width = columns * body_spacing + 2.0;
    const double left = -0.5 * width;
    for (int k = 0; k < bodies; ++k) {
        const int column = k % columns;
        const int row = k / columns;
        problem.body_origins.push_back(
            {left + 1.0 + body_spacing * (column + 0.5), lowest_start + body_spacing * row});
    }

    const int samples = static_cast<int>(std::ceil(width / terrain_sample));
    for (int k = 0; k <= samples; ++k) {
        const double x = left + width * k / samples;
        problem.terrain.push_back({x, bumps(x)});
    }
    const double top = lowest_start + body_spacing * rows + 5.0;
    problem.obstacles.push_back(problem.terrain);
    problem.obstacles.push_back({problem.terrain.front(), {left, top}});
    problem.obstacles.push_back({problem.terrain.back(), {-left, top}});
    return problem;
}

double terrain_height(const std::vector<Vec2>& terrain, double x)
{
    const auto after =
        std::upper_bound(terrain.begin(), terrain.end(), x, [](double v, Vec2 p) { return v < p.x; });
    if (after == terrain.begin()) return terrain.front().y;
    if (after == terrain.end()) return terrain.back().y;
    const Vec2 a = *(after - 1);
    const Vec2 b = *after;
    return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
}

DropVerdict judge_drop_run(const DropProblem& problem, const DropRun& run)
{
    DropVerdict verdict;
    const double left = problem.terrain.front().x;
    const double right = problem.terrain.back().x;
    for (const Vec2 p : run.positions) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || length(p) > blow_up_distance) {
            verdict.blew_up = true;
            continue;
        }
        const bool outside = p.x < left - tunnel_tolerance || p.x > right + tunnel_tolerance;
        if (outside || p.y < terrain_height(problem.terrain, p.x) - tunnel_tolerance) {
            ++verdict.tunneled_particles;
        }
    }
    return verdict;
}

double conservative_stable_dt(const Asset& asset)
{
    // Gershgorin: every eigenvalue of M^-1 K is at most max_i (c / m_i) sum_j k_ij, where
    // c = 2 (1 + sqrt 2) / 2 bounds a row of the 2x2 blocks k u u^T; 2.5 rounds it up.
    std::vector<double> stiffness_sum(asset.positions.size(), 0.0);
    const bool stretch = (asset.features & feature::stretch_limit) != 0;
    for (const AssetSpring& s : asset.springs) {
        const double k = stretch ? std::max(s.stiffness, s.stretch_stiffness) : s.stiffness;
        stiffness_sum[s.i] += k;
        stiffness_sum[s.j] += k;
    }
    double lambda = 0.0;
    for (std::size_t i = 0; i < stiffness_sum.size(); ++i) {
        lambda = std::max(lambda, 2.5 * stiffness_sum[i] / asset.masses[i]);
    }
    return lambda > 0.0 ? 2.0 / std::sqrt(lambda) : std::numeric_limits<double>::infinity();
}

} // namespace meko::bench
