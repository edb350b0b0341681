// Attachments: momentum of a joined pair, ropes that never push, breaking at the maximum force,
// Box2D's frequency convention, drags, ids and errors, every integrator.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../test_assets.hpp"
#include "meko/error.hpp"
#include "meko/world.hpp"

namespace meko::test {
namespace {

Asset soft_square()
{
    SpringCoefficients c;
    c.stiffness = 500.0;
    c.damping = 0.5;
    return grid_square(0.4, 3, 0.2, c);
}

WorldDef free_world(Integrator integrator, Vec2 gravity = {})
{
    WorldDef def = world_def(gravity, integrator, 1.0 / 120.0, auto_substeps);
    def.sleeping = false;
    return def;
}

Vec2 momentum(const World& world)
{
    Vec2 p;
    for (std::uint32_t k = 0; k < world.particle_count(); ++k) p += world.velocity(k) * world.masses()[k];
    return p;
}

double sum_mv(const World& world)
{
    double s = 0.0;
    for (std::uint32_t k = 0; k < world.particle_count(); ++k)
        s += world.masses()[k] * length(world.velocity(k));
    return s;
}

class JoinedPair : public ::testing::TestWithParam<Integrator> {};

// Two bodies spinning and flying apart, held by a spring between a particle of one and a triangle
// point of the other: no external force, so momentum stays put.
TEST_P(JoinedPair, KeepsLinearMomentum)
{
    World world(free_world(GetParam()));
    const BodyId a = world.add_body(soft_square(), body_at({0.0, 0.0}, {-1.0, 0.5}));
    const BodyId b = world.add_body(soft_square(), body_at({0.7, 0.1}, {1.0, -0.2}));
    AttachmentDef def;
    def.a = particle_point(a, 5);
    def.b = triangle_point(b, 1, {0.2, 0.3, 0.5});
    def.stiffness = 300.0;
    def.damping = 0.3;
    const AttachmentId spring = world.add_attachment(def);
    const Vec2 start = momentum(world);
    double scale = 0.0, drift = 0.0;
    for (int k = 0; k < 10000; ++k) {
        world.step();
        scale = std::max(scale, sum_mv(world));
        drift = std::max(drift, length(momentum(world) - start));
    }
    EXPECT_LE(drift, 1e-12 * scale) << "sum m|v| up to " << scale;
    EXPECT_LT(world.attachment_length(spring), 10.0); // still together
}

INSTANTIATE_TEST_SUITE_P(Integrators, JoinedPair,
                         ::testing::ValuesIn(every_integrator.begin(), every_integrator.end()),
                         [](const auto& param) { return integrator_test_name(param.param); });

class Rope : public ::testing::TestWithParam<Integrator> {};

// Two bodies falling side by side, closer than the rope's length: it never pushes (or pulls), so
// each falls freely, exactly as without it.
TEST_P(Rope, NeverPushesWhileSlack)
{
    const auto fall = [&](bool roped) {
        WorldDef settings = free_world(GetParam(), {0.0, -9.81});
        settings.substeps = 8; // the same step with the rope (auto would count its stiffness)
        World world(settings);
        const BodyId a = world.add_body(soft_square(), body_at({0.0, 0.0}, {-0.2, 0.0}));
        const BodyId b = world.add_body(soft_square(), body_at({0.6, 0.0}, {0.2, 0.0}));
        if (roped) {
            AttachmentDef def;
            def.a = particle_point(a, 4);
            def.b = particle_point(b, 4);
            def.kind = AttachmentKind::rope;
            def.rest_length = 1.0;
            def.stiffness = 1e4;
            def.damping = 10.0;
            world.add_attachment(def);
        }
        for (int k = 0; k < 60; ++k) world.step(); // 0.5 s: 0.8 m apart at most, under the rope's 1 m
        return std::pair{world.center_of_mass(a), world.center_of_mass(b)};
    };
    const auto [free_a, free_b] = fall(false);
    const auto [rope_a, rope_b] = fall(true);
    // The same motion (implicit-euler solves the roped pair as one system: to its tolerance).
    EXPECT_LT(length(free_a - rope_a), 1e-9);
    EXPECT_LT(length(free_b - rope_b), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Integrators, Rope,
                         ::testing::ValuesIn(every_integrator.begin(), every_integrator.end()),
                         [](const auto& param) { return integrator_test_name(param.param); });

TEST(Rope, HoldsAHangingBodyAtItsLength)
{
    World world(free_world(Integrator::symplectic_euler, {0.0, -9.81}));
    const BodyId a = world.add_body(soft_square(), body_at({0.0, 0.0}));
    AttachmentDef def;
    def.a = particle_point(a, 4);
    def.b = world_point({0.0, 0.0});
    def.kind = AttachmentKind::rope;
    def.rest_length = 0.5;
    def.stiffness = 2000.0;
    def.damping = 20.0;
    const AttachmentId rope = world.add_attachment(def);
    for (int k = 0; k < 1200; ++k) world.step(); // it falls 0.5 m, bounces on the rope and settles
    // Stretched by the weight only: 1.8 kg * 9.81 / 2000 N/m = 8.8 mm.
    EXPECT_NEAR(world.attachment_length(rope), 0.5 + 1.8 * 9.81 / 2000.0, 1e-3);
}

// A body hanging from a world point by an attachment, pulled down by a force growing slowly: it
// breaks when the attachment's force reaches its maximum.
TEST(Attachment, BreaksAtItsMaximumForce)
{
    WorldDef wd = free_world(Integrator::symplectic_euler);
    World world(wd);
    const BodyId body = world.add_body(soft_square(), body_at({0.0, 0.0}));
    AttachmentDef def;
    def.a = particle_point(body, 4);
    def.b = world_point(world.position(world.body(body).first_particle + 4));
    def.stiffness = 5000.0;
    def.damping = 50.0;
    def.max_force = 40.0;
    const AttachmentId id = world.add_attachment(def);
    double pulled = 0.0;
    for (int k = 0; k < 120 * 20 && world.broken_attachments().empty(); ++k) {
        pulled = 5.0 * world.time(); // N: 5 N/s
        world.apply_body_force(body, {0.0, -pulled});
        world.step();
    }
    ASSERT_EQ(world.broken_attachments().size(), 1u);
    EXPECT_EQ(world.broken_attachments()[0].attachment, id);
    EXPECT_NEAR(pulled / def.max_force, 1.0, 0.02) << "broke under " << pulled << " N";
    EXPECT_GT(world.broken_attachments()[0].force, def.max_force);
    EXPECT_FALSE(world.is_valid(id));
    EXPECT_EQ(world.attachment_count(), 0u);
    world.step();
    EXPECT_TRUE(world.broken_attachments().empty()); // the list is the last call's
}

TEST(Attachment, FrequencyGivesTheBodyThatOscillation)
{
    // A stiff body on a soft attachment to a world point, no gravity: it oscillates at the frequency.
    World world(free_world(Integrator::rk4));
    SpringCoefficients c;
    c.stiffness = 1e5;
    c.damping = 5.0;
    const BodyId body = world.add_body(grid_square(0.2, 3, 0.1, c), body_at({0.0, 0.0}));
    AttachmentDef def;
    def.a = particle_point(body, 4);
    def.b = world_point({0.0, 0.0});
    def.rest_length = 0.0;
    def.frequency = 2.0;
    world.add_attachment(def);
    world.set_body_velocity(body, {0.1, 0.0});
    double last = 0.0, first_cross = -1.0, last_cross = -1.0;
    int crossings = 0;
    while (world.time() < 3.0) {
        world.step();
        const double x = world.center_of_mass(body).x;
        if (world.step_count() > 1 && (last < 0.0) != (x < 0.0)) {
            const double t = world.time();
            if (first_cross < 0.0) first_cross = t;
            last_cross = t;
            ++crossings;
        }
        last = x;
    }
    ASSERT_GE(crossings, 5);
    const double period = 2.0 * (last_cross - first_cross) / (crossings - 1);
    EXPECT_NEAR(period, 0.5, 0.5 * 0.02);
}

TEST(Attachment, DefinitionErrors)
{
    World world(free_world(Integrator::symplectic_euler));
    const BodyId body = world.add_body(soft_square());
    const auto fails = [&](auto change, const char* field) {
        AttachmentDef def;
        def.a = particle_point(body, 0);
        def.b = world_point({1.0, 1.0});
        def.stiffness = 10.0;
        change(def);
        try {
            world.add_attachment(def);
            ADD_FAILURE() << "accepted: " << field;
        } catch (const Error& e) {
            EXPECT_EQ(e.field().rfind(field, 0), 0u) << e.what();
        }
    };
    fails([](AttachmentDef& d) { d.a.particle = 9; }, "attachment.a.particle");
    fails([&](AttachmentDef& d) { d.b = triangle_point(body, 8, {1.0, 0.0, 0.0}); }, "attachment.b.triangle");
    fails([&](AttachmentDef& d) { d.b = triangle_point(body, 0, {0.5, 0.6, 0.0}); }, "attachment.b.weights");
    fails([](AttachmentDef& d) { d.a = world_point({0.0, 0.0}); }, "attachment");
    fails([](AttachmentDef& d) { d.stiffness = -1.0; }, "attachment.stiffness");
    fails([](AttachmentDef& d) { d.rest_length = -1.0; }, "attachment.rest_length");
    fails([](AttachmentDef& d) { d.max_force = 0.0; }, "attachment.max_force");
    fails([&](AttachmentDef& d) { d.b = particle_point(body, 0); }, "attachment");
    fails([](AttachmentDef& d) { d.a.body = BodyId{7, 1, 99}; }, "body id");
    EXPECT_EQ(world.attachment_count(), 0u);
}

TEST(Attachment, GoesWithItsBody)
{
    World world(free_world(Integrator::symplectic_euler));
    const BodyId a = world.add_body(soft_square(), body_at({0.0, 0.0}));
    const BodyId b = world.add_body(soft_square(), body_at({1.0, 0.0}));
    const BodyId c = world.add_body(soft_square(), body_at({2.0, 0.0}));
    AttachmentDef def;
    def.stiffness = 100.0;
    def.a = particle_point(a, 0);
    def.b = particle_point(b, 0);
    const AttachmentId ab = world.add_attachment(def);
    def.a = particle_point(b, 8);
    def.b = particle_point(c, 3);
    const AttachmentId bc = world.add_attachment(def);
    def.a = particle_point(c, 5);
    def.b = world_point({3.0, 0.0});
    const AttachmentId cw = world.add_attachment(def);
    const Vec2 c5 = world.attachment_point(cw, 0);
    world.destroy_body(a);
    EXPECT_FALSE(world.is_valid(ab));
    EXPECT_TRUE(world.is_valid(bc));
    EXPECT_EQ(world.attachment_count(), 2u);
    EXPECT_TRUE(world.broken_attachments().empty());
    // The ones left still name the same particles, now moved down in the arrays.
    EXPECT_EQ(world.attachment_point(cw, 0), c5);
    EXPECT_EQ(world.attachment_point(bc, 1), world.position(world.body(c).first_particle + 3));
    world.destroy_body(b);
    EXPECT_FALSE(world.is_valid(bc));
    EXPECT_EQ(world.attachment_point(cw, 0), c5);
}

TEST(Drag, PullsTheGrabbedPointToTheTarget)
{
    World world(free_world(Integrator::symplectic_euler, {0.0, -9.81}));
    const BodyId body = world.add_body(soft_square(), body_at({0.0, 0.0}));
    const Vec2 grab{0.05, 0.03};
    const AttachmentId drag = world.add_drag(body, grab);
    EXPECT_NEAR(length(world.attachment_point(drag, 0) - grab), 0.0, 1e-12); // inside a triangle: that point
    const Vec2 target{1.0, 0.5};
    world.move_drag(drag, target);
    for (int k = 0; k < 240; ++k) world.step();
    EXPECT_LT(length(world.attachment_point(drag, 0) - target), 0.05)
        << "the drag holds the body up, near the cursor";
    world.end_drag(drag);
    EXPECT_FALSE(world.is_valid(drag));
    EXPECT_THROW(world.move_drag(drag, target), Error);
}

TEST(Drag, ForceIsCapped)
{
    World world(free_world(Integrator::symplectic_euler));
    const BodyId body = world.add_body(soft_square(), body_at({0.0, 0.0}));
    DragDef def;
    def.max_acceleration = 10.0; // m/s^2: a weak hand
    const AttachmentId drag = world.add_drag(body, {0.0, 0.0}, def);
    world.move_drag(drag, {100.0, 0.0});
    world.step();
    EXPECT_LE(world.attachment_force(drag), 10.0 * world.body(body).mass * (1.0 + 1e-12));
    EXPECT_GT(world.attachment_force(drag), 0.0);
    EXPECT_TRUE(world.is_valid(drag)); // capped, never broken
}

} // namespace
} // namespace meko::test
