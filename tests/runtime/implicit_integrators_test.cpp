// implicit-euler and xpbd: stable at steps far beyond the explicit bound, where they must still
// hold a stiff body up on a floor without sinking or collapsing.

#include <gtest/gtest.h>

#include <cmath>

#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

struct Resting {
    bool finite = true;
    double lowest = 0.0;     // lowest particle (m); the floor is at 0
    double area_ratio = 0.0; // hull area over rest area
};

// A 1 m, 5 x 5 particle square at 100x meko's default raw stiffness (2000 N/m), dropped
// onto a floor and stepped `steps` times at one 1/30 s step per frame.
Resting rest_on_floor(Integrator integrator, int steps)
{
    WorldDef def;
    def.integrator = integrator;
    def.dt = 1.0 / 30.0;
    def.substeps = 1;
    def.sleeping = false; // integrated every step, not put to sleep once it rests
    World world(def);
    const Vec2 floor[] = {{-10.0, 0.0}, {10.0, 0.0}};
    world.add_obstacle(floor);
    BodyDef body = test::body_at({0.0, 0.55});
    body.stiffness_scale = 100.0;
    const BodyId id = world.add_body(test::grid_square(1.0, 5, 0.04, {2000.0, 10.0, 0.0, 0.0}), body);
    Resting r;
    for (int k = 0; k < steps; ++k) world.step();
    r.lowest = world.bounding_box(id).min.y;
    for (std::size_t p = 0; p < world.particle_count(); ++p)
        r.finite = r.finite && std::isfinite(world.positions_x()[p]) && std::isfinite(world.positions_y()[p]);
    r.area_ratio = world.hull_area(id) / world.body(id).rest_area;
    return r;
}

class StiffBodyAtThirtyHertz : public testing::TestWithParam<Integrator> {};

TEST_P(StiffBodyAtThirtyHertz, RestsOnTheFloorForAHundredThousandSteps)
{
    const Resting r = rest_on_floor(GetParam(), 100000);
    EXPECT_TRUE(r.finite);
    EXPECT_GT(r.lowest, -0.01);          // not sunk through the floor
    EXPECT_NEAR(r.area_ratio, 1.0, 0.3); // neither collapsed nor blown up
}

INSTANTIATE_TEST_SUITE_P(Unconditional, StiffBodyAtThirtyHertz,
                         testing::Values(Integrator::implicit_euler, Integrator::xpbd),
                         [](const testing::TestParamInfo<Integrator>& param) {
                             return param.param == Integrator::xpbd ? std::string("xpbd")
                                                                    : std::string("implicit_euler");
                         });

// The same body and step with an explicit integrator: far beyond its stable step, it explodes.
TEST(ExplicitStiffBodyAtThirtyHertz, ExplodesWithSymplecticEulerAtOneStep)
{
    const Resting r = rest_on_floor(Integrator::symplectic_euler, 300);
    EXPECT_FALSE(r.finite && std::abs(r.area_ratio - 1.0) < 0.3);
}

// Backward Euler's one Newton step on a linear spring is the exact backward Euler step:
// (m + h c + h^2 k) dv = h (f - h k v) for the relative coordinate of a lone spring.
TEST(ImplicitEuler, OneStepOfALoneSpringIsTheBackwardEulerStep)
{
    const double k = 50.0, c = 2.0, h = 0.1, mu = 0.5; // two 1 kg particles
    WorldDef def;
    def.integrator = Integrator::implicit_euler;
    def.dt = h;
    def.gravity = {};
    World world(def);
    world.add_body(test::lone_spring(1.0, 1.0, 1.0, 1.2, {k, c, 0.0, 0.0}));
    world.step();
    // Relative stretch x = 0.2, rate 0: mu dv = h (-k x) / (1 + h c / mu + h^2 k / mu) in reduced form.
    const double dv = h * (-k * 0.2) / (mu + h * c + h * h * k);
    EXPECT_NEAR(world.velocity(1).x - world.velocity(0).x, dv, 1e-9);
    EXPECT_NEAR(world.spring_length(0) - 1.0, 0.2 + h * dv, 1e-9);
}

// XPBD's displacement form keeps velocities exact far from the origin.
TEST(Xpbd, FreeFallFarFromTheOriginKeepsItsVelocity)
{
    WorldDef def;
    def.integrator = Integrator::xpbd;
    def.dt = 1.0 / 60.0;
    World world(def);
    world.add_body(test::grid_square(1.0, 3, 0.1, {2000.0, 5.0, 0.0, 0.0}), test::body_at({1e7, 1e7}));
    for (int k = 0; k < 60; ++k) world.step();
    for (std::size_t p = 0; p < world.particle_count(); ++p)
        EXPECT_NEAR(world.velocities_y()[p], -9.81, 1e-6);
}

} // namespace
} // namespace meko
