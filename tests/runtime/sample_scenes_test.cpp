// With the defaults (auto substeps), no sample scene and no sample asset blows up at 30, 60 or
// 120 Hz: every particle stays finite and every hull keeps its area within a factor of two.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "meko/asset_io.hpp"
#include "meko/scene.hpp"
#include "meko/scene_loader.hpp"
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

// Runs `seconds` of the scene at one fixed step per frame of 1/hz; "" when nothing blew up.
std::string blow_up(Scene scene, double hz, double seconds)
{
    scene.dt = 1.0 / hz;
    World world = load_world(scene);
    const auto frames = static_cast<int>(std::lround(seconds * hz));
    for (int k = 0; k < frames; ++k) world.step();
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
        const double ratio = world.hull_area(BodyId{b}) / world.body(BodyId{b}).rest_area;
        if (!(ratio > 0.5 && ratio < 2.0))
            return "body " + std::to_string(b) + " area ratio " + std::to_string(ratio);
    }
    for (std::size_t p = 0; p < world.particle_count(); ++p)
        if (!std::isfinite(world.positions_x()[p]) || !std::isfinite(world.positions_y()[p]))
            return "particle " + std::to_string(p) + " is not finite";
    return "";
}

class AtFrameRate : public testing::TestWithParam<double> {};

TEST_P(AtFrameRate, NoSampleSceneBlowsUp)
{
    for (const auto& path : sample_files("scenes", ".scene.json")) {
        const Scene scene = read_scene(path);
        ASSERT_EQ(scene.substeps, auto_substeps) << path << ": sample scenes use the default";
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
                         [](const testing::TestParamInfo<double>& info) {
                             return std::to_string(static_cast<int>(info.param)) + "hz";
                         });

} // namespace
} // namespace meko
