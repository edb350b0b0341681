// World's queries on hand-made bodies: unit squares (2 x 2 grid bodies, corners at +-0.5 about their
// centres, exact in double) and a floor, checking the rules of docs/runtime.md, "Asking the world:
// queries": closed hulls, the tie rules of rays through corners and along edges, filters, user
// data, the out-span contract, the nearest particle, and answers that follow the world's changes.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <thread>
#include <vector>

#include "../test_assets.hpp"
#include "meko/world.hpp"

namespace meko::test {
namespace {

WorldDef still_world()
{
    return world_with([](WorldDef& d) { d.gravity = {0.0, 0.0}; });
}

// A unit square centred at `centre`: hull corners (-,-), (+,-), (+,+), (-,+) by edges 0..3 (edge 0
// along the bottom, 1 the right side, 2 the top, 3 the left side); triangles {0, 1, 3}, {0, 3, 2}.
BodyId add_square(World& world, Vec2 centre, std::uint64_t user_data = 0,
                  std::uint32_t category = default_category, bool sensor = false)
{
    BodyDef def = body_at(centre);
    def.user_data = user_data;
    def.category = category;
    def.sensor = sensor;
    return world.add_body(grid_square(1.0, 2, 1.0), def);
}

std::size_t points(const World& world, Vec2 p, const QueryFilter& filter = default_query_filter())
{
    std::array<PointHit, 4> out;
    return world.query_point(p, out, filter);
}

TEST(WorldQuery, PointsOnEdgesAndCornersAreInside)
{
    World world(still_world());
    const BodyId a = add_square(world, {0.0, 0.0}, 7);
    std::array<PointHit, 2> out;
    for (const Vec2 p : {Vec2{0.0, 0.0}, Vec2{0.5, 0.0}, Vec2{0.5, 0.5}, Vec2{-0.5, -0.5}, Vec2{0.0, -0.5}}) {
        ASSERT_EQ(world.query_point(p, out), 1u) << p.x << ", " << p.y;
        EXPECT_EQ(out[0].body, a);
        EXPECT_EQ(out[0].user_data, 7u);
        ASSERT_NE(out[0].triangle, PointHit::no_triangle);
    }
    for (const Vec2 p : {Vec2{0.5000000000000001, 0.0}, Vec2{0.0, -0.5000000000000001}, Vec2{0.6, 0.6}})
        EXPECT_EQ(points(world, p), 0u) << p.x << ", " << p.y;
}

TEST(WorldQuery, PointGivesTheFirstTriangleAndItsWeights)
{
    World world(still_world());
    add_square(world, {0.0, 0.0});
    std::array<PointHit, 1> out;
    // On the diagonal both triangles hold it: the first one is named.
    ASSERT_EQ(world.query_point({0.0, 0.0}, out), 1u);
    EXPECT_EQ(out[0].triangle, 0u);
    EXPECT_DOUBLE_EQ(out[0].weights[0], 0.5);
    EXPECT_DOUBLE_EQ(out[0].weights[1], 0.0);
    EXPECT_DOUBLE_EQ(out[0].weights[2], 0.5);
    // Inside the second triangle only: the weights give the point back.
    const Vec2 p{-0.3, 0.2};
    ASSERT_EQ(world.query_point(p, out), 1u);
    EXPECT_EQ(out[0].triangle, 1u);
    const auto tri = world.triangles(out[0].body)[1];
    Vec2 back;
    const std::uint32_t corners[3] = {tri.a, tri.b, tri.c};
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
        back += world.position(corners[k]) * out[0].weights[k];
        sum += out[0].weights[k];
    }
    EXPECT_NEAR(back.x, p.x, 1e-15);
    EXPECT_NEAR(back.y, p.y, 1e-15);
    EXPECT_DOUBLE_EQ(sum, 1.0);
}

TEST(WorldQuery, HitsComeInBodyOrderAndTheCountIsComplete)
{
    World world(still_world());
    const BodyId a = add_square(world, {0.0, 0.0});
    const BodyId b = add_square(world, {1.0, 0.0}); // shares the edge x = 0.5
    std::array<PointHit, 1> one;
    EXPECT_EQ(world.query_point({0.5, 0.2}, one), 2u);
    EXPECT_EQ(one[0].body, a);
    std::array<PointHit, 3> three;
    ASSERT_EQ(world.query_point({0.5, 0.2}, three), 2u);
    EXPECT_EQ(three[1].body, b);
    EXPECT_EQ(world.query_point({0.5, 0.2}, std::span<PointHit>{}), 2u);

    std::array<BodyHit, 1> box_one;
    EXPECT_EQ(world.query_box({{-2.0, -2.0}, {2.0, 2.0}}, box_one), 2u);
    EXPECT_EQ(box_one[0].body, a);
}

TEST(WorldQuery, BoxesMeetTheHullNotItsBoundingBox)
{
    World world(still_world());
    BodyDef turned = body_at({0.0, 0.0});
    turned.rotation = 0.25 * std::numbers::pi; // a diamond, corners about 0.7071 from its centre
    world.add_body(grid_square(1.0, 2, 1.0), turned);
    add_square(world, {3.0, 0.0});
    std::array<BodyHit, 2> out;
    EXPECT_EQ(world.query_box({{0.4, 0.4}, {0.6, 0.6}}, out), 0u)
        << "inside the bounding box, outside the hull";
    EXPECT_EQ(world.query_box({{-0.05, -0.05}, {0.05, 0.05}}, out), 1u) << "inside the hull";
    EXPECT_EQ(world.query_box({{-5.0, -5.0}, {5.0, 5.0}}, out), 2u) << "around both";
    EXPECT_EQ(world.query_box({{3.5, 0.5}, {4.0, 1.0}}, out), 1u) << "a corner touching a corner";
    EXPECT_EQ(world.query_box({{3.5, -2.0}, {3.5, 2.0}}, out), 1u) << "a flat box along an edge";
    EXPECT_EQ(world.query_box({{3.6, 0.6}, {4.0, 1.0}}, out), 0u);
    EXPECT_EQ(world.query_box({{1.0, 1.0}, {0.0, 0.0}}, out), 0u) << "min above max holds no point";
}

TEST(WorldQuery, RayThroughACornerHitsTheLowerEdge)
{
    World world(still_world());
    const BodyId a = add_square(world, {0.0, 0.0}, 11);
    const std::optional<RayHit> hit = world.ray_cast({-2.0, -2.0}, {2.0, 2.0});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->body, a);
    EXPECT_EQ(hit->hull_edge, 0u); // edges 3 and 0 meet at (-0.5, -0.5)
    EXPECT_EQ(hit->fraction, 0.375);
    EXPECT_EQ(hit->point, (Vec2{-0.5, -0.5}));
    EXPECT_EQ(hit->normal, (Vec2{0.0, -1.0}));
    EXPECT_EQ(hit->user_data, 11u);
    EXPECT_EQ(hit->obstacle, ObstacleId{});

    std::vector<RayHit> all;
    ASSERT_EQ(world.ray_cast_all({-2.0, -2.0}, {2.0, 2.0}, all), 4u);
    const std::uint32_t edges[4] = {0, 3, 1, 2};
    const double fractions[4] = {0.375, 0.375, 0.625, 0.625};
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(all[k].hull_edge, edges[k]) << k;
        EXPECT_EQ(all[k].fraction, fractions[k]) << k;
    }
}

TEST(WorldQuery, RayAlongAnEdgeHitsWhereTheyFirstOverlap)
{
    World world(still_world());
    add_square(world, {0.0, 0.0});
    const std::optional<RayHit> hit = world.ray_cast({-1.0, -0.5}, {1.0, -0.5});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->hull_edge, 0u);
    EXPECT_EQ(hit->fraction, 0.25);
    EXPECT_EQ(hit->normal, (Vec2{-1.0, 0.0})); // along the edge: against the ray
    // Starting on the edge, along it: at the start.
    const std::optional<RayHit> on = world.ray_cast({0.0, -0.5}, {1.0, -0.5});
    ASSERT_TRUE(on);
    EXPECT_EQ(on->fraction, 0.0);
    EXPECT_EQ(on->hull_edge, 0u);
}

TEST(WorldQuery, RayStartingInsideHitsOnTheWayOut)
{
    World world(still_world());
    add_square(world, {0.0, 0.0});
    const std::optional<RayHit> hit = world.ray_cast({0.0, 0.0}, {2.0, 0.0});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->hull_edge, 1u);
    EXPECT_EQ(hit->fraction, 0.25);
    EXPECT_EQ(hit->normal, (Vec2{-1.0, 0.0})); // facing the start, inside
    EXPECT_FALSE(world.ray_cast({0.0, 0.0}, {0.2, 0.1})) << "ends inside: touches no edge";
    EXPECT_FALSE(world.ray_cast({0.6, 0.0}, {2.0, 0.0})) << "leaves it behind";
}

TEST(WorldQuery, RaysStopAtSolidObstaclesThatTheFilterSees)
{
    World world(still_world());
    const Vec2 floor[] = {{-5.0, -1.0}, {5.0, -1.0}};
    ObstacleDef solid;
    solid.points = floor;
    solid.user_data = 42;
    solid.category = 0x2;
    const ObstacleId id = world.add_obstacle(solid);
    const Vec2 high[] = {{-5.0, 3.0}, {5.0, 3.0}};
    ObstacleDef sensor;
    sensor.points = high;
    sensor.sensor = true;
    world.add_obstacle(sensor);
    add_square(world, {0.0, 0.0});

    const std::optional<RayHit> down = world.ray_cast({3.0, 4.0}, {3.0, -4.0});
    ASSERT_TRUE(down) << "through the sensor obstacle to the floor";
    EXPECT_EQ(down->obstacle, id);
    EXPECT_EQ(down->body, BodyId{});
    EXPECT_EQ(down->segment, 0u);
    EXPECT_EQ(down->user_data, 42u);
    EXPECT_EQ(down->fraction, 0.625);
    EXPECT_EQ(down->normal, (Vec2{0.0, 1.0}));

    QueryFilter no_obstacles;
    no_obstacles.obstacles = false;
    EXPECT_FALSE(world.ray_cast({3.0, 4.0}, {3.0, -4.0}, no_obstacles));
    QueryFilter other;
    other.mask = 0x1;
    EXPECT_FALSE(world.ray_cast({3.0, 4.0}, {3.0, -4.0}, other)) << "the floor's category is not looked for";
    // The body first, then the floor; a ray that meets both at one point would name the body.
    const std::optional<RayHit> through = world.ray_cast({0.0, 4.0}, {0.0, -4.0});
    ASSERT_TRUE(through);
    EXPECT_NE(through->body, BodyId{});
    std::vector<RayHit> all;
    EXPECT_EQ(world.ray_cast_all({0.0, 4.0}, {0.0, -4.0}, all), 3u);
    EXPECT_EQ(all.back().obstacle, id);
}

TEST(WorldQuery, TiesBetweenABodyAndAnObstacleGoToTheBody)
{
    World world(still_world());
    const Vec2 ledge[] = {{-1.0, -0.5}, {1.0, -0.5}}; // along the square's bottom edge
    ObstacleDef ledge_def;
    ledge_def.points = ledge;
    const ObstacleId id = world.add_obstacle(ledge_def);
    const BodyId a = add_square(world, {0.0, 0.0});
    const std::optional<RayHit> hit = world.ray_cast({0.0, -2.0}, {0.0, 2.0});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->body, a);
    std::vector<RayHit> all;
    ASSERT_EQ(world.ray_cast_all({0.0, -2.0}, {0.0, 2.0}, all), 3u);
    EXPECT_EQ(all[0].body, a);
    EXPECT_EQ(all[1].obstacle, id);
    EXPECT_EQ(all[0].fraction, all[1].fraction);
}

TEST(WorldQuery, FiltersChooseBodiesAndSensors)
{
    World world(still_world());
    const BodyId plain = add_square(world, {0.0, 0.0}, 1, 0x1);
    const BodyId sensor = add_square(world, {0.0, 0.0}, 2, 0x4, true);
    std::array<PointHit, 2> out;
    ASSERT_EQ(world.query_point({0.1, 0.1}, out), 2u) << "sensors are seen by default";
    EXPECT_EQ(out[0].body, plain);
    EXPECT_EQ(out[1].body, sensor);
    QueryFilter no_sensors;
    no_sensors.sensors = false;
    ASSERT_EQ(world.query_point({0.1, 0.1}, out, no_sensors), 1u);
    EXPECT_EQ(out[0].body, plain);
    QueryFilter only_4;
    only_4.mask = 0x4;
    ASSERT_EQ(world.query_point({0.1, 0.1}, out, only_4), 1u);
    EXPECT_EQ(out[0].user_data, 2u);
    QueryFilter refused;
    refused.category = 0x8; // the bodies' masks take everything: still seen
    EXPECT_EQ(world.query_point({0.1, 0.1}, out, refused), 2u);
    const std::optional<ParticleHit> near = world.closest_particle({0.4, 0.4}, 1.0, only_4);
    ASSERT_TRUE(near);
    EXPECT_EQ(near->body, sensor);
    EXPECT_EQ(near->user_data, 2u);
    std::array<BodyHit, 2> boxes;
    EXPECT_EQ(world.query_box({{0.0, 0.0}, {0.1, 0.1}}, boxes, no_sensors), 1u);
    EXPECT_EQ(world.ray_cast({-2.0, 0.0}, {0.0, 0.0}, only_4)->body, sensor);
}

TEST(WorldQuery, MasksOfBodiesRefuseQueries)
{
    World world(still_world());
    BodyDef def = body_at({0.0, 0.0});
    def.mask = 0x2;
    world.add_body(grid_square(1.0, 2, 1.0), def);
    QueryFilter asks;
    asks.category = 0x1;
    EXPECT_EQ(points(world, {0.0, 0.0}, asks), 0u);
    asks.category = 0x2;
    EXPECT_EQ(points(world, {0.0, 0.0}, asks), 1u);
}

TEST(WorldQuery, ClosestParticleTiesGoToTheLowerIndex)
{
    World world(still_world());
    const BodyId a = add_square(world, {0.0, 0.0});
    const BodyId b = add_square(world, {2.0, 0.0});
    const std::optional<ParticleHit> centre = world.closest_particle({0.0, 0.0}, 10.0);
    ASSERT_TRUE(centre);
    EXPECT_EQ(centre->body, a);
    EXPECT_EQ(centre->particle, 0u);
    EXPECT_EQ(centre->position, (Vec2{-0.5, -0.5}));
    EXPECT_DOUBLE_EQ(centre->distance, std::sqrt(0.5));
    // Between the bodies: a's right corners and b's left ones all 0.5 away (and 0.5 above/below).
    const std::optional<ParticleHit> between = world.closest_particle({1.0, 0.0}, 10.0);
    ASSERT_TRUE(between);
    EXPECT_EQ(between->body, a);
    EXPECT_EQ(between->particle, 1u);
    EXPECT_FALSE(world.closest_particle({0.0, 0.0}, 0.7)) << "every corner is 0.7071 away";
    EXPECT_TRUE(world.closest_particle({0.0, 0.0}, std::sqrt(0.5)));
    EXPECT_FALSE(world.closest_particle({0.0, 0.0}, -1.0));
    const std::optional<ParticleHit> far = world.closest_particle({2.6, 0.5}, 0.2);
    ASSERT_TRUE(far);
    EXPECT_EQ(far->body, b);
    EXPECT_EQ(far->particle, 3u);
}

TEST(WorldQuery, AnswersFollowStepsAndRemovals)
{
    World world(still_world());
    const Vec2 floor[] = {{-5.0, -3.0}, {5.0, -3.0}};
    ObstacleDef floor_def;
    floor_def.points = floor;
    const ObstacleId ground = world.add_obstacle(floor_def);
    const BodyId a = add_square(world, {0.0, 0.0});
    BodyDef moving = body_at({3.0, 0.0}, {-6.0, 0.0});
    const BodyId b = world.add_body(grid_square(1.0, 2, 1.0), moving);
    std::array<PointHit, 2> out;
    ASSERT_EQ(world.query_point({3.0, 0.0}, out), 1u);
    EXPECT_EQ(out[0].body, b);
    EXPECT_EQ(points(world, {2.0, 0.0}), 0u);
    for (int s = 0; s < 20; ++s) world.step(); // b moves 1 m left in 1/6 s at 120 Hz
    ASSERT_EQ(world.query_point({2.0, 0.0}, out), 1u) << "the index follows the step";
    EXPECT_EQ(out[0].body, b);
    EXPECT_EQ(points(world, {3.0, 0.0}), 0u);
    EXPECT_TRUE(world.closest_particle({1.5, -0.5}, 0.05));

    world.destroy_body(a);
    EXPECT_EQ(points(world, {0.0, 0.0}), 0u) << "after destroy_body";
    ASSERT_EQ(world.query_point({2.0, 0.0}, out), 1u);
    EXPECT_EQ(out[0].body, b);
    EXPECT_EQ(world.ray_cast({-4.0, 0.0}, {-4.0, -4.0})->obstacle, ground);
    world.destroy_obstacle(ground);
    EXPECT_FALSE(world.ray_cast({-4.0, 0.0}, {-4.0, -4.0})) << "after destroy_obstacle";
    const BodyId c = add_square(world, {-4.0, -2.0});
    EXPECT_EQ(world.ray_cast({-4.0, 0.0}, {-4.0, -4.0})->body, c) << "after add_body";
}

TEST(WorldQuery, EmptyWorldsAndBadInputsFindNothing)
{
    World world(still_world());
    std::array<PointHit, 1> out;
    EXPECT_EQ(world.query_point({0.0, 0.0}, out), 0u);
    EXPECT_FALSE(world.ray_cast({0.0, 0.0}, {1.0, 1.0}));
    EXPECT_FALSE(world.closest_particle({0.0, 0.0}, INFINITY));
    add_square(world, {0.0, 0.0});
    EXPECT_EQ(world.query_point({NAN, 0.0}, out), 0u);
    EXPECT_FALSE(world.ray_cast({NAN, 0.0}, {1.0, 1.0}));
    EXPECT_FALSE(world.closest_particle({0.0, 0.0}, NAN));
    EXPECT_TRUE(world.closest_particle({100.0, 0.0}, INFINITY));
    const std::optional<RayHit> dot = world.ray_cast({0.5, 0.0}, {0.5, 0.0});
    ASSERT_TRUE(dot) << "a ray of no length on an edge";
    EXPECT_EQ(dot->fraction, 0.0);
    EXPECT_EQ(dot->normal, (Vec2{1.0, 0.0})) << "the edge's outer normal";
}

TEST(WorldQuery, LongRaysFromFarAwayFindTheFirstBody)
{
    World world(still_world());
    for (int k = 0; k < 50; ++k) add_square(world, {2.0 * k, 0.0}, static_cast<std::uint64_t>(k));
    const std::optional<RayHit> hit = world.ray_cast({-1e6, 0.1}, {1e6, 0.1});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->user_data, 0u);
    const std::optional<RayHit> back = world.ray_cast({1e6, 0.1}, {-1e6, 0.1});
    ASSERT_TRUE(back);
    EXPECT_EQ(back->user_data, 49u);
    std::vector<RayHit> all;
    EXPECT_EQ(world.ray_cast_all({-1e6, 0.1}, {1e6, 0.1}, all), 100u);
}

TEST(WorldQuery, SeveralThreadsMayQueryAtOnce)
{
    World world(world_with([](WorldDef& d) { d.gravity = {0.0, -9.81}; }));
    for (int k = 0; k < 20; ++k) add_square(world, {1.5 * (k % 5), 1.5 * (k / 5)});
    for (int round = 0; round < 5; ++round) {
        world.step(); // every thread finds the index stale; one rebuilds it
        std::array<std::size_t, 4> counts{};
        std::vector<std::thread> threads;
        for (std::size_t t = 0; t < counts.size(); ++t) {
            threads.emplace_back([&world, &counts, t] {
                for (int k = 0; k < 20; ++k)
                    counts[t] += points(world, world.center_of_mass(world.bodies()[k].id));
            });
        }
        for (std::thread& thread : threads) thread.join();
        for (const std::size_t c : counts) EXPECT_EQ(c, 20u);
    }
}

// The example of docs/runtime.md, "Asking the world: queries", as written there.
TEST(WorldQuery, TheDocumentedExampleRuns)
{
    World world(still_world());
    const Vec2 floor[] = {{-5.0, -1.0}, {5.0, -1.0}};
    world.add_obstacle(floor);
    add_square(world, {0.0, 0.0}, 5);
    const Vec2 mouse{0.1, 0.2}, eye{-3.0, 0.0}, target{3.0, 0.0}, blast{0.5, 0.5};
    AttachmentId drag;
    // From here as in the document (with meko:: spelled out there).
    std::array<meko::PointHit, 4> under;
    const std::size_t found = world.query_point(mouse, under); // how many bodies contain it
    if (found > 0) {
        const meko::PointHit& top = under[std::min(found, under.size()) - 1]; // the last added of them
        drag = world.add_drag(top.body, mouse);
    }
    // A line of sight: the first body or wall in between.
    if (const std::optional<meko::RayHit> hit = world.ray_cast(eye, target)) {
        if (hit->body != meko::BodyId{})
            std::printf("body %llu at %.2f of the way\n", static_cast<unsigned long long>(hit->user_data),
                        hit->fraction);
        else
            std::printf("wall, segment %u\n", hit->segment);
    }
    // Everything a blast's box catches, sensors left out.
    meko::QueryFilter solid;
    solid.sensors = false;
    std::array<meko::BodyHit, 32> caught;
    const std::size_t count =
        world.query_box({blast - meko::Vec2{1.0, 1.0}, blast + meko::Vec2{1.0, 1.0}}, caught, solid);
    for (std::size_t k = 0; k < std::min(count, caught.size()); ++k)
        world.apply_body_force(caught[k].body, {0.0, 50.0});
    // Up to here.
    EXPECT_TRUE(world.is_valid(drag));
    EXPECT_EQ(count, 1u);
}

} // namespace
} // namespace meko::test
