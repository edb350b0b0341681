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
