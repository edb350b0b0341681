#include <gtest/gtest.h>

#include <cmath>

#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

double total_mass(const Asset& asset)
{
    double total = 0.0;
    for (double m : asset.masses) total += m;
    return total;
}

Vec2 centre_of_mass(const Asset& asset)
{
    Vec2 sum;
    for (std::size_t k = 0; k < asset.positions.size(); ++k) sum += asset.positions[k] * asset.masses[k];
    return sum / total_mass(asset);
}

// Elastic energy of a uniform stretch by `strain` along x: sum of k/2 (L' - L)^2.
double stretch_energy(const Asset& asset, double strain)
{
    double energy = 0.0;
    for (const AssetSpring& s : asset.springs) {
        Vec2 d = asset.positions[s.i] - asset.positions[s.j];
        d.x *= 1.0 + strain;
        energy += 0.5 * s.stiffness * std::pow(length(d) - s.rest_length, 2);
    }
    return energy;
}

HullSource unit_square()
{
    return test::hull_of("square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
}

TEST(RawCoefficients, UsePerKindValuesAndWeakerExternalSprings)
{
    HullSource plus = read_hull_file(std::string(MEKO_SAMPLES_DIR) + "/hulls/plus.hull.json");
    plus.material.hull = {100.0, 2.0};
    plus.material.internal = {300.0, 4.0};
    plus.material.external_factor = 0.5;
    plus.material.particle_mass = 0.25;
    const Asset asset = build_mesh(plus, Algorithm::cdt_hull);
    ASSERT_GT(asset.metrics.external_springs, 0u);
    for (const AssetSpring& s : asset.springs) {
        const double k = s.kind == SpringKind::hull ? 100.0 : s.kind == SpringKind::internal ? 300.0 : 150.0;
        const double c = s.kind == SpringKind::hull ? 2.0 : s.kind == SpringKind::internal ? 4.0 : 2.0;
        EXPECT_EQ(s.stiffness, k);
        EXPECT_EQ(s.damping, c);
        EXPECT_EQ(s.stretch_stiffness, plus.material.stretch_stiffness_factor * k);
        EXPECT_EQ(s.stretch_damping, plus.material.stretch_damping_factor * c);
    }
    for (double m : asset.masses) EXPECT_EQ(m, 0.25);
    EXPECT_EQ(asset.features, 0u);
}

TEST(Coefficients, StretchLimitSetsTheFeatureFlag)
{
    HullSource square = unit_square();
    square.material.stretch_limit = true;
    EXPECT_EQ(build_mesh(square, Algorithm::cdt).features, feature::stretch_limit);
}

TEST(Coefficients, BodyModelIsBakedAsTheAssetsDefault)
{
    HullSource square = unit_square();
    EXPECT_EQ(build_mesh(square, Algorithm::cdt).model.pressure, 0.0);
    square.material.pressure = 300.0;
    square.material.shape_stiffness = 0.4;
    square.material.shape_linear = 0.2;
    const Asset asset = build_mesh(square, Algorithm::greedy);
    EXPECT_EQ(asset.model.pressure, 300.0);
    EXPECT_EQ(asset.model.shape_stiffness, 0.4);
    EXPECT_EQ(asset.model.shape_linear, 0.2);
}

TEST(Coefficients, AssetIsCentredOnItsCentreOfMass)
{
    for (CoefficientMode mode : {CoefficientMode::raw, CoefficientMode::calibrated}) {
        HullSource l_shape = read_hull_file(std::string(MEKO_SAMPLES_DIR) + "/hulls/l_shape.hull.json");
        l_shape.material.mode = mode;
        const Asset asset = build_mesh(l_shape, Algorithm::refined);
        const Vec2 c = centre_of_mass(asset);
        EXPECT_NEAR(c.x, 0.0, 1e-12);
        EXPECT_NEAR(c.y, 0.0, 1e-12);
    }
}

TEST(CalibratedCoefficients, MassIsDensityTimesArea)
{
    HullSource star = read_hull_file(std::string(MEKO_SAMPLES_DIR) + "/hulls/star.hull.json");
    star.material.mode = CoefficientMode::calibrated;
    star.material.density = 3.0;
    double twice_area = 0.0;
    for (std::size_t k = 0; k < star.hull.size(); ++k)
        twice_area += cross(star.hull[k], star.hull[(k + 1) % star.hull.size()]);
    for (Algorithm a : {Algorithm::cdt, Algorithm::refined, Algorithm::cdt_hull})
        EXPECT_NEAR(total_mass(build_mesh(star, a)), 3.0 * std::abs(twice_area) / 2.0, 1e-9);
}

// A hull so small (or so large) that its areas, and density x area, leave the double range gets a
// clear error naming the hull, not an internal logic_error about fill triangles (as before) or a
// wrong "duplicate vertex" (squared lengths overflowing).
TEST(CalibratedCoefficients, HullOutsideTheDoubleRangeIsAClearError)
{
    for (const double size : {1e-160, 1e160}) {
        HullSource hull = test::hull_of("tiny", {{0, 0}, {size, 0}, {size, size}, {0, size}});
        hull.material.mode = CoefficientMode::calibrated;
        hull.material.density = size < 1.0 ? 1e-9 : 1e9;
        for (Algorithm a : {Algorithm::cdt, Algorithm::greedy}) {
            try {
                build_mesh(hull, a);
                ADD_FAILURE() << "size " << size << ": no error";
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find("double range"), std::string::npos) << e.what();
            } catch (const std::exception& e) {
                ADD_FAILURE() << "size " << size << ": not a meko::Error: " << e.what();
            }
        }
    }
    // Just inside the limits, a hull bakes with calibrated masses.
    HullSource small = test::hull_of("small", {{0, 0}, {1e-90, 0}, {1e-90, 1e-90}, {0, 1e-90}});
    small.material.mode = CoefficientMode::calibrated;
    EXPECT_GT(total_mass(build_mesh(small, Algorithm::cdt)), 0.0);
}

TEST(CalibratedCoefficients, VanGelderStiffnessOfAnEquilateralTriangle)
{
    // One triangle of area A = sqrt(3)/4 a^2: each spring gets k = E A / a^2 = E sqrt(3)/4.
    HullSource tri = test::hull_of("tri", {{0, 0}, {2, 0}, {1, std::sqrt(3.0)}});
    tri.material.mode = CoefficientMode::calibrated;
    tri.material.stiffness = 100.0;
    tri.material.damping_ratio = 0.5;
    const Asset asset = build_mesh(tri, Algorithm::cdt);
    const double mass = std::sqrt(3.0) / 3.0; // density 1, area sqrt(3), a third each
    for (const AssetSpring& s : asset.springs) {
        EXPECT_NEAR(s.stiffness, 100.0 * std::sqrt(3.0) / 4.0, 1e-9);
        EXPECT_NEAR(s.damping, 0.5 * 2.0 * std::sqrt(s.stiffness * mass / 2.0), 1e-9);
    }
}

TEST(CalibratedCoefficients, TwoResolutionsOfOneHullBehaveAlike)
{
    HullSource coarse = unit_square();
    coarse.material.mode = CoefficientMode::calibrated;
    coarse.material.stiffness = 1000.0;
    HullSource fine = coarse;
    coarse.options.refine_max_edge = 0.25;
    fine.options.refine_max_edge = 0.08;
    const Asset a = build_mesh(coarse, Algorithm::refined);
    const Asset b = build_mesh(fine, Algorithm::refined);
    ASSERT_GT(b.positions.size(), 4 * a.positions.size());
    EXPECT_NEAR(total_mass(a), total_mass(b), 1e-9);
    const double ea = stretch_energy(a, 1e-3);
    const double eb = stretch_energy(b, 1e-3);
    EXPECT_NEAR(ea / eb, 1.0, 0.15) << ea << " vs " << eb;
    // Raw coefficients do not: every particle weighs the same, so the finer mesh is heavier.
    coarse.material.mode = fine.material.mode = CoefficientMode::raw;
    EXPECT_GT(total_mass(build_mesh(fine, Algorithm::refined)) /
                  total_mass(build_mesh(coarse, Algorithm::refined)),
              4.0);
}

} // namespace
} // namespace meko::meshgen
