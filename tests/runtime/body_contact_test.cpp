#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "meko/asset.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

// Body-against-body contact, judged by CGAL: which particles lie inside another body's hull polygon
// and how deep, momentum and energy sums, and the obvious outcomes (stacks stand, bodies bounce).

namespace meko {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

std::vector<Epick::Point_2> hull_polygon(const World& world, BodyId body)
{
    std::vector<Epick::Point_2> polygon;
    for (std::uint32_t p : world.hull(body)) polygon.emplace_back(world.position(p).x, world.position(p).y);
    return polygon;
}

// Deepest any particle of one body lies inside the hull polygon of another (m), by CGAL.
double deepest_penetration_impl(const World& world)
{
    double deepest = 0.0;
    const auto bodies = world.bodies();
    for (std::uint32_t b = 0; b < bodies.size(); ++b) {
        const auto polygon = hull_polygon(world, world.bodies()[b].id);
        for (std::uint32_t a = 0; a < bodies.size(); ++a) {
            if (a == b) continue;
            for (std::uint32_t p : world.hull(world.bodies()[a].id)) {
                const Epick::Point_2 q(world.position(p).x, world.position(p).y);
                if (CGAL::bounded_side_2(polygon.begin(), polygon.end(), q) != CGAL::ON_BOUNDED_SIDE)
                    continue;
                double nearest = INFINITY;
                for (std::size_t k = 0; k < polygon.size(); ++k) {
                    const Epick::Segment_2 edge(polygon[k], polygon[(k + 1) % polygon.size()]);
                    nearest = std::min(nearest, std::sqrt(CGAL::to_double(CGAL::squared_distance(q, edge))));
                }
                deepest = std::max(deepest, nearest);
            }
        }
    }
    return deepest;
}

Vec2 momentum(const World& world)
{
    Vec2 sum;
    for (std::size_t p = 0; p < world.particle_count(); ++p)
        sum += Vec2{world.velocities_x()[p], world.velocities_y()[p]} * world.masses()[p];
    return sum;
}

double momentum_scale(const World& world)
{
    double sum = 0.0;
    for (std::size_t p = 0; p < world.particle_count(); ++p)
        sum += std::hypot(world.velocities_x()[p], world.velocities_y()[p]) * world.masses()[p];
    return sum;
}

// A lightly damped unit square of 5 x 5 particles (12.5 kg), stable at a 1/60 s step.
Asset jelly_square()
{
    return test::grid_square(1.0, 5, 0.5, {300.0, 0.5});
}

// A unit square of 3 x 3 particles (4.5 kg) firm enough to survive a 40 m/s impact at 1/240 s steps.
Asset firm_square()
{
    return test::grid_square(1.0, 3, 0.5, {5000.0, 0.5});
}

// A firm unit square of 5 x 5 particles (1.25 kg) for stacks at 1/960 s steps. (A tower of ten
// much softer squares buckles, as a real column of jelly would.)
Asset stack_square()
{
    return test::grid_square(1.0, 5, 0.05, {10000.0, 4.0});
}

WorldDef contact_world(Vec2 gravity, double dt, int substeps)
{
    return test::world_def(gravity, Integrator::symplectic_euler, dt, substeps);
}

void add_box(World& world, double half_width, double height)
{
    const Vec2 box[] = {{-half_width, height}, {-half_width, 0.0}, {half_width, 0.0}, {half_width, height}};
    world.add_obstacle(box);
}

TEST(BodyContact, BodiesFiredAtEachOtherAt20MetresPerSecondBounceApart)
{
    World world(contact_world({0.0, 0.0}, 1.0 / 60.0, 4));
    const Asset square = firm_square();
    const BodyId left = world.add_body(square, test::body_at({-1.0, 0.0}, {20.0, 0.0}));
    const BodyId right = world.add_body(square, test::body_at({1.0, 0.0}, {-20.0, 0.0}));
    double deepest = 0.0;
    for (int step = 0; step < 120; ++step) {
        world.step();
        deepest = std::max(deepest, deepest_penetration_impl(world));
    }
    const Vec2 l = world.center_of_mass(left);
    const Vec2 r = world.center_of_mass(right);
    EXPECT_LT(l.x, -1.0) << "the left body did not come back";
    EXPECT_GT(r.x, 1.0) << "the right body did not come back";
    EXPECT_LT(world.velocity(world.hull(left)[0]).x, 0.0);
    EXPECT_LT(deepest, 0.01);
}

// At a whole 1/60 s integrator step the bodies close 0.67 m per step, more than half their size:
// the continuous test must stop the leading particles at the other body's edges.
TEST(BodyContact, FirstContactAtAFullFrameStepLeavesNoParticleInside)
{
    World world(contact_world({0.0, 0.0}, 1.0 / 60.0, 1));
    const Asset square = jelly_square();
    world.add_body(square, test::body_at({-1.0, 0.0}, {20.0, 0.0}));
    world.add_body(square, test::body_at({1.0, 0.0}, {-20.0, 0.0}));
    while (world.last_body_contacts() == 0 && world.step_count() < 10) world.step();
    ASSERT_GT(world.last_body_contacts(), 0u);
    EXPECT_LT(deepest_penetration_impl(world), 1e-6);
}

TEST(BodyContact, FastBodiesNeverSwapSides)
{
    for (double speed : {5.0, 10.0, 20.0}) {
        World world(contact_world({0.0, 0.0}, 1.0 / 60.0, 4));
        const Asset square = firm_square();
        const BodyId left = world.add_body(square, test::body_at({-1.0, 0.0}, {speed, 0.0}));
        const BodyId right = world.add_body(square, test::body_at({1.0, 0.0}, {-speed, 0.0}));
        for (int step = 0; step < 60; ++step) {
            world.step();
            ASSERT_LT(world.center_of_mass(left).x, world.center_of_mass(right).x)
                << "speed " << speed << " step " << step;
        }
    }
}

TEST(BodyContact, TenBodiesStackedOnTheFloorStayStackedForTenSeconds)
{
    World world(contact_world({0.0, -9.81}, 1.0 / 120.0, 8));
    add_box(world, 3.0, 20.0);
    const Asset square = stack_square();
    std::vector<BodyId> stack;
    for (int k = 0; k < 10; ++k)
        stack.push_back(world.add_body(square, test::body_at({0.0, 0.51 + 1.02 * k})));
    double deepest = 0.0;
    for (int step = 0; step < 1200; ++step) {
        world.step();
        if (step % 10 == 0) deepest = std::max(deepest, deepest_penetration_impl(world));
    }
    EXPECT_LT(deepest, 0.01) << "deeper than 1% of a body's size";
    for (int k = 0; k < 10; ++k) {
        const Vec2 c = world.center_of_mass(stack[k]);
        EXPECT_NEAR(c.x, 0.0, 0.05) << "body " << k << " slid off the stack";
        if (k > 0) {
            EXPECT_GT(c.y, world.center_of_mass(stack[k - 1]).y + 0.8) << "body " << k;
        }
    }
    // At rest: no body still moving after ten seconds.
    double fastest = 0.0;
    for (std::size_t p = 0; p < world.particle_count(); ++p)
        fastest = std::max(fastest, std::hypot(world.velocities_x()[p], world.velocities_y()[p]));
    EXPECT_LT(fastest, 0.05);
}

TEST(BodyContact, ContactOnlySceneConservesMomentum)
{
    World world(contact_world({0.0, 0.0}, 1.0 / 120.0, 1));
    const Asset square = jelly_square();
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> speed(-6.0, 6.0);
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 4; ++col) {
            const Vec2 at{1.3 * col, 1.3 * row};
            world.add_body(square, test::body_at(at, {speed(rng), speed(rng)}));
        }
    }
    const Vec2 before = momentum(world);
    const double scale = momentum_scale(world);
    std::uint64_t contacts = 0;
    for (int step = 0; step < 600; ++step) {
        world.step();
        contacts += world.last_body_contacts();
    }
    EXPECT_GT(contacts, 100u) << "the bodies were meant to collide";
    const Vec2 after = momentum(world);
    EXPECT_LE(length(after - before), 1e-9 * scale);
}

// Twelve squares dropped into a box (not overlapping at spawn), for four seconds, with the total
// energy after every step. RK4 is exact in free fall and dissipative on springs, so an energy rise
// from one step to the next would be the contacts' doing. Symplectic Euler's energy oscillates by
// itself (it gains m g^2 h^2 / 2 per step in free fall), so there the check is on quarter-second
// averages, which must never rise.
std::vector<double> pile_energies(Integrator integrator)
{
    World world(test::world_def({0.0, -9.81}, integrator, 1.0 / 120.0, 2));
    add_box(world, 2.5, 30.0);
    const Asset square = test::grid_square(1.0, 4, 0.25, {3000.0, 4.0});
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> jitter(-0.09, 0.09);
    for (int k = 0; k < 12; ++k)
        world.add_body(square, test::body_at({1.2 * (k % 3) - 1.2 + jitter(rng), 1.0 + 1.3 * (k / 3)}));
    std::vector<double> energies{world.kinetic_energy() + world.potential_energy()};
    for (int step = 0; step < 480; ++step) {
        world.step();
        energies.push_back(world.kinetic_energy() + world.potential_energy());
    }
    EXPECT_LT(deepest_penetration_impl(world), 0.01) << to_string(integrator);
    return energies;
}

TEST(BodyContact, EnergyNeverGrowsInADampedPile)
{
    const std::vector<double> rk4 = pile_energies(Integrator::rk4);
    double worst = 0.0;
    for (std::size_t k = 1; k < rk4.size(); ++k) worst = std::max(worst, rk4[k] - rk4[k - 1]);
    EXPECT_LE(worst, 1e-4 * std::abs(rk4[0])) << "energy rose by " << worst << " J in one step";
    EXPECT_LT(rk4.back(), rk4[0] - 100.0) << "the pile did not lose its fall energy";

    const std::vector<double> euler = pile_energies(Integrator::symplectic_euler);
    const std::size_t window = 30; // a quarter of a second
    double previous = INFINITY;
    for (std::size_t first = 0; first + window <= euler.size(); first += window) {
        double mean = 0.0;
        for (std::size_t k = first; k < first + window; ++k) mean += euler[k] / window;
        EXPECT_LE(mean, previous + 1e-4 * std::abs(euler[0])) << "quarter second from step " << first;
        previous = mean;
    }
}

TEST(BodyContact, BodiesPassThroughWhenContactIsOff)
{
    WorldDef def = contact_world({0.0, 0.0}, 1.0 / 60.0, 1);
    def.contact.bodies = false;
    World world(def);
    const Asset square = jelly_square();
    const BodyId left = world.add_body(square, test::body_at({-1.0, 0.0}, {5.0, 0.0}));
    world.add_body(square, test::body_at({1.0, 0.0}, {-5.0, 0.0}));
    for (int step = 0; step < 60; ++step) {
        world.step();
        EXPECT_EQ(world.last_body_contacts(), 0u);
    }
    EXPECT_GT(world.center_of_mass(left).x, 1.0);
}

TEST(BodyContact, FilterBitsDecideWhoTouches)
{
    const Asset square = jelly_square();
    // Left body (category, mask) against a right body (default category 1, mask `other_mask`).
    const auto left_x_after = [&](std::uint32_t category, std::uint32_t mask, std::uint32_t other_mask) {
        World world(contact_world({0.0, 0.0}, 1.0 / 60.0, 1));
        BodyDef a = test::body_at({-1.0, 0.0}, {5.0, 0.0});
        a.category = category;
        a.mask = mask;
        BodyDef b = test::body_at({1.0, 0.0}, {-5.0, 0.0});
        b.mask = other_mask;
        const BodyId left = world.add_body(square, a);
        world.add_body(square, b);
        for (int step = 0; step < 60; ++step) world.step();
        return world.center_of_mass(left).x;
    };
    EXPECT_LT(left_x_after(default_category, default_mask, default_mask), 0.0);
    EXPECT_LT(left_x_after(2u, default_mask, default_mask), 0.0) << "category 2 is in the other's mask";
    EXPECT_GT(left_x_after(default_category, 2u, default_mask), 1.0) << "its mask leaves out category 1";
    EXPECT_GT(left_x_after(2u, default_mask, ~2u), 1.0) << "the other's mask leaves out category 2";
}

TEST(BodyContact, ObstacleSpikeDoesNotPierceABodyBetweenParticles)
{
    World world(contact_world({0.0, -9.81}, 1.0 / 120.0, 2));
    const Vec2 spike[] = {{-3.0, 0.0}, {-0.02, 0.0}, {0.0, 0.6}, {0.02, 0.0}, {3.0, 0.0}};
    world.add_obstacle(spike);
    // Particles 0.5 m apart: the spike tip falls between two bottom particles.
    const BodyId body =
        world.add_body(test::grid_square(1.0, 3, 0.5, {4000.0, 2.0}), test::body_at({0.0, 1.5}));
    for (int step = 0; step < 240; ++step) {
        world.step();
        const auto polygon = hull_polygon(world, body);
        ASSERT_NE(CGAL::bounded_side_2(polygon.begin(), polygon.end(), Epick::Point_2(0.0, 0.6)),
                  CGAL::ON_BOUNDED_SIDE)
            << "the spike tip is inside the body at step " << step;
    }
}

// The sample horseshoe with its two arms pushed together (100 m/s^2) for a second: with self-contact its hull
// stays a simple polygon; without, the arms pass through each other.
bool horseshoe_hull_stays_simple(bool self)
{
    WorldDef def = contact_world({0.0, 0.0}, 1.0 / 120.0, 4);
    def.contact.self = self;
    World world(def);
    const BodyId body =
        world.add_body(read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/horseshoe.greedy.meko"));
    std::vector<std::uint32_t> left, right;
    for (std::uint32_t p = 0; p < world.particle_count(); ++p) {
        const Vec2 at = world.position(p);
        if (at.y < -0.2 && at.x < -0.3) left.push_back(p);
        if (at.y < -0.2 && at.x > 0.3) right.push_back(p);
    }
    EXPECT_FALSE(left.empty());
    EXPECT_FALSE(right.empty());
    bool simple = true;
    for (int step = 0; step < 120 && simple; ++step) {
        for (std::uint32_t p : left) world.apply_force(p, {100.0 * world.masses()[p], 0.0});
        for (std::uint32_t p : right) world.apply_force(p, {-100.0 * world.masses()[p], 0.0});
        world.step();
        const auto polygon = hull_polygon(world, body);
        simple = CGAL::is_simple_2(polygon.begin(), polygon.end(), Epick());
    }
    return simple;
}

TEST(BodyContact, SelfContactKeepsAHorseshoeFromClosingThroughItself)
{
    EXPECT_TRUE(horseshoe_hull_stays_simple(true));
    EXPECT_FALSE(horseshoe_hull_stays_simple(false)) << "the arms were meant to be pushed through each other";
}

TEST(BodyContact, ResultsAreBitIdenticalRunToRun)
{
    const auto run = [] {
        World world(contact_world({0.0, -9.81}, 1.0 / 120.0, 1));
        add_box(world, 2.0, 10.0);
        const Asset square = jelly_square();
        for (int k = 0; k < 6; ++k) world.add_body(square, test::body_at({0.3 * (k % 2), 0.6 + 1.1 * k}));
        for (int step = 0; step < 300; ++step) world.step();
        return std::vector<double>(world.positions_x().begin(), world.positions_x().end());
    };
    EXPECT_EQ(run(), run());
}

} // namespace
} // namespace meko
namespace meko {
double deepest_penetration(const World& world)
{
    return deepest_penetration_impl(world);
}
} // namespace meko
