#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "body_models_support.hpp"
#include "meko/error.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

namespace {

using meko::BodyId;
using meko::Integrator;
using meko::Vec2;

constexpr int ring_particles = 16;
constexpr double ring_radius = 1.0;
constexpr double ring_mass = 0.1;   // kg per particle
constexpr double gas_pressure = 10; // N/m

meko::WorldDef sleepless(meko::WorldDef def)
{
    def.sleeping = false; // the small oscillations are slower than the sleep speed
    return def;
}

// A pure gas ring (springs of zero stiffness) at `centre` in a world without gravity, kicked
// radially outward at `speed` by one step of forces.
struct BreathingRing {
    meko::World world;
    BodyId body;
    Vec2 centre;

    BreathingRing(Vec2 at, double speed, double dt)
        : world(sleepless(meko::test::world_def({0.0, 0.0}, Integrator::symplectic_euler, dt))), centre(at)
    {
        meko::BodyDef def = meko::test::body_at(at);
        def.pressure = gas_pressure;
        body = world.add_body(meko::test::ring(ring_particles, ring_radius, ring_mass, 0.0), def);
        meko::test::push_for(world, body, 1, [&](std::uint32_t p) {
            const Vec2 out = world.position(p) - centre;
            return out * (speed * ring_mass / (dt * meko::length(out)));
        });
    }

    double mean_radius() const
    {
        double sum = 0.0;
        for (std::uint32_t p = 0; p < ring_particles; ++p) sum += meko::length(world.position(p) - centre);
        return sum / ring_particles;
    }
};

// Small oscillations of a gas ring's radius: U = P0 (dA)^2 / (2 A0) with A = (n/2) r^2 sin(2 pi / n)
// and kinetic energy n m rdot^2 / 2 give omega^2 = 2 P0 sin(2 pi / n) / m.
double breathing_period()
{
    const double omega2 = 2.0 * gas_pressure * std::sin(2.0 * std::numbers::pi / ring_particles) / ring_mass;
    return 2.0 * std::numbers::pi / std::sqrt(omega2);
}

// Times of upward crossings of the rest radius over `seconds`.
std::vector<double> upward_crossings(BreathingRing& ring, double seconds)
{
    std::vector<double> crossings;
    double previous = ring.mean_radius() - ring_radius;
    const double dt = ring.world.def().dt;
    while (ring.world.time() < seconds) {
        ring.world.step();
        const double now = ring.mean_radius() - ring_radius;
        if (previous < 0.0 && now >= 0.0)
            crossings.push_back(ring.world.time() - dt * now / (now - previous));
        previous = now;
    }
    return crossings;
}

TEST(BodyPressure, RingBreathesAtTheGasLawFrequency)
{
    BreathingRing ring({0.0, 0.0}, 1e-3, 1e-4);
    const std::vector<double> crossings = upward_crossings(ring, 6.0 * breathing_period());
    ASSERT_GE(crossings.size(), 4u);
    const double measured =
        (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    EXPECT_NEAR(measured, breathing_period(), 2e-3 * breathing_period());
}

TEST(BodyPressure, GasEnergyAndMotionAreConsistent)
{
    // Large breathing (about 15% of the radius): the gas energy is the force's potential, so the total
    // stays put up to symplectic Euler's O(h) wobble.
    BreathingRing ring({0.0, 0.0}, 1.0, 1e-4);
    const double start = ring.world.kinetic_energy() + ring.world.potential_energy();
    double worst = 0.0, largest_radius = 0.0;
    while (ring.world.time() < 3.0 * breathing_period()) {
        ring.world.step();
        const double total = ring.world.kinetic_energy() + ring.world.potential_energy();
        worst = std::max(worst, std::fabs(total - start));
        largest_radius = std::max(largest_radius, ring.mean_radius());
    }
    EXPECT_GT(largest_radius, 1.1 * ring_radius);
    EXPECT_LT(worst, 1e-3 * start);
}

TEST(BodyPressure, FarFromTheOriginTheRingBreathesTheSame)
{
    BreathingRing near({0.0, 0.0}, 0.05, 1e-4);
    BreathingRing far({1e7, -1e7}, 0.05, 1e-4);
    for (int s = 0; s < 3000; ++s) {
        near.world.step();
        far.world.step();
    }
    EXPECT_NEAR(far.mean_radius(), near.mean_radius(), 1e-7);
    EXPECT_GT(near.mean_radius(), ring_radius + 1e-3); // it did move
}

TEST(BodyPressure, StableStepCountsTheGasStiffness)
{
    meko::World world(meko::test::world_def({0.0, 0.0}, Integrator::symplectic_euler, 1.0 / 60.0));
    meko::BodyDef def = meko::test::body_at({0.0, 0.0});
    def.pressure = gas_pressure;
    const BodyId body = world.add_body(meko::test::ring(ring_particles, ring_radius, ring_mass, 0.0), def);
    // The breathing mode's omega^2 with the gas as stiff as at 70% of its area, plus the largest
    // pressure (at zero area, P0 (2 / 0.7 - 1)) over a particle's mass: h = 2 / omega.
    const double breathing =
        2.0 * gas_pressure * std::sin(2.0 * std::numbers::pi / ring_particles) / ring_mass;
    const double omega2 = breathing / (0.7 * 0.7) + gas_pressure * (1.0 / 0.7 - 1.0) / ring_mass;
    EXPECT_NEAR(world.stable_step(body), 2.0 / std::sqrt(omega2), 1e-9);
}

TEST(BodyPressure, NoPressureAddsNoEnergyAndNoForce)
{
    meko::World world(meko::test::world_def({0.0, 0.0}, Integrator::symplectic_euler, 1e-3));
    const BodyId body = world.add_body(meko::test::ring(ring_particles, ring_radius, ring_mass, 0.0),
                                       meko::test::body_at({}));
    meko::test::collapse(world, body, 5.0, 50);
    world.step(); // no external force: what is left would be the gas's
    EXPECT_EQ(world.potential_energy(), 0.0);
    for (double f : world.forces_x()) EXPECT_EQ(f, 0.0);
}

TEST(BodyPressure, RefusesNegativeOrNonFinitePressure)
{
    meko::World world;
    const meko::Asset ring = meko::test::ring(8, 1.0, 1.0, 10.0);
    for (const double bad : {-1.0, std::nan(""), static_cast<double>(INFINITY)}) {
        meko::BodyDef def;
        def.pressure = bad;
        EXPECT_THROW(world.add_body(ring, def), meko::Error) << bad;
    }
}

// The soft square dropped on the ground, with and without gas, for `seconds`.
double rest_area_error(Integrator integrator, double pressure, double seconds)
{
    meko::World world(meko::test::world_def({0.0, -9.81}, integrator, 1.0 / 120.0, meko::auto_substeps));
    meko::BodyDef def = meko::test::body_at({0.0, 0.8});
    if (pressure > 0.0) def.pressure = pressure;
    const BodyId body = world.add_body(meko::test::soft_square(12.0), def);
    const std::vector<Vec2> ground{{-3.0, 0.0}, {3.0, 0.0}};
    world.add_obstacle(ground);
    while (world.time() < seconds) world.step();
    EXPECT_TRUE(meko::test::all_finite(world));
    return std::fabs(world.hull_area(body) - world.body(body).rest_area) / world.body(body).rest_area;
}

TEST(BodyPressure, GasKeepsADroppedBodysAreaWithinFivePercent)
{
    const double without = rest_area_error(Integrator::symplectic_euler, 0.0, 4.0);
    EXPECT_GT(without, 0.05); // the springs alone let it sag
    EXPECT_LT(rest_area_error(Integrator::symplectic_euler, 400.0, 4.0), 0.05);
}

class PressureEveryIntegrator : public ::testing::TestWithParam<Integrator> {};

TEST_P(PressureEveryIntegrator, KeepsTheAreaOfTheDroppedBody)
{
    EXPECT_LT(rest_area_error(GetParam(), 400.0, 4.0), 0.05);
}

TEST_P(PressureEveryIntegrator, CrushedFlatBodyReinflatesNearAndFarFromTheOrigin)
{
    for (const Vec2 at : {Vec2{0.0, 0.6}, Vec2{1e6, 1e6 + 0.6}}) {
        meko::World world(meko::test::world_def({0.0, -9.81}, GetParam(), 1.0 / 120.0, meko::auto_substeps));
        meko::BodyDef def = meko::test::body_at(at);
        def.pressure = 400.0;
        const BodyId body = world.add_body(meko::test::soft_square(), def);
        const std::vector<Vec2> ground{{at.x - 3.0, at.y - 0.6}, {at.x + 3.0, at.y - 0.6}};
        world.add_obstacle(ground);
        meko::test::crush_flat(world, body, 2000.0, 120);
        ASSERT_TRUE(meko::test::all_finite(world)) << "crushed at " << at.x;
        EXPECT_LT(world.hull_area(body), 0.3 * world.body(body).rest_area) << "not crushed at " << at.x;
        for (int s = 0; s < 480; ++s) world.step(); // released
        ASSERT_TRUE(meko::test::all_finite(world)) << "released at " << at.x;
        EXPECT_GT(world.hull_area(body), 0.9 * world.body(body).rest_area) << "released at " << at.x;
    }
}

TEST_P(PressureEveryIntegrator, CollapsedAndInvertedBodyStaysFiniteNearAndFarFromTheOrigin)
{
    for (const Vec2 at : {Vec2{0.0, 0.0}, Vec2{1e6, 1e6}}) {
        meko::World world(meko::test::world_def({0.0, 0.0}, GetParam(), 1.0 / 120.0, meko::auto_substeps));
        meko::BodyDef def = meko::test::body_at(at);
        def.pressure = 400.0;
        const BodyId body = world.add_body(meko::test::soft_square(), def);
        meko::test::collapse(world, body, 400.0, 60); // through a point and inside out, and back
        ASSERT_TRUE(meko::test::all_finite(world)) << "collapsed at " << at.x;
        const double released = world.kinetic_energy() + world.potential_energy();
        for (int s = 0; s < 480; ++s) world.step();
        ASSERT_TRUE(meko::test::all_finite(world)) << "released at " << at.x;
        // No energy from nowhere (the explicit integrators' error is small at auto substeps).
        EXPECT_LT(world.kinetic_energy() + world.potential_energy(), 1.5 * released + 1.0) << at.x;
    }
}

INSTANTIATE_TEST_SUITE_P(All, PressureEveryIntegrator, ::testing::ValuesIn(meko::test::every_integrator),
                         [](const ::testing::TestParamInfo<Integrator>& param) {
                             return meko::test::integrator_test_name(param.param);
                         });

} // namespace

namespace {

// Pressure and shape matching are computed body by body, each by one thread: the same bits with
// any number of workers.
TEST(BodyModels, SameBitsWithAnyWorkerCount)
{
    const auto run = [](int workers) {
        meko::WorldDef def = meko::test::world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 120.0,
                                                   meko::auto_substeps);
        def.workers = workers;
        meko::World world(def);
        for (int k = 0; k < 8; ++k) {
            meko::BodyDef body = meko::test::body_at({1.3 * k, 0.8 + 0.2 * k});
            body.pressure = 100.0 * (k % 3);
            if (k % 2 == 1) body.shape_stiffness = 0.3;
            world.add_body(meko::test::soft_square(), body);
        }
        const std::vector<Vec2> ground{{-2.0, 0.0}, {12.0, 0.0}};
        world.add_obstacle(ground);
        for (int s = 0; s < 240; ++s) world.step();
        std::vector<double> state(world.positions_x().begin(), world.positions_x().end());
        state.insert(state.end(), world.velocities_y().begin(), world.velocities_y().end());
        return state;
    };
    const std::vector<double> one = run(1);
    EXPECT_EQ(run(2), one);
    EXPECT_EQ(run(3), one);
}

} // namespace
