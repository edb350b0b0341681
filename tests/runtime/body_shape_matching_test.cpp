#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "body_models_support.hpp"
#include "meko/error.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

namespace {

using meko::BodyId;
using meko::Integrator;
using meko::Vec2;

// Independent oracle: the rest shape's best rigid fit onto the particles, by searching the angle
// (the centre of the fit is the centre of mass); returns the largest particle distance to it.
double distance_to_rigid_fit(const meko::World& world, BodyId body, const meko::Asset& asset)
{
    const meko::Body& b = world.body(body);
    const Vec2 c = world.center_of_mass(body);
    const auto misfit = [&](double angle) {
        const double cs = std::cos(angle), sn = std::sin(angle);
        double sum = 0.0, worst = 0.0;
        for (std::uint32_t k = 0; k < b.particle_count; ++k) {
            const Vec2 q = asset.positions[k];
            const Vec2 goal = c + Vec2{cs * q.x - sn * q.y, sn * q.x + cs * q.y};
            const double d = meko::length(world.position(b.first_particle + k) - goal);
            sum += asset.masses[k] * d * d;
            worst = std::max(worst, d);
        }
        return std::pair{sum, worst};
    };
    double best_angle = 0.0, best = INFINITY;
    for (int k = 0; k < 3600; ++k) { // coarse, then golden refinement
        const double angle = 2.0 * std::numbers::pi * k / 3600;
        if (misfit(angle).first < best) best = misfit(best_angle = angle).first;
    }
    double lo = best_angle - 0.002, hi = best_angle + 0.002;
    for (int it = 0; it < 60; ++it) {
        const double m1 = lo + 0.382 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
        if (misfit(m1).first < misfit(m2).first)
            hi = m2;
        else
            lo = m1;
    }
    return misfit(0.5 * (lo + hi)).second;
}

struct MatchedDrop {
    meko::Asset asset = meko::test::soft_square();
    meko::World world;
    BodyId body;

    MatchedDrop(Integrator integrator, double stiffness, Vec2 at = {0.0, 0.6})
        : world(meko::test::world_def({0.0, -9.81}, integrator, 1.0 / 120.0, meko::auto_substeps))
    {
        meko::BodyDef def = meko::test::body_at(at);
        def.shape_stiffness = stiffness;
        body = world.add_body(asset, def);
        const std::vector<Vec2> ground{{at.x - 3.0, at.y - 0.6}, {at.x + 3.0, at.y - 0.6}};
        world.add_obstacle(ground);
    }
};

class ShapeMatchingEveryIntegrator : public ::testing::TestWithParam<Integrator> {};

TEST_P(ShapeMatchingEveryIntegrator, CrushedFlatBodyReturnsToItsShapeWithinOneSecond)
{
    MatchedDrop drop(GetParam(), 1.0);
    drop.world.step();
    const double size = meko::test::body_size(drop.world, drop.body);
    // Crushing with shape stiffness 1 only presses it into the ground: crush with matching on a
    // softer copy first to see it really flatten, then check the stiff one.
    MatchedDrop soft(GetParam(), 0.02);
    meko::test::crush_flat(soft.world, soft.body, 300.0, 120);
    const meko::Box squashed = soft.world.bounding_box(soft.body);
    EXPECT_LT(squashed.max.y - squashed.min.y, 0.5) << "the soft body was not crushed";

    meko::test::crush_flat(drop.world, drop.body, 300.0, 120);
    const double t_release = drop.world.time();
    while (drop.world.time() < t_release + 1.0) drop.world.step();
    ASSERT_TRUE(meko::test::all_finite(drop.world));
    EXPECT_LT(distance_to_rigid_fit(drop.world, drop.body, drop.asset), 0.01 * size);
}

TEST_P(ShapeMatchingEveryIntegrator, SoftMatchingAlsoBringsTheShapeBack)
{
    MatchedDrop drop(GetParam(), 0.3);
    const double size = meko::test::body_size(drop.world, drop.body);
    meko::test::crush_flat(drop.world, drop.body, 300.0, 120);
    const double crushed = distance_to_rigid_fit(drop.world, drop.body, drop.asset);
    while (drop.world.time() < 4.0) drop.world.step();
    ASSERT_TRUE(meko::test::all_finite(drop.world));
    EXPECT_GT(crushed, 0.1 * size);
    // At rest under its weight it sags a little: the springs and the goal share the load.
    EXPECT_LT(distance_to_rigid_fit(drop.world, drop.body, drop.asset), 0.03 * size);
}

TEST_P(ShapeMatchingEveryIntegrator, CollapsedOrFarBodiesStayFinite)
{
    for (const Vec2 at : {Vec2{0.0, 0.6}, Vec2{1e6, 1e6 + 0.6}}) {
        MatchedDrop drop(GetParam(), 0.5, at);
        meko::test::collapse(drop.world, drop.body, 3000.0, 120);
        ASSERT_TRUE(meko::test::all_finite(drop.world)) << at.x;
        for (int s = 0; s < 240; ++s) drop.world.step();
        ASSERT_TRUE(meko::test::all_finite(drop.world)) << at.x;
        EXPECT_GT(drop.world.hull_area(drop.body), 0.5 * drop.world.body(drop.body).rest_area) << at.x;
    }
}

INSTANTIATE_TEST_SUITE_P(All, ShapeMatchingEveryIntegrator, ::testing::ValuesIn(meko::test::every_integrator),
                         [](const ::testing::TestParamInfo<Integrator>& param) {
                             return meko::test::integrator_test_name(param.param);
                         });

TEST(ShapeMatching, KeepsLinearMomentumOfAFreeBody)
{
    meko::World world(meko::test::world_def({0.0, 0.0}, Integrator::symplectic_euler, 1.0 / 120.0));
    meko::BodyDef def = meko::test::body_at({0.0, 0.0}, {1.0, -2.0});
    def.shape_stiffness = 0.7;
    const BodyId body = world.add_body(meko::test::soft_square(), def);
    meko::test::collapse(world, body, 400.0, 10); // deformed, central forces: momentum unchanged
    for (int s = 0; s < 120; ++s) world.step();
    Vec2 momentum;
    for (std::size_t p = 0; p < world.particle_count(); ++p)
        momentum += world.velocity(static_cast<std::uint32_t>(p)) * world.masses()[p];
    EXPECT_NEAR(momentum.x, world.body(body).mass * 1.0, 1e-9);
    EXPECT_NEAR(momentum.y, world.body(body).mass * -2.0, 1e-9);
}

TEST(ShapeMatching, StiffnessMeansTheSameAtAnySubstepCount)
{
    // shape_stiffness sets a stiffness, not a pull per step: a deformed free body moves back alike at
    // 8 and 32 substeps (a fixed pull per step would make it 4 times stiffer).
    std::vector<double> misfits;
    for (const int substeps : {8, 32}) {
        meko::World world(
            meko::test::world_def({0.0, 0.0}, Integrator::symplectic_euler, 1.0 / 60.0, substeps));
        meko::BodyDef def = meko::test::body_at({0.0, 0.0});
        def.shape_stiffness = 0.2;
        def.stiffness_scale = 1e-3; // nearly no springs: the goal does the work
        const meko::Asset asset = meko::test::soft_square();
        const BodyId body = world.add_body(asset, def);
        meko::test::collapse(world, body, 400.0, 1);
        for (int s = 0; s < 3; ++s) world.step();
        misfits.push_back(distance_to_rigid_fit(world, body, asset));
    }
    EXPECT_GT(misfits[0], 1e-3) << misfits[1];
    EXPECT_NEAR(misfits[1], misfits[0], 0.25 * misfits[0]);
}

TEST(ShapeMatching, LinearGoalLetsTheBodyStretchKeepingItsArea)
{
    // beta = 1: a square stretched along x keeps being stretched (the fit follows it) but its area.
    meko::World world(meko::test::world_def({0.0, 0.0}, Integrator::symplectic_euler, 1.0 / 120.0));
    meko::BodyDef def = meko::test::body_at({0.0, 0.0});
    def.shape_stiffness = 1.0;
    def.shape_linear = 1.0;
    def.stiffness_scale = 1e-3;
    const BodyId body = world.add_body(meko::test::soft_square(), def);
    meko::test::push_for(world, body, 20, [&](std::uint32_t p) {
        return Vec2{4.0 * (world.position(p).x) * world.masses()[p], 0.0};
    });
    for (int s = 0; s < 5; ++s) world.step();
    const meko::Box box = world.bounding_box(body);
    EXPECT_GT(box.max.x - box.min.x, 1.05 * (box.max.y - box.min.y));
    EXPECT_NEAR(world.hull_area(body), world.body(body).rest_area, 1e-6);
}

TEST(ShapeMatching, RefusesStiffnessOutsideZeroToOne)
{
    meko::World world;
    const meko::Asset square = meko::test::soft_square();
    for (const double bad : {-0.1, 1.5, std::nan("")}) {
        meko::BodyDef def;
        def.shape_stiffness = bad;
        EXPECT_THROW(world.add_body(square, def), meko::Error) << bad;
        meko::BodyDef linear;
        linear.shape_linear = bad;
        EXPECT_THROW(world.add_body(square, linear), meko::Error) << bad;
    }
}

} // namespace
