#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

const double sqrt3 = std::sqrt(3.0);

TEST(QualityMetrics, EquilateralTriangle)
{
    Asset asset = test::asset_of({{0, 0}, {1, 0}, {0.5, sqrt3 / 2}}, {{0, 1}, {1, 2}, {2, 0}}, {{0, 1, 2}});
    asset.hull = {0, 1, 2};
    const QualityMetrics m = measure_quality(asset);
    EXPECT_EQ(m.hull_particles, 3u);
    EXPECT_EQ(m.added_particles, 0u);
    EXPECT_EQ(m.triangles, 1u);
    EXPECT_NEAR(m.min_triangle_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.max_triangle_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.p5_min_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.min_spring_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.max_spring_angle_deg, 60.0, 1e-9);
    EXPECT_NEAR(m.worst_radius_edge, 1.0 / sqrt3, 1e-12);
    EXPECT_EQ(m.floppy_modes, 0);
}

TEST(QualityMetrics, RightTriangleAnglesAndRadiusEdge)
{
    // 3-4-5 triangle: circumradius 2.5, shortest edge 3; angles 90, atan(3/4), atan(4/3).
    Asset asset = test::asset_of({{0, 0}, {4, 0}, {0, 3}}, {{0, 1}, {1, 2}, {2, 0}}, {{0, 1, 2}});
    asset.hull = {0, 1, 2};
    const QualityMetrics m = measure_quality(asset);
    EXPECT_NEAR(m.min_triangle_angle_deg, std::atan2(3.0, 4.0) * 180.0 / std::numbers::pi, 1e-9);
    EXPECT_NEAR(m.max_triangle_angle_deg, 90.0, 1e-9);
    EXPECT_NEAR(m.worst_radius_edge, 2.5 / 3.0, 1e-12);
}

TEST(QualityMetrics, PercentileIsNearestRank)
{
    // Twenty triangles: one sliver (min angle ~5.7 deg) and nineteen equilateral ones.
    std::vector<Vec2> positions;
    std::vector<AssetTriangle> triangles;
    for (std::uint32_t k = 0; k < 20; ++k) {
        const double x = 3.0 * k;
        const double h = k == 0 ? 0.05 : sqrt3 / 2;
        positions.insert(positions.end(), {{x, 0}, {x + 1, 0}, {x + 0.5, h}});
        triangles.push_back({3 * k, 3 * k + 1, 3 * k + 2});
    }
    Asset asset = test::asset_of(positions, {}, triangles);
    QualityMetrics m;
    m = measure_quality(asset);
    EXPECT_NEAR(m.p5_min_angle_deg, std::atan2(0.05, 0.5) * 180.0 / std::numbers::pi,
                1e-9); // rank ceil(0.05 * 20) = 1
    EXPECT_LT(m.min_triangle_angle_deg, 6.0);
}

TEST(QualityMetrics, SpringAnglesLeaveOutTheGapOutsideTheHull)
{
    // Unit square with one diagonal: angles between springs are 45 and 90 inside.
    Asset asset = test::asset_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}},
                                 {{0, 1, 2}, {0, 2, 3}});
    asset.hull = {0, 1, 2, 3};
    const QualityMetrics m = measure_quality(asset);
    EXPECT_NEAR(m.min_spring_angle_deg, 45.0, 1e-9);
    EXPECT_NEAR(m.max_spring_angle_deg, 90.0, 1e-9);
}

TEST(Rigidity, SquareWithoutDiagonalHasOneFloppyMode)
{
    const Asset square = test::asset_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
    EXPECT_EQ(measure_quality(square).floppy_modes, 1);
    const Asset braced =
        test::asset_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}});
    EXPECT_EQ(measure_quality(braced).floppy_modes, 0);
    const Asset both =
        test::asset_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {1, 3}});
    EXPECT_EQ(measure_quality(both).floppy_modes, 0);
}

TEST(Rigidity, CollinearSpringsAreFloppy)
{
    // Three particles on a line: the middle one can move sideways to first order.
    const Asset line = test::asset_of({{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 2}, {0, 2}});
    EXPECT_EQ(measure_quality(line).floppy_modes, 1);
}

TEST(Rigidity, LargeMeshesUseTheSparseAndGramPaths)
{
    // Refined 1 x 1 square with many particles (sparse QR) and all-pairs on a 40-gon (Gram matrix).
    HullSource square = test::hull_of("square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    square.options.refine_max_edge = 0.06;
    const Asset fine = bake(square, Algorithm::refined);
    ASSERT_GT(fine.positions.size(), 600u);
    EXPECT_EQ(fine.metrics.floppy_modes, 0);
    Asset loose = fine;
    std::erase_if(loose.springs, [&](const AssetSpring& s) { return s.i == 0 || s.j == 0; });
    loose.triangles.clear();
    EXPECT_EQ(measure_quality(loose).floppy_modes, 2); // particle 0 is free

    std::vector<Vec2> polygon;
    for (int k = 0; k < 40; ++k)
        polygon.push_back({std::cos(k * std::numbers::pi / 20), std::sin(k * std::numbers::pi / 20)});
    EXPECT_EQ(bake(test::hull_of("round", polygon), Algorithm::all_pairs).metrics.floppy_modes, 0);
}

// Independent oracle: integrates the paper's symplectic Euler (v += a dt; p += v dt) without
// damping from a tiny random displacement and reports whether the motion blows up.
bool blows_up(const Asset& asset, double dt, int steps)
{
    const std::size_t n = asset.positions.size();
    std::vector<Vec2> p = asset.positions;
    std::vector<Vec2> v(n);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-1e-7, 1e-7);
    for (Vec2& q : p) q += Vec2{jitter(random), jitter(random)};
    std::vector<Vec2> force(n);
    for (int step = 0; step < steps; ++step) {
        std::fill(force.begin(), force.end(), Vec2{});
        for (const AssetSpring& s : asset.springs) {
            const Vec2 d = p[s.i] - p[s.j];
            const double len = length(d);
            const Vec2 f = d * (-s.stiffness * (len - s.rest_length) / len);
            force[s.i] += f;
            force[s.j] -= f;
        }
        double largest = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            v[k] += force[k] * (dt / asset.masses[k]);
            p[k] += v[k] * dt;
            largest = std::max(largest, length(p[k] - asset.positions[k]));
        }
        if (!(largest < 1e-3)) return true;
    }
    return false;
}

double measured_blow_up_dt(const Asset& asset)
{
    double stable = 1e-6;
    double unstable = 10.0;
    EXPECT_FALSE(blows_up(asset, stable, 1000));
    EXPECT_TRUE(blows_up(asset, unstable, 1000));
    // Geometric bisection: 16 halvings of the log-range pin the step down to about 0.03%.
    for (int k = 0; k < 16; ++k) {
        const double mid = std::sqrt(stable * unstable);
        (blows_up(asset, mid, 1000) ? unstable : stable) = mid;
    }
    return stable;
}

TEST(StableDt, AgreesWithTheMeasuredBlowUpOfSymplecticEuler)
{
    for (const char* name : {"triangle", "square", "plus", "star"}) {
        SCOPED_TRACE(name);
        HullSource hull = read_hull_file(std::string(MEKO_SAMPLES_DIR) + "/hulls/" + name + ".hull.json");
        for (CoefficientMode mode : {CoefficientMode::raw, CoefficientMode::calibrated}) {
            hull.material.mode = mode;
            const Asset asset = bake(hull, Algorithm::cdt);
            const double measured = measured_blow_up_dt(asset);
            EXPECT_NEAR(asset.metrics.stable_dt / measured, 1.0, 0.1)
                << "stable_dt " << asset.metrics.stable_dt << " measured " << measured;
        }
    }
}

TEST(StableDt, LargeMeshUsesLanczosAndMatchesDense)
{
    HullSource square = test::hull_of("square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    square.options.refine_max_edge = 0.06;
    const Asset fine = bake(square, Algorithm::refined);
    ASSERT_GT(2 * fine.positions.size(), 600u);
    // Power iteration as an independent estimate of omega_max^2 = max eig of M^-1 K.
    const std::size_t n = fine.positions.size();
    std::vector<Vec2> x(n), y(n);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (Vec2& q : x) q = {u(random), u(random)};
    double lambda = 0.0;
    for (int it = 0; it < 3000; ++it) {
        std::fill(y.begin(), y.end(), Vec2{});
        for (const AssetSpring& s : fine.springs) {
            const Vec2 d = fine.positions[s.i] - fine.positions[s.j];
            const Vec2 e = d / length(d);
            const double stretch = dot(e, x[s.i] - x[s.j]) * s.stiffness;
            y[s.i] += e * stretch;
            y[s.j] -= e * stretch;
        }
        double norm = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            y[k] = y[k] / fine.masses[k];
            norm += length_squared(y[k]);
        }
        double xnorm = 0.0;
        for (const Vec2& q : x) xnorm += length_squared(q);
        lambda = std::sqrt(norm / xnorm);
        for (std::size_t k = 0; k < n; ++k) x[k] = y[k] / std::sqrt(norm);
    }
    EXPECT_NEAR(fine.metrics.stable_dt, 2.0 / std::sqrt(lambda), 0.02 * fine.metrics.stable_dt);
}

TEST(StableDt, StretchLimitTightensTheStep)
{
    HullSource hull = test::hull_of("tri", {{0, 0}, {1, 0}, {0.5, 0.9}});
    const double loose = bake(hull, Algorithm::cdt).metrics.stable_dt;
    hull.material.stretch_limit = true;
    hull.material.stretch_stiffness_factor = 4.0;
    EXPECT_NEAR(bake(hull, Algorithm::cdt).metrics.stable_dt, loose / 2.0, 1e-9 * loose);
}

} // namespace
} // namespace meko::meshgen
