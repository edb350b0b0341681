#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"
#include "meko/scene.hpp"
#include "test_assets.hpp"

namespace meko {
namespace {

namespace fs = std::filesystem;

// A scratch folder per test, removed afterwards.
class SceneLoading : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir = fs::temp_directory_path() /
              ("meko_scene_loading_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir);
        fs::create_directories(dir / "assets");
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

TEST_F(SceneLoading, PlacesBodiesAsTheSceneSays)
{
    const Asset square = test::grid_square(2.0, 3, 0.5, {100.0, 1.0, 900.0, 9.0});
    write_asset(square, dir / "assets" / "square.meko", AssetFormat::binary);
    Scene scene;
    scene.world.gravity = {0.0, -3.0};
    scene.world.integrator = Integrator::rk4;
    scene.world.dt = 0.01;
    scene.world.substeps = 3;
    scene.world.contact = {0.4, 0.2, false, true};
    scene.obstacles = {{{-5.0, 0.0}, {5.0, 0.0}}, {{-5.0, 5.0}, {-5.0, 0.0}, {-6.0, -1.0}}};
    SceneBody a;
    a.asset = "assets/square.meko";
    a.def.position = {1.0, 2.0};
    a.def.velocity = {0.5, -0.25};
    a.def.rotation = std::acos(-1.0); // half a turn
    a.def.scale = 0.5;
    a.def.stiffness_scale = 2.0;
    a.def.damping_scale = 3.0;
    a.def.shape_keeping = ShapeKeeping::area;
    SceneBody b = a;
    b.def.position = {-1.0, 4.0};
    b.def.stretch_limit = false;
    b.def.category = 0x4u;
    b.def.mask = 0x3u;
    scene.bodies = {a, b};
    write_file_atomically(dir / "drop.scene.json", encode_scene_json(scene));

    const Scene loaded = read_scene(dir / "drop.scene.json");
    const World world = load_world(loaded);
    EXPECT_EQ(world.def().integrator, Integrator::rk4);
    EXPECT_EQ(world.def().substeps, 3);
    EXPECT_DOUBLE_EQ(world.def().gravity.y, -3.0);
    EXPECT_DOUBLE_EQ(world.def().contact.restitution, 0.4);
    EXPECT_FALSE(world.def().contact.bodies);
    EXPECT_TRUE(world.def().contact.self);
    EXPECT_EQ(world.obstacles().size(), 3u);
    ASSERT_EQ(world.bodies().size(), 2u);
    const Vec2 com = world.center_of_mass(world.bodies()[0].id);
    EXPECT_NEAR(com.x, 1.0, 1e-12);
    EXPECT_NEAR(com.y, 2.0, 1e-12);
    // Half a turn maps the first grid particle (rest offset (-1, -1), scaled to (-0.5, -0.5)) to (+0.5,
    // +0.5).
    EXPECT_NEAR(world.position(0).x, 1.5, 1e-12);
    EXPECT_NEAR(world.position(0).y, 2.5, 1e-12);
    EXPECT_DOUBLE_EQ(world.velocity(4).x, 0.5);
    EXPECT_NEAR(world.hull_area(world.bodies()[0].id), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(world.spring_stiffness()[0], 200.0);
    EXPECT_DOUBLE_EQ(world.spring_damping()[0], 3.0);
    EXPECT_DOUBLE_EQ(world.spring_rest_lengths()[0], 0.5);
    EXPECT_EQ(world.bodies()[0].shape_keeping, ShapeKeeping::area);
    EXPECT_TRUE(world.bodies()[0].stretch_limit);
    EXPECT_FALSE(world.bodies()[1].stretch_limit);
    EXPECT_NEAR(world.center_of_mass(world.bodies()[1].id).y, 4.0, 1e-12);
    EXPECT_EQ(world.bodies()[0].category, default_category);
    EXPECT_EQ(world.bodies()[0].mask, default_mask);
    EXPECT_EQ(world.bodies()[1].category, 0x4u);
    EXPECT_EQ(world.bodies()[1].mask, 0x3u);
}

TEST_F(SceneLoading, DefaultsAreTheWorldAndBodyDefaults)
{
    // A scene holds a WorldDef and each body a BodyDef: what a file leaves out is their default.
    const Scene scene = decode_scene_json(
        R"({"format": "meko-scene", "version": 1, "bodies": [{"asset": "a.meko"}]})", "minimal.scene.json");
    const WorldDef world = default_world_def();
    EXPECT_EQ(scene.world.gravity, world.gravity);
    EXPECT_EQ(scene.world.integrator, world.integrator);
    EXPECT_EQ(scene.world.dt, world.dt);
    EXPECT_EQ(scene.world.substeps, world.substeps);
    EXPECT_EQ(scene.world.max_steps_per_update, world.max_steps_per_update);
    EXPECT_EQ(scene.world.contact.bodies, world.contact.bodies); // on unless the scene says off
    EXPECT_EQ(scene.world.contact.offset, world.contact.offset);
    ASSERT_EQ(scene.bodies.size(), 1u);
    const BodyDef body = default_body_def();
    EXPECT_EQ(scene.bodies[0].def.category, body.category);
    EXPECT_EQ(scene.bodies[0].def.mask, body.mask);
    EXPECT_EQ(scene.bodies[0].def.scale, body.scale);
    EXPECT_EQ(scene.bodies[0].def.stretch_limit, body.stretch_limit);
}

TEST_F(SceneLoading, MissingAssetNamesTheFile)
{
    Scene scene;
    SceneBody body;
    body.asset = "assets/nowhere.meko";
    scene.bodies = {body};
    scene.directory = dir;
    try {
        load_world(scene);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("nowhere.meko"), std::string::npos) << e.what();
    }
}

TEST_F(SceneLoading, LoadsTheDocumentedExampleScene)
{
    const Scene scene = read_scene(fs::path(MEKO_TEST_DATA_DIR) / "scenes" / "example.scene.json");
    World world = load_world(scene);
    ASSERT_EQ(world.bodies().size(), scene.bodies.size());
    for (std::uint32_t k = 0; k < scene.bodies.size(); ++k) {
        const Vec2 com = world.center_of_mass(world.bodies()[k].id);
        EXPECT_NEAR(com.x, scene.bodies[k].def.position.x, 1e-9);
        EXPECT_NEAR(com.y, scene.bodies[k].def.position.y, 1e-9);
    }
    for (int s = 0; s < 240; ++s) world.step();
    for (std::size_t p = 0; p < world.particle_count(); ++p) EXPECT_GT(world.positions_y()[p], 0.0);
}

// The test data's square (4 particles, 2 triangles) at (0, 3) and at (3, 3), with `members` added to
// the scene and `second_body` to the second body; no obstacles.
Scene two_squares(const std::string& members, const std::string& second_body = "")
{
    const std::string asset = R"({"asset": "../assets/square.meko", )";
    Scene scene = decode_scene_json(R"({"format": "meko-scene", "version": 1, "bodies": [)" + asset +
                                        R"("position": [0, 3]}, )" + asset + R"("position": [3, 3])" +
                                        second_body + "}]" + (members.empty() ? "" : ", ") + members + "}",
                                    "s.scene.json");
    scene.directory = fs::path(MEKO_TEST_DATA_DIR) / "scenes";
    return scene;
}

std::string load_error(const Scene& scene)
{
    try {
        load_world(scene);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST_F(SceneLoading, CreatesPinsAndAttachmentsAfterTheBodies)
{
    const Scene scene = read_scene(fs::path(MEKO_TEST_DATA_DIR) / "scenes" / "joints.scene.json");
    World world = load_world(scene);
    ASSERT_EQ(world.bodies().size(), 2u);
    EXPECT_EQ(world.pin_count(), 2u);
    EXPECT_EQ(world.attachment_count(), 2u);
    const Body& hanging = world.bodies()[0];
    EXPECT_EQ(hanging.tear_strain, 0.5);
    EXPECT_EQ(world.bodies()[1].plasticity.yield_strain, 0.05);
    EXPECT_EQ(world.bodies()[1].plasticity.creep, 2.0);
    EXPECT_EQ(world.bodies()[1].plasticity.limit, 0.3);
    // Both top corners are pinned where they were placed: after a second under gravity they are there.
    const Vec2 left = world.position(hanging.first_particle + 3);
    const Vec2 right = world.position(hanging.first_particle + 2);
    EXPECT_EQ(left, (Vec2{-0.5, 3.5}));
    for (int s = 0; s < 120; ++s) world.step();
    EXPECT_NEAR(world.position(hanging.first_particle + 3).x, left.x, 1e-9);
    EXPECT_NEAR(world.position(hanging.first_particle + 3).y, left.y, 1e-9);
    EXPECT_NEAR(world.position(hanging.first_particle + 2).x, right.x, 1e-9);
    EXPECT_NEAR(world.position(hanging.first_particle + 2).y, right.y, 1e-9);
    // The second square hangs from the first (and a rope), off the floor.
    EXPECT_GT(world.center_of_mass(world.bodies()[1].id).y, 0.9);
}

TEST_F(SceneLoading, AWorldPointAttachmentHoldsABodyUp)
{
    // The square hangs from a stiff spring to a world point above it; without it the square falls.
    const std::string rope =
        R"("attachments": [{"a": {"body": 0, "particle": 3}, "b": {"point": [-0.5, 3.5]}, "kind": "spring",)"
        R"( "rest_length": 0, "frequency": 8, "damping_ratio": 1}])";
    World held = load_world(two_squares(rope));
    World free = load_world(two_squares(""));
    EXPECT_EQ(held.attachment_count(), 1u);
    EXPECT_EQ(free.attachment_count(), 0u);
    for (int s = 0; s < 120; ++s) {
        held.step();
        free.step();
    }
    const std::uint32_t corner = held.bodies()[0].first_particle + 3;
    EXPECT_NEAR(held.position(corner).y, 3.5, 0.2);
    EXPECT_LT(free.position(corner).y, 0.0); // no floor in this scene: it fell
}

TEST_F(SceneLoading, ParticlesAndTrianglesOutOfRangeAreNamed)
{
    const std::string a_particle =
        R"("attachments": [{"a": {"body": 1, "particle": 40}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])";
    EXPECT_EQ(load_error(two_squares(a_particle)),
              "s.scene.json: attachments[0].a.particle: 40 is out of range (body 1 has 4 particles)");
    const std::string b_triangle =
        R"("attachments": [{"a": {"point": [0, 0]}, "b": {"body": 0, "triangle": 2,)"
        R"( "weights": [1, 0, 0]}, "kind": "rope", "stiffness": 1}])";
    EXPECT_EQ(load_error(two_squares(b_triangle)),
              "s.scene.json: attachments[0].b.triangle: 2 is out of range (body 0 has 2 triangles)");
    EXPECT_EQ(load_error(two_squares("", R"(, "pins": [{"particle": 1}, {"particle": 4}])")),
              "s.scene.json: bodies[1].pins[1].particle: 4 is out of range (body 1 has 4 particles)");
}

TEST_F(SceneLoading, WhatTheWorldRefusesIsNamedByTheSceneField)
{
    // A scene built in code skips the decoder's checks: the world's refusal names the attachment.
    Scene scene = two_squares("");
    SceneAttachment points;
    points.def.a = world_point({0.0, 0.0});
    points.def.b = world_point({1.0, 0.0});
    points.def.stiffness = 10.0;
    scene.attachments = {points};
    EXPECT_EQ(load_error(scene),
              "s.scene.json: attachments[0]: joins two world points: one end must be on a body");
    scene.attachments[0].bodies[0] = 2;
    EXPECT_EQ(load_error(scene),
              "s.scene.json: attachments[0].a.body: 2 is out of range (the scene has 2 bodies)");
    scene.attachments[0].bodies[0] = 1;
    scene.attachments[0].def.a = triangle_point({}, 0, {0.25, 0.25, 0.0});
    EXPECT_EQ(load_error(scene), "s.scene.json: attachments[0].a.weights: must sum to 1");
    // What only the world can tell from a file: a particle joined to itself.
    const std::string itself =
        R"("attachments": [{"a": {"body": 1, "particle": 2}, "b": {"body": 1, "particle": 2},)"
        R"( "kind": "spring", "stiffness": 1}])";
    EXPECT_EQ(load_error(two_squares(itself)), "s.scene.json: attachments[0]: joins a particle to itself");
}

// The angular momentum sum(m r x v) about the centre of mass, and the linear momentum, of a body.
struct Momenta {
    double angular = 0.0;
    Vec2 linear;
};

Momenta momenta(const World& world, BodyId id)
{
    const Body& body = world.body(id);
    const Vec2 centre = world.center_of_mass(id);
    Momenta m;
    for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count; ++p) {
        m.angular += world.masses()[p] * cross(world.position(p) - centre, world.velocity(p));
        m.linear += world.masses()[p] * world.velocity(p);
    }
    return m;
}

TEST_F(SceneLoading, ATorqueTurnsABodyWithoutPushingIt)
{
    // Weightless, alone: springs keep angular momentum, so it grows as torque * time, and the couple
    // adds no linear momentum.
    Scene scene = two_squares("");
    scene.bodies.resize(1);
    scene.world.gravity = {0.0, 0.0};
    scene.world.sleeping = false;
    scene.bodies[0].torque = 0.3;
    scene.bodies[0].def.pressure = 0.0; // springs alone: central forces
    scene.bodies[0].def.shape_stiffness = 0.0;
    World world = load_world(scene);
    const std::vector<BodyId> ids{world.bodies()[0].id};
    const Vec2 start = world.center_of_mass(ids[0]);
    for (int s = 0; s < 60; ++s) {
        apply_scene_torques(world, scene, ids);
        world.step();
    }
    const Momenta m = momenta(world, ids[0]);
    EXPECT_NEAR(m.angular, 0.3 * world.time(), 0.01 * 0.3 * world.time());
    EXPECT_NEAR(m.linear.x, 0.0, 1e-12);
    EXPECT_NEAR(m.linear.y, 0.0, 1e-12);
    EXPECT_NEAR(length(world.center_of_mass(ids[0]) - start), 0.0, 1e-12);
    // A destroyed body is skipped; a body without torque gets no force.
    world.destroy_body(ids[0]);
    EXPECT_NO_THROW(apply_scene_torques(world, scene, ids));
}

TEST_F(SceneLoading, EverySampleSceneLoads)
{
    int scenes = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(MEKO_SAMPLES_DIR) / "scenes")) {
        if (entry.path().string().find(".scene.json") == std::string::npos) continue;
        const Scene scene = read_scene(entry.path());
        const World world = load_world(scene);
        EXPECT_EQ(world.bodies().size(), scene.bodies.size()) << entry.path();
        ++scenes;
    }
    EXPECT_GE(scenes, 4);
    // The pile sample drops its bodies on each other: body contact on, every pair may touch.
    const Scene pile = read_scene(fs::path(MEKO_SAMPLES_DIR) / "scenes" / "pile.scene.json");
    EXPECT_TRUE(pile.world.contact.bodies);
    EXPECT_GE(pile.bodies.size(), 4u);
    for (const SceneBody& body : pile.bodies) EXPECT_EQ(body.def.category & body.def.mask, body.def.category);
}

} // namespace
} // namespace meko
