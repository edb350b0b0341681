#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "../test_assets.hpp"
#include "meko/world.hpp"

// Every allocation in this executable is counted, so a test can prove that stepping a world never
// allocates: all storage is reserved when bodies and obstacles are added.

namespace {
std::atomic<long> allocations{0};
}

// GCC pairs the replaced operator new[] with operator delete[] and, seeing free() there, warns of
// a mismatch that is not one: both sides use malloc and free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size)
{
    ++allocations;
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size)
{
    return operator new(size);
}
void operator delete(void* p) noexcept
{
    std::free(p);
}
void operator delete[](void* p) noexcept
{
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept
{
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
    std::free(p);
}
#pragma GCC diagnostic pop

namespace meko {
namespace {

TEST(StepAllocation, SteppingNeverAllocatesWithAnyIntegrator)
{
    for (Integrator integrator : all_integrators()) {
        // Automatic substeps: every integrator stays stable, so the bodies land and rest on the
        // floor (at a fixed 4 substeps the explicit ones blew the stiff square up, unnoticed).
        World world(test::world_def({0.0, -9.81}, integrator, 1.0 / 120.0, auto_substeps));
        const Vec2 floor[] = {{-10.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}};
        world.add_obstacle(floor);
        world.add_body(test::grid_square(1.0, 4, 0.1, {2000.0, 5.0, 0.0, 0.0}), test::body_at({0.0, 1.0}));
        world.add_body(test::grid_square(1.0, 3, 0.1, {2000.0, 5.0, 20000.0, 50.0}),
                       test::body_at({3.0, 0.6}));
        ASSERT_GT(world.bounding_box(world.bodies()[0].id).min.y, 0.4) << "starts in the air";
        const long before = allocations.load();
        for (int s = 0; s < 300; ++s) {
            world.apply_body_force(world.bodies()[0].id, {1.0, 0.0});
            world.step();
            world.update(1.0 / 60.0);
        }
        EXPECT_EQ(allocations.load() - before, 0) << to_string(integrator);
        // The body fell onto the floor and rests there: the contact code ran inside the counted
        // steps (a count of reflections would not show it: resting contact needs none).
        const Box box = world.bounding_box(world.bodies()[0].id);
        EXPECT_LT(box.min.y, 0.05) << to_string(integrator) << ": resting on the floor";
        EXPECT_GT(box.min.y, -1e-6) << to_string(integrator) << ": not through it";
    }
}

// Attachments, pins, a drag, tearing and plasticity: stepping with them (and breaking and tearing
// during it) never allocates either.
TEST(StepAllocation, JointsNeverAllocateWithAnyIntegrator)
{
    for (Integrator integrator : all_integrators()) {
        World world(test::world_def({0.0, -9.81}, integrator, 1.0 / 120.0, auto_substeps));
        const Vec2 floor[] = {{-10.0, 0.0}, {10.0, 0.0}};
        world.add_obstacle(floor);
        const BodyId a = world.add_body(test::grid_square(0.5, 4, 0.1, {2000.0, 5.0, 0.0, 0.0}),
                                        test::body_with([](BodyDef& d) {
                                            d.position = {0.0, 1.0};
                                            d.tear_strain = 0.3;
                                        }));
        const BodyId b = world.add_body(test::grid_square(0.5, 4, 0.1, {2000.0, 5.0, 0.0, 0.0}),
                                        test::body_with([](BodyDef& d) {
                                            d.position = {1.0, 1.0};
                                            d.plasticity = {0.01, 10.0, 0.3};
                                        }));
        AttachmentDef join;
        join.a = particle_point(a, 7);
        join.b = triangle_point(b, 0, {0.2, 0.3, 0.5});
        join.frequency = 2.0;
        join.damping_ratio = 0.3;
        join.max_force = 3.0; // breaks once the bodies land
        world.add_attachment(join);
        const PinId pin = world.add_pin(a, 12);
        world.add_pin(a, 15); // held while 12 moves away
        const AttachmentId drag = world.add_drag(b, world.center_of_mass(b));
        const long before = allocations.load();
        std::size_t broken = 0, torn = 0;
        for (int s = 0; s < 240; ++s) {
            world.move_pin(pin, world.pin_target(pin) + Vec2{-0.003, 0.0}); // pulls a apart: it tears
            world.move_drag(drag, Vec2{2.0, 1.0});
            world.step();
            broken += world.broken_attachments().size();
            torn += world.torn_springs().size();
        }
        EXPECT_EQ(allocations.load() - before, 0) << to_string(integrator);
        EXPECT_EQ(broken, 1u) << to_string(integrator);
        EXPECT_GT(torn, 0u) << to_string(integrator);
    }
}

TEST(StepAllocation, BodiesLandingOnEachOtherNeverAllocate)
{
    World world(test::world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 120.0, 4));
    const Vec2 box[] = {{-2.0, 10.0}, {-2.0, 0.0}, {0.0, -0.2}, {2.0, 0.0}, {2.0, 10.0}};
    world.add_obstacle(box);
    for (int k = 0; k < 6; ++k)
        world.add_body(test::grid_square(1.0, 4, 0.1, {4000.0, 5.0}),
                       test::body_at({0.6 * (k % 2) - 0.3, 0.7 + 1.1 * k}));
    const long before = allocations.load();
    std::uint64_t contacts = 0;
    for (int s = 0; s < 600; ++s) {
        world.step();
        contacts += world.last_body_contacts();
    }
    EXPECT_EQ(allocations.load() - before, 0);
    EXPECT_GT(contacts, 1000u) << "the bodies were meant to land on each other";
}

// A game that spawns and destroys bodies all the time: once a body has been destroyed, adding one no
// larger with the same body model (a real baked asset, with pressure and shape matching bodies
// about) allocates nothing, and neither does the destroy, with every integrator.
TEST(StepAllocation, DestroyAndAddAgainAllocatesNothing)
{
    const Asset blob = read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/blob.greedy.meko");
    for (Integrator integrator : all_integrators()) {
        WorldDef def = test::world_def({0.0, -9.81}, integrator, 1.0 / 120.0, auto_substeps);
        def.workers = 2;
        World world(def);
        const Vec2 box[] = {{-3.0, 10.0}, {-3.0, 0.0}, {3.0, 0.0}, {3.0, 10.0}};
        world.add_obstacle(box);
        for (int k = 0; k < 6; ++k) {
            BodyDef body = test::body_at({-2.0 + 0.8 * k, 0.8});
            if (k % 3 == 1) body.pressure = 100.0;
            if (k % 3 == 2) body.shape_stiffness = 0.5;
            world.add_body(blob, body);
        }
        for (int s = 0; s < 30; ++s) world.step();
        world.destroy_body(world.bodies()[2].id); // the first removal may size the free list
        world.add_body(blob, test::body_at({0.0, 3.0}));
        for (int s = 0; s < 30; ++s) world.step();
        const long before = allocations.load();
        for (int round = 0; round < 4; ++round) {
            const Body gone = world.bodies()[static_cast<std::size_t>(round)];
            world.destroy_body(gone.id);
            BodyDef body = test::body_at({-1.0 + 0.5 * round, 3.0}); // the same size and body model
            body.pressure = gone.model.pressure;
            body.shape_stiffness = gone.model.shape_stiffness;
            world.add_body(blob, body);
            for (int s = 0; s < 10; ++s) world.step();
        }
        EXPECT_EQ(allocations.load() - before, 0) << to_string(integrator);
        EXPECT_EQ(world.bodies().size(), 6u);
    }
}

// Events: after the first steps (their lists and pair sets grown once), stepping a pile that reports
// contacts, with a sensor zone and a sensor body, and reading every list allocates nothing.
TEST(StepAllocation, EventsAllocateNothingOnceRunning)
{
    World world(test::world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 120.0, auto_substeps));
    const Vec2 box[] = {{-3.0, 10.0}, {-3.0, 0.0}, {3.0, 0.0}, {3.0, 10.0}};
    world.add_obstacle(box);
    const Vec2 zone[] = {{-3.0, 0.0}, {3.0, 0.0}, {3.0, 0.6}, {-3.0, 0.6}, {-3.0, 0.0}};
    ObstacleDef sensor;
    sensor.points = zone;
    sensor.sensor = true;
    world.add_obstacle(sensor);
    const Asset square = test::grid_square(0.5, 4, 0.05);
    for (int k = 0; k < 12; ++k) {
        BodyDef body = test::body_at({-2.2 + 0.8 * (k % 6), 0.8 + 0.8 * (k / 6)});
        body.contact_events = true;
        body.sensor = k == 11;
        world.add_body(square, body);
    }
    std::size_t seen = 0;
    const auto read = [&world, &seen] {
        seen += world.contact_begins().size() + world.contact_ends().size() + world.sensor_enters().size() +
                world.sensor_exits().size() + world.sleep_events().size();
    };
    for (int s = 0; s < 120; ++s) {
        world.step();
        read();
    }
    const long before = allocations.load();
    for (int s = 0; s < 240; ++s) {
        world.step();
        read();
    }
    EXPECT_EQ(allocations.load() - before, 0);
    EXPECT_GT(seen, 12u);
}

// Queries: the first one after bodies were added sizes the index; every later first-hit query, and
// the index rebuilt after each step, allocates nothing (ray_cast_all may: it fills a vector).
TEST(QueryAllocation, FirstHitQueriesAllocateNothingAfterTheFirst)
{
    World world(test::world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 60.0, auto_substeps));
    const Vec2 box[] = {{-3.0, 10.0}, {-3.0, 0.0}, {3.0, 0.0}, {3.0, 10.0}};
    world.add_obstacle(box);
    for (int k = 0; k < 8; ++k)
        world.add_body(test::grid_square(0.5, 4, 0.1), test::body_at({-2.0 + 0.6 * k, 1.0 + 0.3 * k}));
    std::array<PointHit, 4> points;
    std::array<BodyHit, 4> boxes;
    const auto query = [&](Vec2 at) {
        std::size_t found = world.query_point(at, points);
        found += world.query_box({at - Vec2{0.3, 0.3}, at + Vec2{0.3, 0.3}}, boxes);
        found += world.ray_cast(at + Vec2{-2.0, 1.0}, at + Vec2{2.0, -1.0}).has_value() ? 1 : 0;
        found += world.closest_particle(at, 0.5).has_value() ? 1 : 0;
        return found;
    };
    query({0.0, 1.0}); // sizes the index
    long during = 0;
    std::size_t found = 0;
    for (int s = 0; s < 120; ++s) {
        world.step();
        if (s == 60) { // the same bodies again: destroyed and added back, the index as large
            const Body gone = world.bodies()[3];
            world.destroy_body(gone.id);
            world.add_body(test::grid_square(0.5, 4, 0.1), test::body_at({0.0, 4.0}));
        }
        const long before = allocations.load();
        for (const Body& b : world.bodies()) found += query(world.center_of_mass(b.id));
        during += allocations.load() - before;
    }
    EXPECT_EQ(during, 0);
    EXPECT_GT(found, 120u * 8u * 3u) << "the queries found the bodies";
}

} // namespace
} // namespace meko
