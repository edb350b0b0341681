#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

WorldDef weightless(Integrator integrator, double dt)
{
    WorldDef def;
    def.gravity = {0.0, 0.0};
    def.integrator = integrator;
    def.dt = dt;
    def.substeps = 1;
    return def;
}

// One forward-Euler step from rest with known velocities exposes the force of the source paper's
// eq. (1) (docs/paper.md, section 3) plus damping: F_0 = (-k (L - d) - c (v_0 - v_1).u) u with u
// from particle 1 to particle 0.
TEST(Springs, ForceIsHookePlusDampingAlongTheSpring)
{
    const double k = 40.0;
    const double c = 3.0;
    const Asset asset = test::lone_spring(2.0, 5.0, 1.0, 1.25, {k, c, 0.0, 0.0});
    // Particles 0 and 1 lie on the x axis, particle 0 on the left: u = (p0 - p1)/|p0 - p1| = (-1, 0).
    World w(weightless(Integrator::euler, 1e-3));
    w.add_body(asset);
    w.step();
    const double f0 = -k * 0.25 * -1.0; // stretched by 0.25: pulls particle 0 to the right
    EXPECT_NEAR(w.forces_x()[0], f0, 1e-12);
    EXPECT_NEAR(w.forces_x()[1], -f0, 1e-12);
    EXPECT_NEAR(w.forces_y()[0], 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(w.forces_x()[2], 0.0);

    // Damping: give the particles velocities 0.7 and -0.2 with one huge force over a negligible
    // step (forward Euler does not move them in that step). Then (v0 - v1).u = -0.9 and
    // F0 = (-k 0.25 - c (-0.9)) u.
    const double h = 1e-9;
    World d(weightless(Integrator::euler, h));
    d.add_body(asset);
    d.apply_force(0, {0.7 * 2.0 / h, 0.0});
    d.apply_force(1, {-0.2 * 5.0 / h, 0.0});
    d.step();
    ASSERT_NEAR(d.velocity(0).x, 0.7, 1e-8);
    ASSERT_NEAR(d.velocity(1).x, -0.2, 1e-8);
    d.step();
    EXPECT_NEAR(d.forces_x()[0], (-k * 0.25 - c * -0.9) * -1.0, 1e-6);
    EXPECT_NEAR(d.forces_x()[1], (-k * 0.25 - c * -0.9) * 1.0, 1e-6);
}

TEST(Springs, CompressedSpringPushesApart)
{
    const Asset asset = test::lone_spring(1.0, 1.0, 1.0, 0.5, {10.0, 0.0, 0.0, 0.0});
    World world(weightless(Integrator::euler, 1e-3));
    world.add_body(asset);
    world.step();
    EXPECT_NEAR(world.forces_x()[0], -5.0, 1e-12); // particle 0 (left) pushed left
    EXPECT_NEAR(world.forces_x()[1], 5.0, 1e-12);
}

TEST(Springs, StretchLimitUsesStretchCoefficientsOnlyWhileLonger)
{
    const test::SpringCoefficients c{10.0, 0.0, 1000.0, 0.0};
    World stretched(weightless(Integrator::euler, 1e-3));
    stretched.add_body(test::lone_spring(1.0, 1.0, 1.0, 1.1, c));
    stretched.step();
    EXPECT_NEAR(stretched.forces_x()[0], 1000.0 * 0.1, 1e-9);

    World compressed(weightless(Integrator::euler, 1e-3));
    compressed.add_body(test::lone_spring(1.0, 1.0, 1.0, 0.9, c));
    compressed.step();
    EXPECT_NEAR(compressed.forces_x()[0], -10.0 * 0.1, 1e-9);

    World switched_off(weightless(Integrator::euler, 1e-3));
    switched_off.add_body(test::lone_spring(1.0, 1.0, 1.0, 1.1, c),
                          test::body_with([](BodyDef& d) { d.stretch_limit = false; }));
    switched_off.step();
    EXPECT_NEAR(switched_off.forces_x()[0], 10.0 * 0.1, 1e-9);
}

TEST(Springs, StretchLimitOnAnAssetWithoutStretchCoefficientsKeepsTheBaseOnes)
{
    // Baked without the feature, the stretch coefficients are 0: turning the limit on in the body
    // definition must not make a stretched spring go slack.
    const test::SpringCoefficients c{10.0, 2.0, 0.0, 0.0};
    World world(weightless(Integrator::euler, 1e-3));
    world.add_body(test::lone_spring(1.0, 1.0, 1.0, 1.1, c),
                   test::body_with([](BodyDef& d) { d.stretch_limit = true; }));
    world.step();
    EXPECT_NEAR(world.forces_x()[0], 10.0 * 0.1, 1e-9);
    EXPECT_EQ(world.stretch_stiffness(world.bodies()[0].id)[0], 10.0);
    EXPECT_EQ(world.stretch_damping(world.bodies()[0].id)[0], 2.0);
}

// Period between downward zero crossings of the stretch, interpolated linearly.
double measured_angular_frequency(World& world, double dt, int steps)
{
    double previous = world.spring_length(0) - 1.0;
    double first_crossing = -1.0;
    double last_crossing = -1.0;
    int periods = -1;
    for (int s = 1; s <= steps; ++s) {
        world.step();
        const double stretch = world.spring_length(0) - 1.0;
        if (previous > 0.0 && stretch <= 0.0) {
            const double t = (s - 1 + previous / (previous - stretch)) * dt;
            if (first_crossing < 0.0) first_crossing = t;
            last_crossing = t;
            ++periods;
        }
        previous = stretch;
    }
    return 2.0 * std::numbers::pi * periods / (last_crossing - first_crossing);
}

TEST(Springs, TwoParticlesOscillateAtTheReducedMassFrequency)
{
    const double k = 50.0;
    for (const auto& [m1, m2] : {std::pair{1.0, 1.0}, std::pair{1.0, 4.0}, std::pair{0.2, 3.0}}) {
        const double mu = m1 * m2 / (m1 + m2);
        const double omega = std::sqrt(k / mu);
        const double dt = 1e-3 * 2.0 * std::numbers::pi / omega;
        World world(weightless(Integrator::rk4, dt));
        world.add_body(test::lone_spring(m1, m2, 1.0, 1.1, {k, 0.0, 0.0, 0.0}));
        EXPECT_NEAR(measured_angular_frequency(world, dt, 10500), omega, 1e-5 * omega) << m1 << " " << m2;
    }
}

} // namespace
} // namespace meko
