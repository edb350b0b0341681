// With the defaults (auto substeps), no sample scene and no sample asset blows up at 30, 60 or
// 120 Hz; the samples that hold, join and tear bodies do what they show.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "meko/asset.hpp"
#include "meko/scene.hpp"
#include "meko/world.hpp"

namespace meko {
namespace {

std::vector<std::filesystem::path> sample_files(const char* folder, const char* suffix)
{
    std::vector<std::filesystem::path> paths;
    for (const auto& e : std::filesystem::directory_iterator(std::string(MEKO_SAMPLES_DIR) + "/" + folder))
        if (e.path().string().ends_with(suffix)) paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    return paths;
}

// The ids of a freshly loaded scene's bodies, in scene order.
std::vector<BodyId> body_ids(const World& world)
{
    std::vector<BodyId> ids;
    for (const Body& body : world.bodies()) ids.push_back(body.id);
    return ids;
}

// Runs `seconds` of the scene at one fixed step per frame of 1/hz, its torques applied before each
// step (as meko simulate and the viewer apply them); "" when nothing blew up. A blow-up
// is a non-finite particle, a particle faster than 100 m/s (the fastest body in the samples falls
// at under 10 m/s) or a body wider than its rest perimeter. (A soft body may crumple on impact: the
// greedy circle of 200 hull particles has no inner particle; crumpling is not an explosion.)
std::string blow_up(Scene scene, double hz, double seconds)
{
    scene.world.dt = 1.0 / hz;
    World world = load_world(scene);
    const std::vector<BodyId> ids = body_ids(world);
    const auto frames = static_cast<int>(std::lround(seconds * hz));
    for (int k = 0; k < frames; ++k) {
        apply_scene_torques(world, scene, ids);
        world.step();
    }
    for (std::size_t p = 0; p < world.particle_count(); ++p) {
        const Vec2 x = world.position(static_cast<std::uint32_t>(p));
        const Vec2 v = world.velocity(static_cast<std::uint32_t>(p));
        if (!std::isfinite(x.x) || !std::isfinite(x.y) || !(length(v) < 100.0))
            return "particle " + std::to_string(p) + " at speed " + std::to_string(length(v));
    }
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
        const Box box = world.bounding_box(world.bodies()[b].id);
        const double width = length(box.max - box.min);
        if (!(width < world.bodies()[b].rest_perimeter))
            return "body " + std::to_string(b) + " is " + std::to_string(width) + " m across";
    }
    return "";
}

class AtFrameRate : public testing::TestWithParam<double> {};

TEST_P(AtFrameRate, NoSampleSceneBlowsUp)
{
    for (const auto& path : sample_files("scenes", ".scene.json")) {
        const Scene scene = read_scene(path);
        ASSERT_EQ(scene.world.substeps, auto_substeps) << path << ": sample scenes use the default";
        EXPECT_EQ(blow_up(scene, GetParam(), 2.0), "") << path.filename();
    }
}

// Each sample asset alone, dropped on the drop scene's floor.
TEST_P(AtFrameRate, NoSampleAssetBlowsUpWhenDropped)
{
    Scene scene = read_scene(std::string(MEKO_SAMPLES_DIR) + "/scenes/drop.scene.json");
    for (const auto& path : sample_files("assets", ".meko")) {
        scene.bodies.resize(1);
        scene.bodies[0].asset = std::filesystem::absolute(path);
        EXPECT_EQ(blow_up(scene, GetParam(), 2.0), "") << path.filename();
    }
}

// A sample scene run at its own step for `seconds`, with what broke and tore along the way.
struct SampleRun {
    Scene scene;
    World world;
    std::vector<BodyId> ids;
    std::size_t broken = 0;
    std::size_t torn = 0;

    explicit SampleRun(const char* name)
        : scene(read_scene(std::string(MEKO_SAMPLES_DIR) + "/scenes/" + name)), world(load_world(scene)),
          ids(body_ids(world))
    {
    }
    void run(double seconds, bool driven = true)
    {
        const auto frames = static_cast<int>(std::lround(seconds / scene.world.dt));
        for (int k = 0; k < frames; ++k) {
            if (driven) apply_scene_torques(world, scene, ids);
            world.step();
            broken += world.broken_attachments().size();
            torn += world.torn_springs().size();
        }
    }
    Vec2 centre(std::size_t scene_body) const { return world.center_of_mass(ids[scene_body]); }
};

TEST(JointSamples, TheJellyHangsFromItsTwoPins)
{
    SampleRun hanging("hanging.scene.json");
    ASSERT_EQ(hanging.world.pin_count(), 2u);
    const Body& jelly = hanging.world.body(hanging.ids[0]);
    std::vector<Vec2> pinned;
    for (const ScenePin& pin : hanging.scene.bodies[0].pins)
        pinned.push_back(hanging.world.position(jelly.first_particle + pin.particle));
    hanging.run(3.0);
    for (std::size_t k = 0; k < pinned.size(); ++k) {
        const Vec2 now =
            hanging.world.position(jelly.first_particle + hanging.scene.bodies[0].pins[k].particle);
        EXPECT_NEAR(length(now - pinned[k]), 0.0, 1e-9) << "pin " << k;
    }
    // It hangs below its pins, far above the floor it would fall to.
    EXPECT_LT(hanging.centre(0).y, std::min(pinned[0].y, pinned[1].y));
    EXPECT_GT(hanging.centre(0).y, 1.5);
}

TEST(JointSamples, TheBridgeCarriesTheDroppedBody)
{
    SampleRun bridge("bridge.scene.json");
    EXPECT_EQ(bridge.world.attachment_count(), 12u);
    EXPECT_EQ(bridge.world.pin_count(), 2u);
    bridge.run(4.0);
    EXPECT_EQ(bridge.broken, 0u);
    EXPECT_EQ(bridge.world.attachment_count(), 12u);
    // The valley floor is at y = -1: the planks hang well above it, and so does the body on them
    // (resting on the floor its centre would be about 0.45 m above it).
    const std::size_t dropped = bridge.ids.size() - 1;
    for (std::size_t plank = 0; plank < dropped; ++plank) EXPECT_GT(bridge.centre(plank).y, 0.0) << plank;
    EXPECT_GT(bridge.centre(dropped).y, 0.3);
    EXPECT_GT(bridge.centre(dropped).x, -3.0);
    EXPECT_LT(bridge.centre(dropped).x, 3.0);
}

TEST(JointSamples, TheCarDrivesOnItsWheels)
{
    SampleRun driven("car.scene.json");
    SampleRun coasting("car.scene.json");
    ASSERT_EQ(driven.world.attachment_count(), 4u);
    const double start = driven.centre(0).x;
    driven.run(3.0);
    coasting.run(3.0, false);
    // Driven, it crosses the terrain's bump and climbs the far slope; coasting it only rolls down
    // into the first dip.
    EXPECT_GT(driven.centre(0).x - start, 6.0);
    EXPECT_GT(driven.centre(0).x, coasting.centre(0).x + 3.0);
    // Its wheels stay on: each within a wheel's reach of the chassis.
    EXPECT_EQ(driven.broken, 0u);
    for (const std::size_t wheel : {1u, 2u}) EXPECT_LT(length(driven.centre(wheel) - driven.centre(0)), 1.2);
}

TEST(JointSamples, TheBlobTearsAndARopeSnaps)
{
    SampleRun tear("tear.scene.json");
    ASSERT_EQ(tear.world.attachment_count(), 2u);
    const std::size_t springs = tear.world.spring_count();
    tear.run(3.0);
    EXPECT_EQ(tear.broken, 1u);
    EXPECT_EQ(tear.world.attachment_count(), 1u);
    EXPECT_GT(tear.torn, 5u);
    EXPECT_EQ(tear.world.spring_count(), springs - tear.torn);
}

INSTANTIATE_TEST_SUITE_P(SampleScenes, AtFrameRate, testing::Values(30.0, 60.0, 120.0),
                         [](const testing::TestParamInfo<double>& param) {
                             return std::to_string(static_cast<int>(param.param)) + "hz";
                         });

} // namespace
} // namespace meko
