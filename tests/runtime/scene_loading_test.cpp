#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "meko/asset_io.hpp"
#include "meko/error.hpp"
#include "meko/scene.hpp"
#include "meko/scene_loader.hpp"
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
    scene.gravity = {0.0, -3.0};
    scene.integrator = Integrator::rk4;
    scene.dt = 0.01;
    scene.substeps = 3;
    scene.contact = {0.4, 0.2, false, true};
    scene.obstacles = {{{-5.0, 0.0}, {5.0, 0.0}}, {{-5.0, 5.0}, {-5.0, 0.0}, {-6.0, -1.0}}};
    SceneBody a;
    a.asset = "assets/square.meko";
    a.position = {1.0, 2.0};
    a.velocity = {0.5, -0.25};
    a.rotation = std::acos(-1.0); // half a turn
    a.scale = 0.5;
    a.stiffness_scale = 2.0;
    a.damping_scale = 3.0;
    a.shape_keeping = ShapeKeeping::area;
    SceneBody b = a;
    b.position = {-1.0, 4.0};
    b.stretch_limit = false;
    b.category = 0x4u;
    b.mask = 0x3u;
    scene.bodies = {a, b};
    write_file_atomically(dir / "drop.scene.json", encode_scene_json(scene));

    const Scene loaded = read_scene(dir / "drop.scene.json");
    const World world = load_world(loaded);
    EXPECT_EQ(world.def().integrator, Integrator::rk4);
    EXPECT_EQ(world.def().substeps, 3);
    EXPECT_DOUBLE_EQ(world.def().gravity.y, -3.0);
    EXPECT_DOUBLE_EQ(world.def().contact.settings.restitution, 0.4);
    EXPECT_FALSE(world.def().contact.settings.bodies);
    EXPECT_TRUE(world.def().contact.settings.self);
    EXPECT_EQ(world.obstacles().size(), 3u);
    ASSERT_EQ(world.bodies().size(), 2u);
    const Vec2 com = world.center_of_mass(BodyId{0});
    EXPECT_NEAR(com.x, 1.0, 1e-12);
    EXPECT_NEAR(com.y, 2.0, 1e-12);
    // Half a turn maps the first grid particle (rest offset (-1, -1), scaled to (-0.5, -0.5)) to (+0.5,
    // +0.5).
    EXPECT_NEAR(world.position(0).x, 1.5, 1e-12);
    EXPECT_NEAR(world.position(0).y, 2.5, 1e-12);
    EXPECT_DOUBLE_EQ(world.velocity(4).x, 0.5);
    EXPECT_NEAR(world.hull_area(BodyId{0}), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(world.spring_stiffness()[0], 200.0);
    EXPECT_DOUBLE_EQ(world.spring_damping()[0], 3.0);
    EXPECT_DOUBLE_EQ(world.spring_rest_lengths()[0], 0.5);
    EXPECT_EQ(world.body(BodyId{0}).shape_keeping, ShapeKeeping::area);
    EXPECT_TRUE(world.body(BodyId{0}).stretch_limit);
    EXPECT_FALSE(world.body(BodyId{1}).stretch_limit);
    EXPECT_NEAR(world.center_of_mass(BodyId{1}).y, 4.0, 1e-12);
    EXPECT_EQ(world.body(BodyId{0}).category, default_category);
    EXPECT_EQ(world.body(BodyId{0}).mask, default_mask);
    EXPECT_EQ(world.body(BodyId{1}).category, 0x4u);
    EXPECT_EQ(world.body(BodyId{1}).mask, 0x3u);
}

TEST_F(SceneLoading, BodyDefsCarryTheCollisionFilter)
{
    SceneBody body;
    body.category = 0x80000000u;
    body.mask = 0x7fffffffu;
    const BodyDef def = body_def_from_scene(body);
    EXPECT_EQ(def.category, 0x80000000u);
    EXPECT_EQ(def.mask, 0x7fffffffu);
    EXPECT_EQ(body_def_from_scene(SceneBody{}).category, default_body_def().category);
    EXPECT_EQ(body_def_from_scene(SceneBody{}).mask, default_body_def().mask);
    Scene scene;
    EXPECT_TRUE(world_def_from_scene(scene).contact.settings.bodies); // on unless the scene says off
    scene.contact.bodies = false;
    EXPECT_FALSE(world_def_from_scene(scene).contact.settings.bodies);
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
        const Vec2 com = world.center_of_mass(BodyId{k});
        EXPECT_NEAR(com.x, scene.bodies[k].position.x, 1e-9);
        EXPECT_NEAR(com.y, scene.bodies[k].position.y, 1e-9);
    }
    for (int s = 0; s < 240; ++s) world.step();
    for (std::size_t p = 0; p < world.particle_count(); ++p) EXPECT_GT(world.positions_y()[p], 0.0);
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
    EXPECT_TRUE(pile.contact.bodies);
    EXPECT_GE(pile.bodies.size(), 4u);
    for (const SceneBody& body : pile.bodies) EXPECT_EQ(body.category & body.mask, body.category);
}

} // namespace
} // namespace meko
