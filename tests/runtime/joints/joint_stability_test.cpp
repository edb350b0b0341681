// What attachments add to the stable step: a pair joined by a stiff attachment is stable at 0.9x
// its predicted step and diverges at 1.5x with every explicit integrator; auto substeps count it.

#include <gtest/gtest.h>

#include <cmath>

#include "../test_assets.hpp"
#include "meko/world.hpp"

namespace meko::test {
namespace {

struct Pair {
    World world;
    BodyId a, b;
};

Pair stiff_pair(Integrator integrator, double dt, int substeps)
{
    WorldDef def = world_def({}, integrator, dt, substeps);
    def.sleeping = false;
    def.contact.bodies = false;
    Pair pair{World(def), {}, {}};
    SpringCoefficients c;
    c.stiffness = 500.0;
    c.damping = 0.5;
    pair.a = pair.world.add_body(grid_square(0.4, 3, 0.2, c), body_at({0.0, 0.0}, {1.0, 0.0}));
    pair.b = pair.world.add_body(grid_square(0.4, 3, 0.2, c), body_at({0.5, 0.0}, {-1.0, 0.0}));
    AttachmentDef joint;
    joint.a = particle_point(pair.a, 5); // the right middle of a, the left middle of b
    joint.b = particle_point(pair.b, 3);
    joint.stiffness = 1e6;
    joint.damping = 100.0; // forward Euler's step is c / k: within 256 substeps of 1/120 s
    pair.world.add_attachment(joint);
    return pair;
}

// Stable: the energy never grows past twice its start (the springs only lose it); unstable runs
// grow it geometrically, past a thousand times.
bool stays_finite(Pair& pair, int steps)
{
    const auto energy = [&] { return pair.world.kinetic_energy() + pair.world.potential_energy(); };
    const double start = energy();
    for (int k = 0; k < steps; ++k) {
        pair.world.step();
        if (!(energy() < 1e3 * start)) return false;
    }
    return energy() < 2.0 * start;
}

class StiffPair : public ::testing::TestWithParam<Integrator> {};

TEST_P(StiffPair, PredictionCountsTheAttachment)
{
    Pair probe = stiff_pair(GetParam(), 1.0 / 120.0, auto_substeps);
    const double predicted = probe.world.stable_step(probe.a);
    ASSERT_GT(predicted, 0.0);
    ASSERT_TRUE(std::isfinite(predicted));
    EXPECT_TRUE(stays_finite(probe, 240)) << "auto substeps: " << probe.world.substeps();
    Pair under = stiff_pair(GetParam(), 0.9 * predicted, 1);
    EXPECT_TRUE(stays_finite(under, 4000)) << "0.9x the predicted step " << predicted << " s";
    Pair over = stiff_pair(GetParam(), 1.5 * predicted, 1);
    EXPECT_FALSE(stays_finite(over, 4000)) << "1.5x the predicted step " << predicted << " s";
}

INSTANTIATE_TEST_SUITE_P(Explicit, StiffPair,
                         ::testing::Values(Integrator::paper_euler, Integrator::euler,
                                           Integrator::symplectic_euler, Integrator::verlet, Integrator::rk2,
                                           Integrator::rk4),
                         [](const auto& param) { return integrator_test_name(param.param); });

TEST(StiffPair, AutoSubstepsGrowWithTheAttachment)
{
    Pair pair = stiff_pair(Integrator::symplectic_euler, 1.0 / 120.0, auto_substeps);
    const int joined = pair.world.substeps();
    WorldDef def = world_def({}, Integrator::symplectic_euler, 1.0 / 120.0, auto_substeps);
    World alone(def);
    SpringCoefficients c;
    c.stiffness = 500.0;
    c.damping = 0.5;
    alone.add_body(grid_square(0.4, 3, 0.2, c));
    EXPECT_GT(joined, 10 * alone.substeps());
}

} // namespace
} // namespace meko::test
