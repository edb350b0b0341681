// Stable steps per integrator, automatic substeps, the stability warning, and the frame rules of
// update(): forces kept for a step, variable frames clamped and split.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

TEST(StableStep, MatchesTheClosedFormsOfOneMode)
{
    const double omega2 = 400.0, damping = 6.0;
    // Symplectic Euler and the paper's order: h^2 omega^2 + 2 h damping = 4.
    const double symplectic = 4.0 / (damping + std::sqrt(damping * damping + 4.0 * omega2));
    EXPECT_NEAR(stable_step(Integrator::symplectic_euler, omega2, damping), symplectic, 1e-9 * symplectic);
    EXPECT_NEAR(stable_step(Integrator::paper_euler, omega2, damping), symplectic, 1e-9 * symplectic);
    // Undamped: 2 / omega for symplectic Euler and Verlet, 2 sqrt(2) / omega for rk4.
    EXPECT_NEAR(stable_step(Integrator::symplectic_euler, omega2, 0.0), 0.1, 1e-10);
    EXPECT_NEAR(stable_step(Integrator::verlet, omega2, 0.0), 0.1, 1e-10);
    EXPECT_NEAR(stable_step(Integrator::rk4, omega2, 0.0), std::sqrt(8.0) / 20.0, 1e-10);
    // Forward Euler: |1 + h z|^2 = 1 - h damping + h^2 omega^2 <= 1, so h <= damping / omega^2.
    EXPECT_NEAR(stable_step(Integrator::euler, omega2, damping), damping / omega2, 1e-10);
    EXPECT_LT(stable_step(Integrator::euler, omega2, 0.0), 1e-6 * symplectic); // never, in effect
    EXPECT_EQ(stable_step(Integrator::implicit_euler, omega2, damping), infinity);
    EXPECT_EQ(stable_step(Integrator::xpbd, omega2, damping), infinity);
    EXPECT_EQ(stable_step(Integrator::rk4, 0.0, 0.0), infinity);
}

// A 2 m lone spring between 1 kg particles, k = 100 N/m: omega^2 = k (1/m1 + 1/m2) = 200.
Asset lone_spring_with_mode(double damping)
{
    Asset asset = test::lone_spring(1.0, 1.0, 1.0, 1.0, {100.0, damping, 0.0, 0.0});
    asset.metrics.critical_omega2 = 200.0;
    asset.metrics.critical_damping = 2.0 * damping;
    return asset;
}

TEST(AutoSubsteps, AreTheFewestWithinTheMargin)
{
    WorldDef def;
    def.dt = 1.0 / 30.0;
    World world(def);
    EXPECT_EQ(world.substeps(), 1); // no body yet
    BodyDef stiff;
    stiff.stiffness_scale = 100.0;
    const BodyId id = world.add_body(lone_spring_with_mode(1.0), stiff);
    const double allowed = World::substep_margin * world.stable_step(id);
    EXPECT_NEAR(world.stable_step(id), stable_step(Integrator::symplectic_euler, 2e4, 2.0), 1e-12);
    EXPECT_LE(def.dt / world.substeps(), allowed);
    EXPECT_GT(def.dt / (world.substeps() - 1), allowed);
    EXPECT_FALSE(world.stability_warning());
}

// implicit-euler takes one step; xpbd, stable at any step too, takes symplectic Euler's count so that
// its one iteration per substep holds the body's shape.
TEST(AutoSubsteps, ImplicitEulerTakesOneAndXpbdTheExplicitCount)
{
    const auto substeps_with = [](Integrator integrator) {
        WorldDef def;
        def.integrator = integrator;
        def.dt = 1.0 / 30.0;
        World world(def);
        BodyDef stiff;
        stiff.stiffness_scale = 1000.0;
        const BodyId id = world.add_body(lone_spring_with_mode(1.0), stiff);
        EXPECT_FALSE(world.stability_warning());
        EXPECT_EQ(world.stable_step(id), infinity);
        return world.substeps();
    };
    EXPECT_EQ(substeps_with(Integrator::implicit_euler), 1);
    WorldDef def;
    def.dt = 1.0 / 30.0;
    World symplectic(def);
    BodyDef stiff;
    stiff.stiffness_scale = 1000.0;
    symplectic.add_body(lone_spring_with_mode(1.0), stiff);
    EXPECT_GT(symplectic.substeps(), 1);
    EXPECT_EQ(substeps_with(Integrator::xpbd), symplectic.substeps());
}

TEST(AutoSubsteps, AssetsWithoutARecordedModeGetASafeBound)
{
    // Gershgorin's bound for one horizontal spring is exact: 2 k (1 + 0) / m = omega^2.
    WorldDef def;
    World world(def);
    const BodyId id = world.add_body(test::lone_spring(1.0, 1.0, 1.0, 1.0, {100.0, 0.0, 0.0, 0.0}));
    EXPECT_NEAR(world.stable_step(id), 2.0 / std::sqrt(200.0), 1e-9);
    // On a grid it may only be shorter than the true step (here: meshgen's would be about 0.7x).
    World grid_world(def);
    const Asset grid = test::grid_square(1.0, 4, 0.1, {1000.0, 0.0, 0.0, 0.0});
    const BodyId g = grid_world.add_body(grid);
    EXPECT_LT(grid_world.stable_step(g), 2.0 / std::sqrt(2.0 * 1000.0 / 0.1));
    EXPECT_GT(grid_world.stable_step(g), 0.0);
}

TEST(StabilityWarning, NamesTheBodyAndTheSubstepsThatWouldDo)
{
    WorldDef def;
    def.dt = 1.0 / 30.0;
    def.substeps = 2;
    World world(def);
    world.add_body(lone_spring_with_mode(0.0));
    BodyDef stiff;
    stiff.stiffness_scale = 100.0;
    const BodyId bad = world.add_body(lone_spring_with_mode(0.0), stiff);
    const auto warning = world.stability_warning();
    ASSERT_TRUE(warning);
    EXPECT_EQ(warning->body, bad);
    EXPECT_EQ(warning->step, def.dt / 2.0);
    EXPECT_EQ(warning->stable_step, world.stable_step(bad));
    // 2 / sqrt(2e4) = 14.1 ms, within the 0.8 margin 11.3 ms: 33.3 ms needs 3 substeps.
    EXPECT_EQ(warning->substeps_needed, 3);
    def.substeps = 3;
    World fixed(def);
    fixed.add_body(lone_spring_with_mode(0.0), stiff);
    EXPECT_FALSE(fixed.stability_warning());
}

TEST(AutoSubsteps, KeepAStiffBodyFiniteWhereOneStepExplodes)
{
    const auto final_length = [](int substeps) {
        WorldDef def;
        def.dt = 1.0 / 30.0;
        def.substeps = substeps;
        def.gravity = {};
        World world(def);
        BodyDef stiff;
        stiff.stiffness_scale = 100.0;
        world.add_body(test::lone_spring(1.0, 1.0, 1.0, 1.2, {100.0, 1.0, 0.0, 0.0}), stiff);
        for (int k = 0; k < 300; ++k) world.step();
        return world.spring_length(0);
    };
    EXPECT_NEAR(final_length(auto_substeps), 1.0, 1e-3);
    EXPECT_FALSE(std::abs(final_length(1) - 1.0) < 1.0); // blown up, or NaN
}

TEST(Update, KeepsForcesUntilAStepUsesThem)
{
    WorldDef def;
    def.dt = 0.01;
    def.gravity = {};
    World world(def);
    world.add_body(test::grid_square(1.0, 2, 1.0));
    world.apply_body_force(world.bodies()[0].id, {4.0, 0.0}); // 1 m/s^2 on 4 kg
    EXPECT_EQ(world.update(0.004), 0);                        // too short for a fixed step
    EXPECT_EQ(world.update(0.006), 1);
    EXPECT_NEAR(world.velocity(0).x, 0.01, 1e-12);
    EXPECT_EQ(world.update(0.01), 1); // cleared after the step that used it
    EXPECT_NEAR(world.velocity(0).x, 0.01, 1e-12);
}

TEST(Update, VariableFramesAreClampedAndSplitIntoStableSteps)
{
    WorldDef def;
    def.stepping = TimeStepping::variable;
    def.gravity = {};
    World world(def);
    BodyDef stiff;
    stiff.stiffness_scale = 100.0;
    const BodyId id = world.add_body(lone_spring_with_mode(1.0), stiff);
    const int steps = world.update(0.5); // a hitch: counts as max_frame_seconds
    EXPECT_NEAR(world.time(), def.max_frame_seconds, 1e-15);
    EXPECT_LE(def.max_frame_seconds / steps, World::substep_margin * world.stable_step(id));
    EXPECT_GT(def.max_frame_seconds / (steps - 1), World::substep_margin * world.stable_step(id));
    EXPECT_EQ(world.update(0.001), 1); // a short frame is stable in one step, as in the paper
}

} // namespace
} // namespace meko
