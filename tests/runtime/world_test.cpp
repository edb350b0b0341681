#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "meko/error.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

TEST(World, PlacesBodyCentreOfMassRotatesAndScales)
{
    const Asset square = test::grid_square(1.0, 3, 0.5);
    World world;
    BodyDef def;
    def.position = {3.0, 4.0};
    def.rotation = std::numbers::pi / 2.0;
    def.scale = 2.0;
    const BodyId id = world.add_body(square, def);
    const Vec2 com = world.center_of_mass(id);
    EXPECT_NEAR(com.x, 3.0, 1e-12);
    EXPECT_NEAR(com.y, 4.0, 1e-12);
    // Particle 1 sits at (+0.5 - 0.5, -0.5) * 2 rest offset (0, -1) -> rotated a quarter turn -> (1, 0).
    const Vec2 p1 = world.position(1);
    EXPECT_NEAR(p1.x, 3.0 + 1.0, 1e-12);
    EXPECT_NEAR(p1.y, 4.0 + 0.0, 1e-12);
    EXPECT_NEAR(world.hull_area(id), 4.0, 1e-12);
    EXPECT_NEAR(world.hull_perimeter(id), 8.0, 1e-12);
    EXPECT_NEAR(world.body(id).rest_area, 4.0, 1e-12);
    EXPECT_NEAR(world.body(id).rest_perimeter, 8.0, 1e-12);
    EXPECT_DOUBLE_EQ(world.spring_rest_lengths()[0], 1.0);
    const Box box = world.bounding_box(id);
    EXPECT_NEAR(box.min.x, 2.0, 1e-12);
    EXPECT_NEAR(box.max.y, 5.0, 1e-12);
    const Vec2 centroid = world.centroid(id);
    EXPECT_NEAR(centroid.x, 3.0, 1e-12);
    EXPECT_NEAR(centroid.y, 4.0, 1e-12);
}

TEST(World, BodiesAreContiguousRangesWithWorldIndices)
{
    const Asset square = test::grid_square(1.0, 3, 1.0);
    World world;
    const BodyId a = world.add_body(square);
    const BodyId b = world.add_body(square, test::body_at({5.0, 0.0}));
    EXPECT_EQ(world.bodies().size(), 2u);
    EXPECT_EQ(world.body(b).first_particle, 9u);
    EXPECT_EQ(world.body(b).first_spring, static_cast<std::uint32_t>(square.springs.size()));
    EXPECT_EQ(world.particle_count(), 18u);
    for (std::uint32_t s = 0; s < world.body(b).spring_count; ++s) {
        const std::uint32_t ws = world.body(b).first_spring + s;
        EXPECT_EQ(world.spring_i()[ws], square.springs[s].i + 9u);
        EXPECT_EQ(world.spring_kinds()[ws], square.springs[s].kind);
    }
    ASSERT_EQ(world.hull(b).size(), square.hull.size());
    EXPECT_EQ(world.hull(b)[0], square.hull[0] + 9u);
    // Every hull edge of the grid has its spring, of kind hull, with the edge's rest length.
    for (BodyId id : {a, b}) {
        const auto loop = world.hull(id);
        const auto springs = world.hull_springs(id);
        for (std::size_t h = 0; h < loop.size(); ++h) {
            ASSERT_NE(springs[h], World::no_spring);
            const std::uint32_t i = world.spring_i()[springs[h]];
            const std::uint32_t j = world.spring_j()[springs[h]];
            const std::uint32_t next = loop[(h + 1) % loop.size()];
            EXPECT_TRUE((i == loop[h] && j == next) || (j == loop[h] && i == next));
            EXPECT_EQ(world.spring_kinds()[springs[h]], SpringKind::hull);
            EXPECT_DOUBLE_EQ(world.hull_rest_lengths(id)[h], 0.5);
        }
    }
    EXPECT_EQ(world.triangles(b).size(), 8u);
    EXPECT_EQ(world.triangles(b)[0].a, square.triangles[0].a + 9u);
}

TEST(World, StretchLimitDataExistsOnlyForBodiesThatUseIt)
{
    const Asset plain = test::grid_square(1.0, 2, 1.0);
    const Asset limited = test::grid_square(1.0, 2, 1.0, {100.0, 1.0, 5000.0, 20.0});
    World world;
    const BodyId a = world.add_body(plain);
    const BodyId b = world.add_body(limited);
    const BodyId c = world.add_body(limited, test::body_with([](BodyDef& d) { d.stretch_limit = false; }));
    EXPECT_FALSE(world.body(a).stretch_limit);
    EXPECT_TRUE(world.body(b).stretch_limit);
    EXPECT_FALSE(world.body(c).stretch_limit);
    EXPECT_TRUE(world.stretch_stiffness(a).empty());
    EXPECT_TRUE(world.stretch_stiffness(c).empty());
    ASSERT_EQ(world.stretch_stiffness(b).size(), limited.springs.size());
    EXPECT_DOUBLE_EQ(world.stretch_stiffness(b)[0], 5000.0);
    EXPECT_DOUBLE_EQ(world.stretch_damping(b)[0], 20.0);
}

TEST(World, ScalesCoefficients)
{
    const Asset square = test::grid_square(1.0, 2, 1.0, {100.0, 2.0, 0.0, 0.0});
    World world;
    const BodyId id = world.add_body(square, test::body_with([](BodyDef& d) {
                                         d.stiffness_scale = 3.0;
                                         d.damping_scale = 0.5;
                                     }));
    const Body& b = world.body(id);
    EXPECT_DOUBLE_EQ(world.spring_stiffness()[b.first_spring], 300.0);
    EXPECT_DOUBLE_EQ(world.spring_damping()[b.first_spring], 1.0);
}

TEST(World, RejectsBadDefinitions)
{
    EXPECT_THROW(World(test::world_with([](WorldDef& d) { d.dt = 0.0; })), Error);
    EXPECT_THROW(World(test::world_with([](WorldDef& d) { d.substeps = -1; })), Error);
    EXPECT_THROW(World(test::world_with([](WorldDef& d) { d.max_frame_seconds = 0.0; })), Error);
    WorldDef bad_contact;
    bad_contact.contact.friction = 2.0;
    EXPECT_THROW(World{bad_contact}, Error);
    World world;
    const Asset square = test::grid_square(1.0, 2, 1.0);
    EXPECT_THROW(world.add_body(square, test::body_with([](BodyDef& d) { d.scale = -1.0; })), Error);
    EXPECT_THROW(world.add_body(square, test::body_at({NAN, 0.0})), Error);
    Asset broken = square;
    broken.springs[0].j = 99;
    EXPECT_THROW(world.add_body(broken), Error);
    const Vec2 one_point[] = {{0.0, 0.0}};
    EXPECT_THROW(world.add_obstacle(one_point), Error);
    EXPECT_TRUE(world.bodies().empty());
}

TEST(World, EnergiesMatchHandComputedValues)
{
    const test::SpringCoefficients c{10.0, 0.0, 0.0, 0.0};
    const Asset spring = test::lone_spring(1.0, 3.0, 1.0, 1.5, c);
    World world(test::world_def({0.0, -2.0}, Integrator::symplectic_euler, 0.01));
    const BodyId id = world.add_body(spring, test::body_at({0.0, 0.0}, {1.0, 2.0}));
    // Kinetic: (1 + 3 + 1) kg * (1 + 4) / 2; potential: m g h with the centre of mass at the origin,
    // and the spring k x^2 / 2 = 10 * 0.25 / 2.
    EXPECT_NEAR(world.kinetic_energy(), 12.5, 1e-12);
    EXPECT_NEAR(world.potential_energy(), 1.25, 1e-12);
    EXPECT_NEAR(world.center_of_mass(id).y, 0.0, 1e-12);
}

TEST(World, BodyForceAcceleratesUniformlyAndIsCleared)
{
    const Asset square = test::grid_square(1.0, 3, 0.25, {0.0, 0.0, 0.0, 0.0});
    World world(test::world_def({0.0, 0.0}, Integrator::paper_euler, 0.5));
    const BodyId id = world.add_body(square);
    world.apply_body_force(id, {4.5, 0.0}); // 2.25 kg -> 2 m/s^2
    world.step();
    for (std::uint32_t p = 0; p < 9; ++p) EXPECT_DOUBLE_EQ(world.velocity(p).x, 1.0);
    world.step();
    for (std::uint32_t p = 0; p < 9; ++p) EXPECT_DOUBLE_EQ(world.velocity(p).x, 1.0);
    world.set_body_velocity(id, {0.0, -3.0});
    EXPECT_DOUBLE_EQ(world.velocity(4).y, -3.0);
}

// A force on a few particles is added to those particles alone (the others are not read for it);
// with forces on many (here zero forces on half the particles) every particle starts from its
// external force. Both must give the same bits, with one evaluation per step and with four.
TEST(World, ExternalForcesOnAFewParticlesGiveTheSameBitsAsOnMany)
{
    for (const Integrator integrator : {Integrator::symplectic_euler, Integrator::rk4}) {
        const Asset square = test::grid_square(0.5, 4, 0.1, {500.0, 2.0});
        const auto make = [&] {
            WorldDef def = test::world_def({0.0, -9.81}, integrator, 1.0 / 240.0);
            def.sleeping = false; // a force restarts a body's sleep timer: the worlds would differ
            World world(def);
            for (int b = 0; b < 8; ++b) world.add_body(square, test::body_at({2.0 * b, 0.0}));
            return world;
        };
        World few = make();
        World many = make();
        World none = make();
        for (int step = 0; step < 120; ++step) {
            const Vec2 push{3.0 * std::sin(0.1 * step), 2.0};
            few.apply_force(5, push);
            many.apply_force(5, push);
            for (std::uint32_t p = 0; p < many.particle_count(); p += 2) many.apply_force(p, {0.0, 0.0});
            few.step();
            many.step();
            none.step();
        }
        for (std::uint32_t p = 0; p < few.particle_count(); ++p) {
            EXPECT_EQ(few.position(p).x, many.position(p).x) << p;
            EXPECT_EQ(few.position(p).y, many.position(p).y) << p;
            EXPECT_EQ(few.velocity(p).x, many.velocity(p).x) << p;
        }
        EXPECT_GT(std::abs(few.position(5).y - none.position(5).y), 1e-3); // the force acted
    }
}

TEST(World, FixedUpdateUsesTheAccumulator)
{
    const Asset square = test::grid_square(1.0, 2, 1.0);
    World world(test::world_def({0.0, -9.81}, Integrator::symplectic_euler, 0.25, 2));
    world.add_body(square);
    EXPECT_EQ(world.update(0.1), 0);
    EXPECT_EQ(world.update(0.2), 2); // 0.3 s accumulated: one fixed step of two substeps
    EXPECT_NEAR(world.accumulator(), 0.05, 1e-15);
    EXPECT_NEAR(world.time(), 0.25, 1e-15);
    EXPECT_EQ(world.update(100.0), 2 * world.def().max_steps_per_update);
    EXPECT_LT(world.accumulator(), 0.25);
}

TEST(World, VariableUpdateStepsByTheFrameDuration)
{
    const Asset square = test::grid_square(1.0, 2, 1.0);
    World world(test::world_with([](WorldDef& d) {
        d.stepping = TimeStepping::variable;
        d.dt = 0.25;
        d.substeps = 1; // the paper: one step of the frame's duration
    }));
    world.add_body(square);
    EXPECT_EQ(world.update(0.1), 1);
    EXPECT_EQ(world.update(0.03), 1);
    EXPECT_NEAR(world.time(), 0.13, 1e-15);
}

} // namespace
} // namespace meko
