#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "bake_cli.hpp"

namespace meko::cli::test {
namespace {

namespace fs = std::filesystem;

const char* square_hull =
    R"({"format": "meko-hull", "version": 1, "name": "sq", "hull": [[0,0],[1,0],[1,1],[0,1]]})";

// PNG signature and the IHDR width and height, read without a decoder.
void expect_png(const fs::path& path, unsigned width, unsigned height)
{
    const std::string bytes = slurp(path);
    ASSERT_GT(bytes.size(), 24u) << path;
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
    const auto u32 = [&bytes](std::size_t at) {
        unsigned v = 0;
        for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
        return v;
    };
    EXPECT_EQ(u32(16), width) << path;
    EXPECT_EQ(u32(20), height) << path;
}

TEST(BakePreview, WritesAPictureBesideEachAsset)
{
    const fs::path dir = scratch_dir("bake_preview");
    write_text(dir / "sq.hull.json", square_hull);
    const CliRun run = run_meko("bake '" + (dir / "sq.hull.json").string() +
                                    "' -a greedy -a cdt --preview -o '" + (dir / "out").string() + "'",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    for (const char* algorithm : {"greedy", "cdt"}) {
        EXPECT_TRUE(fs::exists(dir / "out" / (std::string("sq.") + algorithm + ".meko")));
        expect_png(dir / "out" / (std::string("sq.") + algorithm + ".png"), 512, 512); // a square: 512 x 512
    }
}

TEST(BakePreview, NoPictureWithoutTheFlag)
{
    const fs::path dir = scratch_dir("bake_no_preview");
    write_text(dir / "sq.hull.json", square_hull);
    const CliRun run =
        run_meko("bake '" + (dir / "sq.hull.json").string() + "' -o '" + (dir / "out").string() + "'", dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "sq.greedy.png"));
}

TEST(SimulateFrames, WritesNumberedFramesAndTheDrawnOutline)
{
    const fs::path dir = scratch_dir("simulate_frames");
    const fs::path scene = fs::path(MEKO_SAMPLES_DIR) / "scenes" / "terrain.scene.json";
    const CliRun run =
        run_meko("simulate '" + scene.string() + "' --steps 6 --out '" + (dir / "state.json").string() +
                     "' --frames '" + (dir / "frames").string() + "' --frame-every 3 --size 64x40",
                 dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    for (const char* name : {"frame_000000.png", "frame_000003.png", "frame_000006.png"})
        expect_png(dir / "frames" / name, 64, 40);
    EXPECT_FALSE(fs::exists(dir / "frames" / "frame_000001.png"));
    const auto state = nlohmann::json::parse(slurp(dir / "state.json"));
    for (const auto& body : state["bodies"]) {
        ASSERT_TRUE(body.contains("outline"));
        const auto& outline = body["outline"];
        ASSERT_GE(outline.size(), 3u);
        double twice_area = 0.0;
        for (std::size_t k = 0; k < outline.size(); ++k) {
            const auto& a = outline[k];
            const auto& b = outline[(k + 1) % outline.size()];
            twice_area += a[0].get<double>() * b[1].get<double>() - b[0].get<double>() * a[1].get<double>();
        }
        EXPECT_GT(twice_area, 0.0); // a counter-clockwise loop
    }
}

TEST(SimulateFrames, RejectsABadSizeWithoutWritingState)
{
    const fs::path dir = scratch_dir("simulate_bad_size");
    const fs::path scene = fs::path(MEKO_SAMPLES_DIR) / "scenes" / "drop.scene.json";
    const CliRun run =
        run_meko("simulate '" + scene.string() + "' --steps 2 --out '" + (dir / "state.json").string() +
                     "' --frames '" + (dir / "frames").string() + "' --size 10xbig",
                 dir);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_NE(run.err.find("--size"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir / "state.json"));
}

} // namespace
} // namespace meko::cli::test
