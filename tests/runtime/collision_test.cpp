#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <random>
#include <vector>

#include "meko/internal/collision.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

Epick::Point_2 cgal(Vec2 p)
{
    return {p.x, p.y};
}

int cgal_orientation(Vec2 a, Vec2 b, Vec2 c)
{
    return static_cast<int>(CGAL::orientation(cgal(a), cgal(b), cgal(c)));
}

Obstacles floor_obstacle()
{
    Obstacles obstacles;
    const Vec2 floor[] = {{-10.0, 0.0}, {10.0, 0.0}};
    obstacles.add_polyline(floor);
    return obstacles;
}

// A reference point above the floor (the side particles starting on it belong to).
constexpr Vec2 above{0.0, 0.5};

ContactModel model(double restitution, double friction)
{
    ContactModel m;
    m.restitution = restitution;
    m.friction = friction;
    return m;
}

TEST(Collision, OrientationIsExactOnNearlyCollinearPoints)
{
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> real(-100.0, 100.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int collinear = 0;
    for (int k = 0; k < 100000; ++k) {
        const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-6.0, 6.0)(rng));
        const Vec2 a{real(rng) * scale, real(rng) * scale};
        const Vec2 b{real(rng) * scale, real(rng) * scale};
        Vec2 c = a + (b - a) * unit(rng);
        if (k % 3 == 1) c.x = std::nextafter(c.x, 1e300);
        if (k % 3 == 2) c = {std::nextafter(c.x, -1e300), std::nextafter(c.y, 1e300)};
        if (k % 5 == 0) c = b * 2.0 - a; // often exactly collinear
        const int expected = cgal_orientation(a, b, c);
        collinear += expected == 0;
        ASSERT_EQ(orientation(a, b, c), expected) << k;
        ASSERT_EQ(orientation(b, c, a), expected) << k;
    }
    EXPECT_GT(collinear, 1000);
}

TEST(Collision, SegmentsTouchAgreesWithCgal)
{
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> grid(-4, 4);
    const auto point = [&] { return Vec2{grid(rng) / 4.0, grid(rng) / 4.0}; };
    int touching = 0;
    for (int k = 0; k < 50000; ++k) {
        const Vec2 p = point(), q = point(), a = point(), b = point();
        const bool expected =
            CGAL::do_intersect(Epick::Segment_2(cgal(p), cgal(q)), Epick::Segment_2(cgal(a), cgal(b)));
        touching += expected;
        ASSERT_EQ(segments_touch(p, q, a, b), expected) << k;
    }
    EXPECT_GT(touching, 5000);
}

TEST(Collision, ElasticBounceReflectsEndPointAndVelocity)
{
    const Obstacles floor = floor_obstacle();
    const ParticleMove move =
        resolve_particle_move(floor, model(1.0, 0.0), {0.3, 1.0}, {0.8, -1.0}, {0.5, -2.0}, above);
    EXPECT_EQ(move.bounces, 1);
    EXPECT_NEAR(move.position.x, 0.8, 1e-12);
    EXPECT_NEAR(move.position.y, 1.0, 1e-6);
    EXPECT_GT(move.position.y, 1.0); // kept the offset above the floor's line
    EXPECT_DOUBLE_EQ(move.velocity.x, 0.5);
    EXPECT_DOUBLE_EQ(move.velocity.y, 2.0);
}

TEST(Collision, InelasticContactStopsOnTheSurface)
{
    const Obstacles floor = floor_obstacle();
    const ContactModel m = model(0.0, 0.0);
    const ParticleMove move = resolve_particle_move(floor, m, {0.3, 1.0}, {0.8, -1.0}, {0.5, -2.0}, above);
    EXPECT_NEAR(move.position.x, 0.8, 1e-12);
    EXPECT_GT(move.position.y, 0.0);
    EXPECT_LE(move.position.y, 2.0 * m.offset);
    EXPECT_DOUBLE_EQ(move.velocity.y, 0.0);
    EXPECT_DOUBLE_EQ(move.velocity.x, 0.5);
}

TEST(Collision, FrictionRemovesTangentialSpeedInProportionToTheNormalChange)
{
    const Obstacles floor = floor_obstacle();
    const ParticleMove move =
        resolve_particle_move(floor, model(0.0, 0.5), {0.0, 1.0}, {3.0, -1.0}, {3.0, -2.0}, above);
    EXPECT_NEAR(move.velocity.x, 3.0 - 0.5 * 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(move.velocity.y, 0.0);
    // Hit at x = 1.5, then the remaining 1.5 of tangential travel is scaled by 2/3.
    EXPECT_NEAR(move.position.x, 1.5 + 1.5 * (2.0 / 3.0), 1e-9);
    const ParticleMove stuck =
        resolve_particle_move(floor, model(0.0, 1.0), {0.0, 1.0}, {0.5, -1.0}, {0.5, -2.0}, above);
    EXPECT_DOUBLE_EQ(stuck.velocity.x, 0.0);
}

TEST(Collision, SlowContactsDoNotBounce)
{
    const Obstacles floor = floor_obstacle();
    ContactModel m = model(1.0, 0.0);
    m.restitution_threshold = 0.25;
    const ParticleMove slow = resolve_particle_move(floor, m, {0.0, 1e-3}, {0.0, -1e-3}, {0.0, -0.2}, above);
    EXPECT_DOUBLE_EQ(slow.velocity.y, 0.0);
    const ParticleMove fast = resolve_particle_move(floor, m, {0.0, 1e-3}, {0.0, -1e-3}, {0.0, -0.3}, above);
    EXPECT_DOUBLE_EQ(fast.velocity.y, 0.3);
}

TEST(Collision, CornerHitsRecurseAndStayInside)
{
    Obstacles valley;
    const Vec2 v[] = {{-1.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}};
    valley.add_polyline(v);
    const Vec2 from{0.0, 0.5};
    for (const Vec2 to : {Vec2{0.0, -5.0}, Vec2{0.3, -2.0}, Vec2{-0.01, -100.0}}) {
        const ParticleMove move =
            resolve_particle_move(valley, model(1.0, 0.0), from, to, (to - from) * 60.0, from);
        // The particle bounced on (staying at `from`, the fallback, would make the checks below
        // empty): every move here is long and elastic, so it ends far from where it started.
        EXPECT_GT(length(move.position - from), 1.0) << to.x << " " << to.y;
        EXPECT_GE(move.bounces, 2) << to.x << " " << to.y;
        EXPECT_GT(move.position.y, std::abs(move.position.x)) << to.x << " " << to.y; // inside the V
        EXPECT_TRUE(path_is_clear(valley, from, move.position, from));
        EXPECT_GT(move.velocity.y, std::abs(move.velocity.x)) << "leaving the V upward";
    }
    // Aimed exactly at the corner: the one case where staying put is the documented answer (the
    // hit is at the end of the move, and the pushed-off point is not reachable in a straight line).
    const ParticleMove at_corner =
        resolve_particle_move(valley, model(1.0, 0.0), from, {0.0, 0.0}, {0.0, -30.0}, from);
    EXPECT_GT(at_corner.position.y, std::abs(at_corner.position.x));
    EXPECT_TRUE(path_is_clear(valley, from, at_corner.position, from));
}

TEST(Collision, ParticleStartingOnASegmentKeepsTheReferenceSide)
{
    const Obstacles floor = floor_obstacle();
    const Vec2 start{0.5, 0.0};
    // Into the floor from above: bounced back up.
    const ParticleMove down =
        resolve_particle_move(floor, model(0.0, 0.0), start, {0.6, -0.1}, {6.0, -6.0}, above);
    EXPECT_EQ(down.bounces, 1);
    EXPECT_GT(down.position.y, 0.0);
    EXPECT_DOUBLE_EQ(down.velocity.y, 0.0);
    EXPECT_TRUE(path_is_clear(floor, start, down.position, above));
    // Away from the floor: free (the old rule bounced this one through the floor).
    const ParticleMove up =
        resolve_particle_move(floor, model(0.0, 0.0), start, {0.6, 0.1}, {6.0, 6.0}, above);
    EXPECT_EQ(up.bounces, 0);
    EXPECT_EQ(up.position, (Vec2{0.6, 0.1}));
    // Along the floor: lifted off by the offset and moved on (it used to freeze).
    const ParticleMove along =
        resolve_particle_move(floor, model(0.0, 0.0), start, {0.6, 0.0}, {6.0, 0.0}, above);
    EXPECT_GT(along.position.y, 0.0);
    EXPECT_NEAR(along.position.x, 0.6, 1e-12);
    EXPECT_DOUBLE_EQ(along.velocity.x, 6.0);
    // A body below the floor: the same particle moving down is free, moving up bounces down.
    const Vec2 below{0.0, -0.5};
    EXPECT_EQ(resolve_particle_move(floor, model(0.0, 0.0), start, {0.6, -0.1}, {6.0, -6.0}, below).position,
              (Vec2{0.6, -0.1}));
    EXPECT_LT(resolve_particle_move(floor, model(0.0, 0.0), start, {0.6, 0.1}, {6.0, 6.0}, below).position.y,
              0.0);
}

TEST(Collision, EntersSegmentDecidesFromTheReferenceSide)
{
    const Segment s{{0.0, 0.0}, {1.0, 0.0}};
    const Vec2 up{0.5, 1.0};
    EXPECT_FALSE(enters_segment(s, {0.5, 0.0}, {0.7, 0.3}, up));
    EXPECT_TRUE(enters_segment(s, {0.5, 0.0}, {0.7, -0.3}, up));
    EXPECT_TRUE(enters_segment(s, {0.5, 0.0}, {0.7, 0.0}, up));  // along, over the segment
    EXPECT_TRUE(enters_segment(s, {0.5, 0.0}, {2.0, 0.0}, up));  // along, past its end
    EXPECT_FALSE(enters_segment(s, {0.5, 0.0}, {0.5, 0.0}, up)); // no move
    // From the end point b = (1, 0): past the end along the line is free, back along it is not.
    EXPECT_FALSE(enters_segment(s, {1.0, 0.0}, {2.0, 0.0}, up));
    EXPECT_TRUE(enters_segment(s, {1.0, 0.0}, {0.5, 0.0}, up));
    // Below the line from b: free when the start nudged toward the reference misses the segment.
    EXPECT_FALSE(enters_segment(s, {1.0, 0.0}, {2.0, -1.0}, up));
    EXPECT_TRUE(enters_segment(s, {1.0, 0.0}, {0.9, -1.0}, up));
    // The line through b and the reference, (1, 0) - (0.5, 1), decides: (1.5, -1) is on it.
    EXPECT_TRUE(enters_segment(s, {1.0, 0.0}, {1.5, -1.0}, up));
    EXPECT_FALSE(enters_segment(s, {1.0, 0.0}, {1.6, -1.0}, up));
    EXPECT_TRUE(enters_segment(s, {1.0, 0.0}, {1.4, -1.0}, up));
    // A reference on the segment's line: only moves along the line over the segment enter it.
    const Vec2 on_line{3.0, 0.0};
    EXPECT_FALSE(enters_segment(s, {0.5, 0.0}, {0.7, -0.3}, on_line));
    EXPECT_FALSE(enters_segment(s, {0.5, 0.0}, {0.7, 0.3}, on_line));
    EXPECT_TRUE(enters_segment(s, {0.5, 0.0}, {0.7, 0.0}, on_line));
}

TEST(Collision, ParticleAtTheBottomOfAValleyStaysInIt)
{
    // Exactly at the shared corner of a V, its body above: straight down or down the wrong side
    // of either slope is blocked (judging each segment by its own normal would let it out).
    Obstacles valley;
    const Vec2 v[] = {{-1.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}};
    valley.add_polyline(v);
    const Vec2 corner{0.0, 0.0};
    const Vec2 centre{0.0, 0.5};
    for (const Vec2 to :
         {Vec2{0.0, -0.1}, Vec2{0.05, -0.1}, Vec2{-0.05, -0.1}, Vec2{0.3, 0.1}, Vec2{-0.3, 0.1}}) {
        const ParticleMove move =
            resolve_particle_move(valley, model(0.3, 0.2), corner, to, (to - corner) * 60.0, centre);
        // Strictly inside: the corner itself is on both slopes, so a particle left there (the
        // fallback that keeps `from`) fails, and the path check below then has a real path to judge.
        EXPECT_GT(move.position.y, std::abs(move.position.x)) << to.x << " " << to.y;
        EXPECT_TRUE(path_is_clear(valley, corner, move.position, centre));
        EXPECT_GT(move.velocity.y, std::abs(move.velocity.x)) << "bounced up into the V";
        // The V is symmetric: so is the answer (straight down has no mirror image; its side is the
        // first segment's, by index).
        if (to.x == 0.0) continue;
        const Vec2 mirrored_to{-to.x, to.y};
        const ParticleMove mirrored = resolve_particle_move(valley, model(0.3, 0.2), corner, mirrored_to,
                                                            (mirrored_to - corner) * 60.0, centre);
        EXPECT_EQ(mirrored.position, (Vec2{-move.position.x, move.position.y})) << to.x << " " << to.y;
    }
    // Up into the V: free.
    EXPECT_EQ(
        resolve_particle_move(valley, model(0.3, 0.2), corner, {0.1, 0.3}, {6.0, 18.0}, centre).position,
        (Vec2{0.1, 0.3}));
}

TEST(Collision, BouncesAreBoundedInANarrowCorridor)
{
    Obstacles corridor;
    const Vec2 low[] = {{-1.0, 0.0}, {1e5, 0.0}};
    const Vec2 high[] = {{-1.0, 1e-3}, {1e5, 1e-3}};
    corridor.add_polyline(low);
    corridor.add_polyline(high);
    ContactModel m = model(1.0, 0.0);
    m.offset = 1e-8;
    const Vec2 from{0.0, 5e-4};
    const ParticleMove move = resolve_particle_move(corridor, m, from, {1.0, 1e4}, {60.0, 6e5}, from);
    EXPECT_EQ(move.bounces, m.max_bounces);
    EXPECT_GT(move.position.y, 0.0);
    EXPECT_LT(move.position.y, 1e-3);
}

TEST(Collision, NonFiniteTargetsStopTheParticle)
{
    const Obstacles floor = floor_obstacle();
    const ParticleMove move =
        resolve_particle_move(floor, model(0.0, 0.0), {0.0, 1.0}, {NAN, 0.0}, {1.0, 1.0}, above);
    EXPECT_EQ(move.position, (Vec2{0.0, 1.0}));
    EXPECT_EQ(move.velocity, (Vec2{0.0, 0.0}));
}

// The explicit integrators (implicit-euler and xpbd have tests of their own).
std::vector<Integrator> explicit_integrators()
{
    std::vector<Integrator> list;
    for (const Integrator integrator : all_integrators())
        if (!is_unconditionally_stable(integrator)) list.push_back(integrator);
    return list;
}

// A 1 m square of 16 particles dropped from 1 m: it must come to rest on the floor, never below
// it, and then stay still (no jitter: no particle moves more than 1e-7 m in a step) with every
// integrator. Multi-stage methods evaluate their last stage before contacts, which leaves a small
// bias in the reported velocity of particles next to the floor (see docs/runtime.md).
TEST(Collision, DroppedBodyComesToRestWithoutSinkingOrJitter)
{
    for (Integrator integrator : explicit_integrators()) {
        World world(test::world_def({0.0, -9.81}, integrator, 1.0 / 120.0, 8));
        const Vec2 floor[] = {{-10.0, 0.0}, {10.0, 0.0}};
        world.add_obstacle(floor);
        const BodyId id = world.add_body(test::grid_square(1.0, 4, 0.1, {2000.0, 4.0, 0.0, 0.0}),
                                         test::body_at({0.0, 1.5}));
        double lowest = 1e9;
        for (int s = 0; s < 8 * 120; ++s) {
            world.step();
            for (std::size_t p = 0; p < world.particle_count(); ++p)
                lowest = std::min(lowest, world.positions_y()[p]);
        }
        EXPECT_GT(lowest, 0.0) << to_string(integrator);
        const std::vector<double> settled(world.positions_y().begin(), world.positions_y().end());
        std::vector<double> previous = settled;
        double largest_step = 0.0;
        double largest_drift = 0.0;
        for (int s = 0; s < 120; ++s) {
            world.step();
            for (std::size_t p = 0; p < world.particle_count(); ++p) {
                const double y = world.positions_y()[p];
                largest_step = std::max(largest_step, std::abs(y - previous[p]));
                largest_drift = std::max(largest_drift, std::abs(y - settled[p]));
                lowest = std::min(lowest, y);
                previous[p] = y;
            }
        }
        EXPECT_GT(lowest, 0.0) << to_string(integrator);
        EXPECT_LT(largest_step, 1e-7) << to_string(integrator);
        EXPECT_LT(largest_drift, 1e-5) << to_string(integrator);
        EXPECT_LT(world.kinetic_energy(), 1e-6) << to_string(integrator);
        // Resting on the floor: the lowest particles are within the contact offset of it.
        EXPECT_LT(world.bounding_box(id).min.y, 1e-6) << to_string(integrator);
        EXPECT_GT(world.center_of_mass(id).y, 0.45) << to_string(integrator);
    }
}

// A 1 m body fired at a thin wall at 10^4 body lengths per integrator step never gets through it.
TEST(Collision, BodyFiredAtAThinWallAtExtremeSpeedStaysOnItsSide)
{
    for (Integrator integrator : explicit_integrators()) {
        const double dt = 1.0 / 60.0;
        const int substeps = 16;
        World world(test::world_def({0.0, 0.0}, integrator, dt, substeps));
        const Vec2 wall[] = {{0.0, -1e3}, {0.0, 1e3}};
        world.add_obstacle(wall);
        const double speed = 1e4 / (dt / substeps);
        world.add_body(test::grid_square(1.0, 3, 0.1, {500.0, 2.0, 0.0, 0.0}),
                       test::body_at({-2.0, 0.3}, {speed, 1.0}));
        for (int s = 0; s < 60; ++s) {
            world.step();
            for (std::size_t p = 0; p < world.particle_count(); ++p) {
                ASSERT_LT(world.positions_x()[p], 0.0) << to_string(integrator) << " step " << s;
                ASSERT_LT(std::abs(world.positions_y()[p]), 1e3) << to_string(integrator) << " step " << s;
            }
        }
    }
}

} // namespace
} // namespace meko
