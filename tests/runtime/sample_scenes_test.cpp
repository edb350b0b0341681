// With the defaults (auto substeps), no sample scene and no sample asset blows up at 30, 60 or
// 120 Hz.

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

// Runs `seconds` of the scene at one fixed step per frame of 1/hz; "" when nothing blew up. A blow-up
// is a non-finite particle, a particle faster than 100 m/s (the fastest body in the samples falls
// at under 10 m/s) or a body wider than its rest perimeter. (A soft body may crumple on impact: the
// greedy circle of 200 hull particles has no inner particle; crumpling is not an explosion.)
std::string blow_up(Scene scene, double hz, double seconds)
{
    scene.world.dt = 1.0 / hz;
    World world = load_world(scene);
    const auto frames = static_cast<int>(std::lround(seconds * hz));
    for (int k = 0; k < frames; ++k) world.step();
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

INSTANTIATE_TEST_SUITE_P(SampleScenes, AtFrameRate, testing::Values(30.0, 60.0, 120.0),
                         [](const testing::TestParamInfo<double>& param) {
                             return std::to_string(static_cast<int>(param.param)) + "hz";
                         });

} // namespace
} // namespace meko
