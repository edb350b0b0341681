// Pins: a stiff body pinned at a corner swings with the period of its physical pendulum; a body
// hanging from two pins comes to rest; a pin moved along a circle is followed exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "../test_assets.hpp"
#include "meko/error.hpp"
#include "meko/world.hpp"

namespace meko::test {
namespace {

constexpr double g = 9.81;

// A stiff 3 x 3 grid square of side 0.2 m, 0.1 kg per particle.
Asset stiff_square()
{
    SpringCoefficients c;
    c.stiffness = 1e5;
    c.damping = 5.0;
    return grid_square(0.2, 3, 0.1, c);
}

WorldDef pendulum_world(Integrator integrator)
{
    WorldDef def = world_def({0.0, -g}, integrator, 1.0 / 120.0, auto_substeps);
    def.sleeping = false;
    return def;
}

// Angle of the centre of mass about the pivot, from straight down (counter-clockwise positive).
double swing_angle(const World& world, BodyId body, Vec2 pivot)
{
    const Vec2 r = world.center_of_mass(body) - pivot;
    return std::atan2(r.x, -r.y);
}

// 2 pi sqrt(I / (m g d)) of the rest shape about particle `pivot`.
double physical_pendulum_period(const World& world, BodyId id, std::uint32_t pivot)
{
    const Body& body = world.body(id);
    const Vec2 p = world.position(body.first_particle + pivot);
    double inertia = 0.0;
    for (std::uint32_t k = 0; k < body.particle_count; ++k)
        inertia += world.masses()[body.first_particle + k] *
                   length_squared(world.position(body.first_particle + k) - p);
    const double d = length(world.center_of_mass(id) - p);
    return 2.0 * std::numbers::pi * std::sqrt(inertia / (body.mass * g * d));
}

// Places the square so that its centre of mass hangs `angle` from straight below corner particle 0,
// pins that corner, swings for `seconds` and returns the measured period (mean of the intervals
// between zero crossings, doubled), with the analytic one.
struct Swing {
    double measured = 0.0, analytic = 0.0;
    bool pin_exact = true;
    bool finite = true;
};

Swing swing(Integrator integrator, double angle, double seconds)
{
    World world(pendulum_world(integrator));
    const Asset square = stiff_square();
    // Corner 0 sits at (-0.1, -0.1) from the centre: straight down from it is 135 degrees away.
    const double rest_angle = std::atan2(0.1, -0.1);
    const BodyId body =
        world.add_body(square, body_with([&](BodyDef& d) { d.rotation = angle - rest_angle; }));
    const Vec2 pivot = world.position(world.body(body).first_particle);
    Swing result;
    result.analytic = physical_pendulum_period(world, body, 0);
    world.add_pin(body, 0);
    std::vector<double> crossings;
    double last = swing_angle(world, body, pivot), last_time = 0.0;
    while (world.time() < seconds) {
        world.step();
        const double now = swing_angle(world, body, pivot);
        if ((last < 0.0) != (now < 0.0))
            crossings.push_back(last_time + (world.time() - last_time) * last / (last - now));
        last = now;
        last_time = world.time();
        result.pin_exact = result.pin_exact && world.position(world.body(body).first_particle) == pivot;
        result.finite = result.finite && std::isfinite(now);
    }
    if (crossings.size() >= 3)
        result.measured =
            2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    return result;
}

TEST(Pin, StiffBodySwingsWithThePhysicalPendulumPeriodUnderRk4)
{
    const Swing s = swing(Integrator::rk4, 0.05, 4.0);
    ASSERT_GT(s.measured, 0.0) << "the body did not swing";
    EXPECT_NEAR(s.measured / s.analytic, 1.0, 0.02)
        << "measured " << s.measured << " s, analytic " << s.analytic;
    EXPECT_TRUE(s.pin_exact);
}

class PinEveryIntegrator : public ::testing::TestWithParam<Integrator> {};

TEST_P(PinEveryIntegrator, PendulumSwingsAndThePinHolds)
{
    const Swing s = swing(GetParam(), 0.05, 4.0);
    EXPECT_TRUE(s.finite);
    EXPECT_TRUE(s.pin_exact);
    ASSERT_GT(s.measured, 0.0) << "the body did not swing";
    // Every integrator keeps the period; the dissipative ones may lose amplitude, not timing.
    EXPECT_NEAR(s.measured / s.analytic, 1.0, 0.05)
        << "measured " << s.measured << " s, analytic " << s.analytic;
}

INSTANTIATE_TEST_SUITE_P(Integrators, PinEveryIntegrator,
                         ::testing::ValuesIn(every_integrator.begin(), every_integrator.end()),
                         [](const auto& param) { return integrator_test_name(param.param); });

class TwoPins : public ::testing::TestWithParam<Integrator> {};

TEST_P(TwoPins, HangingBodyComesToRest)
{
    WorldDef def = world_def({0.0, -g}, GetParam(), 1.0 / 120.0, auto_substeps);
    def.sleeping = false; // resting, not put to sleep
    World world(def);
    SpringCoefficients c;
    c.stiffness = 2000.0;
    c.damping = 2.0;
    const BodyId body = world.add_body(grid_square(0.5, 4, 0.05, c), body_at({0.0, 1.0}));
    world.add_pin(body, 12); // the top corners: row 3, columns 0 and 3
    world.add_pin(body, 15);
    while (world.time() < 5.0) world.step();
    double fastest = 0.0, jitter = 0.0;
    std::vector<Vec2> before;
    for (std::uint32_t p = 0; p < world.particle_count(); ++p) before.push_back(world.position(p));
    for (int k = 0; k < 60; ++k) {
        world.step();
        for (std::uint32_t p = 0; p < world.particle_count(); ++p)
            fastest = std::max(fastest, length(world.velocity(p)));
    }
    for (std::uint32_t p = 0; p < world.particle_count(); ++p)
        jitter = std::max(jitter, length(world.position(p) - before[p]));
    EXPECT_LT(fastest, 1e-3) << "m/s";
    EXPECT_LT(jitter, 1e-3 * 0.5) << "m moved over the last half second";
}

// Not forward Euler: near its stable step its own growth cancels most of the springs' damping
// (a mode decays at (c / k - h) instead of c / k per unit of omega^2), so the body still rings.
INSTANTIATE_TEST_SUITE_P(Integrators, TwoPins,
                         ::testing::Values(Integrator::paper_euler, Integrator::symplectic_euler,
                                           Integrator::verlet, Integrator::rk2, Integrator::rk4,
                                           Integrator::implicit_euler, Integrator::xpbd),
                         [](const auto& param) { return integrator_test_name(param.param); });

class MovingPin : public ::testing::TestWithParam<Integrator> {};

TEST_P(MovingPin, FollowsACircleExactly)
{
    World world(pendulum_world(GetParam()));
    const BodyId body = world.add_body(stiff_square(), body_at({0.0, 0.0}));
    const PinId pin = world.add_pin(body, 4); // the centre particle
    const Vec2 centre = world.position(world.body(body).first_particle + 4);
    for (int k = 1; k <= 240; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 120.0;
        const Vec2 target = centre + Vec2{0.3 * (std::cos(a) - 1.0), 0.3 * std::sin(a)};
        world.move_pin(pin, target);
        world.step();
        ASSERT_EQ(world.position(world.body(body).first_particle + 4), target) << "step " << k;
        ASSERT_EQ(world.pin_target(pin), target);
    }
    for (std::uint32_t p = 0; p < world.particle_count(); ++p)
        ASSERT_TRUE(std::isfinite(world.position(p).x));
}

INSTANTIATE_TEST_SUITE_P(Integrators, MovingPin,
                         ::testing::ValuesIn(every_integrator.begin(), every_integrator.end()),
                         [](const auto& param) { return integrator_test_name(param.param); });

TEST(Pin, IdsAndErrors)
{
    World world(pendulum_world(Integrator::symplectic_euler));
    const BodyId body = world.add_body(stiff_square());
    EXPECT_THROW(world.add_pin(body, 9), Error); // 9 particles: 0..8
    const PinId pin = world.add_pin(body, 2);
    EXPECT_THROW(world.add_pin(body, 2), Error);
    EXPECT_EQ(world.pin_count(), 1u);
    EXPECT_THROW(world.move_pin(pin, {std::nan(""), 0.0}), Error);
    world.destroy_pin(pin);
    EXPECT_FALSE(world.is_valid(pin));
    EXPECT_THROW(world.move_pin(pin, {0.0, 0.0}), Error);
    EXPECT_EQ(world.inverse_masses()[2], 1.0 / 0.1); // free again
    const PinId again = world.add_pin(body, 2);
    EXPECT_NE(again, pin); // same slot, new generation
    world.destroy_body(body);
    EXPECT_FALSE(world.is_valid(again));
    EXPECT_EQ(world.pin_count(), 0u);
}

} // namespace
} // namespace meko::test
