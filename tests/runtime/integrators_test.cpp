#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

// A body with no spring forces: every particle falls freely.
Asset loose_particles()
{
    return test::grid_square(1.0, 2, 1.0, {0.0, 0.0, 0.0, 0.0});
}

// Free fall p0 + v0 t + g t^2 / 2 for the second-order and higher methods; the first-order ones
// follow their own exact discrete sums: x_n = x0 + v0 t + g dt^2 n (n + 1) / 2 (kick first) or
// n (n - 1) / 2 (drift first).
TEST(Integrators, FreeFallMatchesTheAnalyticOrDiscreteSolution)
{
    const Vec2 g{0.5, -9.81};
    const Vec2 v0{3.0, 7.0};
    const Vec2 p0{-2.0, 10.0};
    const double dt = 1.0 / 64.0;
    const int n = 200;
    for (Integrator integrator : test::every_integrator) {
        World world(test::world_def(g, integrator, dt));
        world.add_body(loose_particles(), test::body_at(p0, v0));
        const Vec2 start = world.position(0);
        for (int s = 0; s < n; ++s) world.step();
        const double t = n * dt;
        double quadratic = t * t / 2.0;
        if (integrator == Integrator::paper_euler || integrator == Integrator::implicit_euler ||
            integrator == Integrator::xpbd)
            quadratic = dt * dt * n * (n + 1) / 2.0;
        if (integrator == Integrator::euler || integrator == Integrator::symplectic_euler)
            quadratic = dt * dt * n * (n - 1) / 2.0;
        const Vec2 expected = start + v0 * t + g * quadratic;
        EXPECT_NEAR(world.position(0).x, expected.x, 1e-12 * std::abs(expected.x) + 1e-12)
            << to_string(integrator);
        EXPECT_NEAR(world.position(0).y, expected.y, 1e-12 * std::abs(expected.y) + 1e-12)
            << to_string(integrator);
        EXPECT_NEAR(world.velocity(0).y, v0.y + g.y * t, 1e-12 * std::abs(g.y * t)) << to_string(integrator);
    }
}

// Oscillator x'' = -omega^2 x - 2 zeta omega x' of a lone spring's relative coordinate, from rest at
// x = A: x = A e^(-zeta omega t) (cos w t + zeta omega / w sin w t), w the damped frequency (omega
// when zeta = 0). Returns the error of the stretch and its rate after `period_count` periods.
double oscillator_error(Integrator integrator, double dt, double period_count, double zeta = 0.0)
{
    const double k = 30.0, m1 = 1.0, m2 = 2.0;
    const double mu = m1 * m2 / (m1 + m2);
    const double omega = std::sqrt(k / mu);
    const double c = 2.0 * zeta * omega * mu;
    const double w = omega * std::sqrt(1.0 - zeta * zeta);
    const double amplitude = 0.1;
    World world(test::world_def({0.0, 0.0}, integrator, dt));
    world.add_body(test::lone_spring(m1, m2, 1.0, 1.0 + amplitude, {k, c, 0.0, 0.0}));
    const int steps = static_cast<int>(std::lround(period_count * 2.0 * std::numbers::pi / w / dt));
    for (int s = 0; s < steps; ++s) world.step();
    const double t = steps * dt;
    const double decay = amplitude * std::exp(-zeta * omega * t);
    const double exact = decay * (std::cos(w * t) + zeta * omega / w * std::sin(w * t));
    const double exact_rate = -decay * omega * omega / w * std::sin(w * t);
    const double stretch = world.spring_length(0) - 1.0;
    const double rate = world.velocity(1).x - world.velocity(0).x;
    return std::hypot(stretch - exact, (rate - exact_rate) / omega);
}

TEST(Integrators, ObservedConvergenceOrderMatchesTheory)
{
    const struct {
        Integrator integrator;
        double order;
        double dt;
    } cases[] = {
        {Integrator::paper_euler, 1.0, 2e-4},
        {Integrator::euler, 1.0, 1e-4},
        {Integrator::symplectic_euler, 1.0, 2e-4},
        {Integrator::verlet, 2.0, 4e-3},
        {Integrator::rk2, 2.0, 4e-3},
        {Integrator::rk4, 4.0, 2e-2},
    };
    for (const auto& c : cases) {
        const double coarse = oscillator_error(c.integrator, c.dt, 2.3);
        const double fine = oscillator_error(c.integrator, c.dt / 2.0, 2.3);
        const double observed = std::log2(coarse / fine);
        EXPECT_NEAR(observed, c.order, 0.2) << to_string(c.integrator) << " errors " << coarse << " " << fine;
    }
}

// The orders docs/runtime.md lists, with damping on (damping ratio 0.2; verlet stays second order: its second
// half kick sees damping at the predicted end velocity).
TEST(Integrators, ObservedOrderWithDampingMatchesTheDocs)
{
    const struct {
        Integrator integrator;
        double order;
        double dt;
    } cases[] = {
        {Integrator::paper_euler, 1.0, 2e-4},
        {Integrator::euler, 1.0, 1e-4},
        {Integrator::symplectic_euler, 1.0, 2e-4},
        {Integrator::verlet, 2.0, 4e-3},
        {Integrator::rk2, 2.0, 4e-3},
        {Integrator::rk4, 4.0, 2e-2},
        {Integrator::implicit_euler, 1.0, 2e-4},
        {Integrator::xpbd, 1.0, 2e-4},
    };
    for (const auto& c : cases) {
        const double coarse = oscillator_error(c.integrator, c.dt, 1.3, 0.2);
        const double fine = oscillator_error(c.integrator, c.dt / 2.0, 1.3, 0.2);
        const double observed = std::log2(coarse / fine);
        EXPECT_NEAR(observed, c.order, 0.2) << to_string(c.integrator) << " errors " << coarse << " " << fine;
    }
}

TEST(Integrators, UndampedSymplecticMethodsKeepEnergyBounded)
{
    for (Integrator integrator :
         {Integrator::symplectic_euler, Integrator::paper_euler, Integrator::verlet}) {
        // Weightless: free fall alone makes first-order energy drift linearly (g^2 dt t / 2).
        World world(test::world_def({0.0, 0.0}, integrator, 0.01));
        world.add_body(test::grid_square(1.0, 3, 0.2, {50.0, 0.0, 0.0, 0.0}));
        world.apply_force(0, {-20.0, -20.0}); // kick one particle so the springs carry energy
        world.step();
        const double e0 = world.kinetic_energy() + world.potential_energy();
        double lowest = e0;
        double highest = e0;
        for (int s = 0; s < 100000; ++s) {
            world.step();
            const double e = world.kinetic_energy() + world.potential_energy();
            lowest = std::min(lowest, e);
            highest = std::max(highest, e);
        }
        EXPECT_GT(e0, 0.1);
        EXPECT_LT(highest, 1.5 * e0) << to_string(integrator);
        EXPECT_GT(lowest, 0.5 * e0) << to_string(integrator);
    }
}

TEST(Integrators, ForwardEulerGainsEnergyWhereSymplecticDoesNot)
{
    const auto energy_after = [](Integrator integrator) {
        World world(test::world_def({0.0, 0.0}, integrator, 0.01));
        world.add_body(test::lone_spring(1.0, 1.0, 1.0, 1.2, {100.0, 0.0, 0.0, 0.0}));
        for (int s = 0; s < 2000; ++s) world.step();
        return world.kinetic_energy() + world.potential_energy();
    };
    const double e0 = 0.5 * 100.0 * 0.2 * 0.2;
    EXPECT_GT(energy_after(Integrator::euler), 2.0 * e0);
    EXPECT_NEAR(energy_after(Integrator::symplectic_euler), e0, 0.1 * e0);
}

} // namespace
} // namespace meko
