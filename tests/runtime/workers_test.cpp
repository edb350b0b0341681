// Threads must not change results: the same scene stepped with 1, 2, 3 and one-per-core workers
// ends in bit-identical states, for every integrator, with springs (plain and stretch-limited),
// external forces, obstacles and body contact all at work, and enough particles, springs, bodies
// and contact pairs that every pass is cut into several chunks.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "meko/error.hpp"
#include "meko/scene.hpp"
#include "meko/world.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

struct Snapshot {
    std::vector<double> x, y, vx, vy;
    std::uint64_t obstacle_contacts = 0, body_contacts = 0;
};

Snapshot run_pile(Integrator integrator, int workers)
{
    WorldDef def = test::world_def({0.0, -9.81}, integrator, 1.0 / 240.0);
    def.workers = workers;
    def.contact.friction = 0.4;
    World world(def);
    const std::vector<Vec2> valley{{-4.0, 2.0}, {-3.0, 0.0}, {0.0, -0.3}, {3.0, 0.0}, {4.0, 2.0}};
    world.add_obstacle(valley);
    test::SpringCoefficients plain{2000.0, 2.0};
    test::SpringCoefficients limited{2000.0, 2.0, 8000.0, 8.0};
    const Asset soft = test::grid_square(0.5, 16, 0.5, plain);
    const Asset stiff = test::grid_square(0.5, 16, 0.5, limited);
    // 36 bodies of 256 particles: two chunks of particles, several of springs, bodies and pairs.
    for (int k = 0; k < 36; ++k) {
        const Vec2 at{-2.5 + 0.55 * (k % 10), 0.4 + 0.55 * (k / 10)};
        world.add_body(k % 3 == 0 ? stiff : soft, test::body_at(at, {k % 2 == 0 ? 1.5 : -1.5, -2.0}));
    }
    Snapshot s;
    for (int step = 0; step < 40; ++step) {
        world.apply_body_force(world.bodies()[static_cast<std::uint32_t>(step % 36)].id, {3.0, 1.0});
        world.step();
        s.obstacle_contacts += world.last_contacts();
        s.body_contacts += world.last_body_contacts();
    }
    const auto copy = [](std::span<const double> v) { return std::vector<double>(v.begin(), v.end()); };
    s.x = copy(world.positions_x());
    s.y = copy(world.positions_y());
    s.vx = copy(world.velocities_x());
    s.vy = copy(world.velocities_y());
    return s;
}

class WorkersGiveTheSameBits : public ::testing::TestWithParam<Integrator> {};

TEST_P(WorkersGiveTheSameBits, ForAnyWorkerCount)
{
    const Snapshot one = run_pile(GetParam(), 1);
    ASSERT_GT(one.obstacle_contacts, 0u);
    ASSERT_GT(one.body_contacts, 0u);
    ASSERT_GT(one.x.size(), 8192u); // more particles than one chunk
    // A calm scene, where the bodies stay near the valley (forward Euler, unstable for any step,
    // only has to stay finite).
    const double bound = GetParam() == Integrator::euler ? 1e300 : 5.0;
    for (std::size_t p = 0; p < one.x.size(); ++p)
        ASSERT_TRUE(std::abs(one.x[p]) < bound && std::abs(one.y[p]) < bound) << "particle " << p;
    for (const int workers : {2, 3, 0}) {
        const Snapshot many = run_pile(GetParam(), workers);
        EXPECT_EQ(many.obstacle_contacts, one.obstacle_contacts) << workers << " workers";
        EXPECT_EQ(many.body_contacts, one.body_contacts) << workers << " workers";
        // Exact equality, bit for bit: no tolerance.
        EXPECT_TRUE(many.x == one.x && many.y == one.y) << workers << " workers: positions differ";
        EXPECT_TRUE(many.vx == one.vx && many.vy == one.vy) << workers << " workers: velocities differ";
    }
}

INSTANTIATE_TEST_SUITE_P(Integrators, WorkersGiveTheSameBits, ::testing::ValuesIn(test::every_integrator),
                         [](const ::testing::TestParamInfo<Integrator>& param) {
                             return test::integrator_test_name(param.param);
                         });

TEST(Workers, OutOfRangeCountsAreRefused)
{
    EXPECT_THROW(World(test::world_with([](WorldDef& d) { d.workers = -1; })), Error);
    EXPECT_THROW(World(test::world_with([](WorldDef& d) { d.workers = 1000; })), Error);
    EXPECT_GE(World(test::world_with([](WorldDef& d) { d.workers = 0; })).workers(), 1u);
    EXPECT_EQ(World(test::world_with([](WorldDef& d) { d.workers = 3; })).workers(), 3u);
}

} // namespace
} // namespace meko
