// World::destroy_body and body ids: stale, foreign and null ids are refused by name; a destroyed
// body's slot comes back with a new generation; the bodies left go on exactly as if the destroyed
// one had never been there (bodies far apart, every integrator, pressure and shape matching); any
// worker count gives the same bits through a script of adds and destroys; a sleeper wakes when the
// body under it goes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "meko/error.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

Asset sample(const char* name)
{
    return read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/" + name);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// What a test compares: every particle's state, bit for bit (a NaN equals the same NaN).
struct State {
    std::vector<double> x, y, vx, vy;
    friend bool operator==(const State& a, const State& b)
    {
        return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.vx, b.vx) && same_bits(a.vy, b.vy);
    }
};

State particles_of(const World& world, std::span<const BodyId> ids)
{
    State s;
    for (const BodyId id : ids) {
        const Body& body = world.body(id);
        for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count; ++p) {
            s.x.push_back(world.positions_x()[p]);
            s.y.push_back(world.positions_y()[p]);
            s.vx.push_back(world.velocities_x()[p]);
            s.vy.push_back(world.velocities_y()[p]);
        }
    }
    return s;
}

std::string what_of(const World& world, BodyId id)
{
    try {
        (void)world.body(id);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(WorldBodyIds, StaleForeignAndNullIdsAreRefusedByName)
{
    World world;
    World other;
    const Asset square = sample("square.greedy.meko");
    const BodyId a = world.add_body(square);
    const BodyId b = world.add_body(square, test::body_at({3.0, 0.0}));
    const BodyId foreign = other.add_body(square);
    EXPECT_TRUE(world.is_valid(a));
    EXPECT_TRUE(world.is_valid(b));
    EXPECT_FALSE(world.is_valid(foreign));
    EXPECT_FALSE(world.is_valid(BodyId{}));

    world.destroy_body(a);
    EXPECT_FALSE(world.is_valid(a));
    EXPECT_TRUE(world.is_valid(b));
    const std::string stale = what_of(world, a);
    EXPECT_NE(stale.find("body id (slot 0, generation 1"), std::string::npos) << stale;
    EXPECT_NE(stale.find("names a destroyed body"), std::string::npos) << stale;
    EXPECT_NE(what_of(world, foreign).find("belongs to another world"), std::string::npos);
    EXPECT_NE(what_of(world, BodyId{}).find("is null"), std::string::npos);
    EXPECT_THROW(world.destroy_body(a), Error);
    EXPECT_THROW(world.apply_body_force(a, {1.0, 0.0}), Error);
    EXPECT_THROW(world.set_body_velocity(foreign, {1.0, 0.0}), Error);
    EXPECT_THROW((void)world.hull(a), Error);
    EXPECT_THROW((void)world.center_of_mass(BodyId{}), Error);
    EXPECT_EQ(world.bodies().size(), 1u);
    EXPECT_EQ(world.body_index(b), 0u);
}

TEST(WorldBodyIds, ADestroyedBodysSlotComesBackWithANewGeneration)
{
    World world;
    const Asset square = sample("square.greedy.meko");
    const BodyId a = world.add_body(square);
    const BodyId b = world.add_body(square, test::body_at({3.0, 0.0}));
    world.destroy_body(a);
    const BodyId c = world.add_body(square, test::body_at({6.0, 0.0}));
    EXPECT_EQ(c.slot, a.slot);
    EXPECT_EQ(c.generation, a.generation + 1);
    EXPECT_FALSE(world.is_valid(a)) << "the old id must not name the slot's new body";
    EXPECT_TRUE(world.is_valid(c));
    EXPECT_EQ(world.body_index(b), 0u);
    EXPECT_EQ(world.body_index(c), 1u); // added last: last in bodies()
    EXPECT_EQ(world.bodies()[1].id, c);
}

TEST(WorldDestroyBody, LaterBodiesMoveDownWithTheirStateAndIndices)
{
    World world;
    world.add_obstacle(std::vector<Vec2>{{-10.0, -1.0}, {10.0, -1.0}});
    const BodyId first = world.add_body(sample("square.greedy.meko"));
    const BodyId gone = world.add_body(sample("blob.greedy.meko"), test::body_at({3.0, 0.0}));
    const BodyId last = world.add_body(sample("horseshoe.greedy.meko"), test::body_at({6.0, 0.0}));
    for (int s = 0; s < 30; ++s) world.step();
    const std::vector<BodyId> kept{first, last};
    const State before = particles_of(world, kept);
    const Body last_before = world.body(last);
    const std::vector<std::uint32_t> hull_before(world.hull(last).begin(), world.hull(last).end());
    const Body removed = world.body(gone);

    world.destroy_body(gone);
    EXPECT_EQ(particles_of(world, kept), before);
    const Body& moved = world.body(last);
    EXPECT_EQ(moved.first_particle, last_before.first_particle - removed.particle_count);
    EXPECT_EQ(moved.first_spring, last_before.first_spring - removed.spring_count);
    EXPECT_EQ(moved.first_hull, last_before.first_hull - removed.hull_count);
    EXPECT_EQ(moved.first_triangle, last_before.first_triangle - removed.triangle_count);
    EXPECT_EQ(world.particle_count(), world.body(first).particle_count + moved.particle_count);
    EXPECT_EQ(world.spring_count(), world.body(first).spring_count + moved.spring_count);
    for (std::size_t h = 0; h < hull_before.size(); ++h)
        EXPECT_EQ(world.hull(last)[h], hull_before[h] - removed.particle_count);
    for (std::uint32_t s = moved.first_spring; s < moved.first_spring + moved.spring_count; ++s) {
        EXPECT_GE(world.spring_i()[s], moved.first_particle);
        EXPECT_LT(world.spring_j()[s], moved.first_particle + moved.particle_count);
    }
    for (const AssetTriangle& t : world.triangles(last))
        EXPECT_GE(std::min({t.a, t.b, t.c}), moved.first_particle);
}

// Bodies far apart, each on its own floor, never interact: destroying one mid-run must leave the
// others exactly where a world that never had it puts them.
class DestroyEveryIntegrator : public ::testing::TestWithParam<Integrator> {};

World far_apart_world(Integrator integrator, bool with_middle, int substeps)
{
    WorldDef def = test::world_def({0.0, -9.81}, integrator, 1.0 / 240.0, substeps);
    World world(def);
    const Asset square = sample("square.greedy.meko");
    const Asset blob = sample("blob.greedy.meko");
    const Asset horseshoe = sample("horseshoe.greedy.meko");
    BodyDef gas = test::body_at({0.0, 0.5});
    gas.pressure = 200.0;
    BodyDef matched = test::body_at({100.0, 0.5});
    matched.shape_stiffness = 0.3;
    BodyDef limited = test::body_at({200.0, 0.5}, {1.0, 0.0});
    limited.stretch_limit = true; // and both body models, so their arrays after the gap are checked
    limited.shape_stiffness = 0.2;
    limited.pressure = 50.0;
    for (double x : {0.0, 100.0, 200.0})
        world.add_obstacle(std::vector<Vec2>{{x - 5.0, -0.5}, {x + 5.0, -0.5}});
    world.add_body(blob, gas);
    if (with_middle) world.add_body(horseshoe, matched);
    world.add_body(square, limited);
    return world;
}

TEST_P(DestroyEveryIntegrator, TheBodiesLeftGoOnAsIfTheDestroyedOneWasNeverThere)
{
    // The same fixed substeps in both (auto would pick fewer without the destroyed body): those
    // that keep all three stable.
    const int substeps = far_apart_world(GetParam(), true, auto_substeps).substeps();
    World destroyed = far_apart_world(GetParam(), true, substeps);
    World never = far_apart_world(GetParam(), false, substeps);
    for (int s = 0; s < 60; ++s) {
        destroyed.step();
        never.step();
    }
    destroyed.destroy_body(destroyed.bodies()[1].id);
    for (int s = 0; s < 120; ++s) {
        destroyed.step();
        never.step();
    }
    const std::vector<BodyId> left{destroyed.bodies()[0].id, destroyed.bodies()[1].id};
    const std::vector<BodyId> same{never.bodies()[0].id, never.bodies()[1].id};
    const State kept = particles_of(never, same);
    for (const double v : kept.vx) ASSERT_LT(std::abs(v), 50.0) << "the bodies must not blow up";
    EXPECT_EQ(particles_of(destroyed, left), kept);
    EXPECT_EQ(destroyed.particle_count(), never.particle_count());
}

// A pile where everything touches: bodies added and destroyed between steps, sleeping and body
// contact on, pressure and shape matching bodies among them.
State scripted_pile(Integrator integrator, int workers)
{
    WorldDef def = test::world_def({0.0, -9.81}, integrator, 1.0 / 240.0, auto_substeps);
    def.workers = workers;
    World world(def);
    world.add_obstacle(std::vector<Vec2>{{-3.0, 3.0}, {-2.0, 0.0}, {2.0, 0.0}, {3.0, 3.0}});
    const Asset assets[] = {sample("square.greedy.meko"), sample("blob.greedy.meko"),
                            sample("horseshoe.greedy.meko")};
    int added = 0;
    const auto add = [&] {
        BodyDef body = test::body_at({-1.2 + 0.8 * (added % 4), 0.8 + 1.1 * (added / 4)});
        if (added % 3 == 1) body.pressure = 150.0;
        if (added % 3 == 2) body.shape_stiffness = 0.4;
        world.add_body(assets[added % 3], body);
        ++added;
    };
    const auto steps = [&](int n) {
        for (int s = 0; s < n; ++s) world.step();
    };
    for (int k = 0; k < 8; ++k) add();
    steps(40);
    world.destroy_body(world.bodies()[2].id);
    steps(20);
    add();
    world.destroy_body(world.bodies()[0].id);
    world.destroy_body(world.bodies()[world.bodies().size() - 1].id);
    steps(30);
    add();
    add();
    steps(30);
    std::vector<BodyId> ids;
    for (const Body& body : world.bodies()) ids.push_back(body.id);
    return particles_of(world, ids);
}

TEST_P(DestroyEveryIntegrator, AScriptOfAddsAndDestroysGivesTheSameBitsForAnyWorkerCount)
{
    const State one = scripted_pile(GetParam(), 1);
    for (const double v : one.x) ASSERT_TRUE(std::isfinite(v));
    EXPECT_EQ(scripted_pile(GetParam(), 2), one);
    EXPECT_EQ(scripted_pile(GetParam(), 3), one);
}

INSTANTIATE_TEST_SUITE_P(All, DestroyEveryIntegrator, ::testing::ValuesIn(test::every_integrator),
                         [](const ::testing::TestParamInfo<Integrator>& param) {
                             return test::integrator_test_name(param.param);
                         });

TEST(WorldDestroyBody, ASleeperWakesAndFallsWhenTheBodyUnderItGoes)
{
    World world;
    world.add_obstacle(std::vector<Vec2>{{-5.0, 0.0}, {5.0, 0.0}});
    const Asset square = sample("square.greedy.meko");
    const BodyId bottom = world.add_body(square, test::body_at({0.0, 0.6}));
    const BodyId top = world.add_body(square, test::body_at({0.0, 1.8}));
    for (int s = 0; s < 2400 && !(world.is_asleep(bottom) && world.is_asleep(top)); ++s) world.step();
    ASSERT_TRUE(world.is_asleep(top)) << "the stack did not fall asleep in 20 s";
    const double resting = world.center_of_mass(top).y;
    world.destroy_body(bottom);
    EXPECT_FALSE(world.is_asleep(top));
    for (int s = 0; s < 240; ++s) world.step();
    EXPECT_LT(world.center_of_mass(top).y, resting - 0.3) << "it must fall onto the floor";
    EXPECT_EQ(world.sleeping_bodies(), world.is_asleep(top) ? 1u : 0u);
}

} // namespace
} // namespace meko
