// Faults against the real `meko` binary: SIGKILL in the middle of a batch bake and of a simulate
// run, a full disk (RLIMIT_FSIZE), a read-only output folder and an output path that is a folder.
// After each, only whole, valid files may exist under the output names (a killed process may
// leave its hidden temporaries, never a partial output), an existing output stays intact, and an
// error is one line naming the path with a non-zero exit.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/raster/png.hpp"

namespace meko::fault_test {
namespace {

using namespace std::chrono_literals;

const std::string samples = MEKO_SAMPLES_DIR;

// What a folder holds after a run: outputs that are whole and valid, and leftovers.
struct Outputs {
    int valid = 0;
    int invalid = 0;     // an output name with a partial or corrupt file: never allowed
    int temporaries = 0; // hidden temporaries a killed writer left
    std::vector<std::string> bad;
};

// Every visible file must decode with `valid_file`, which throws on a partial or corrupt one.
template <class Check>
Outputs inspect(const fs::path& dir, Check valid_file)
{
    Outputs outputs;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        if (is_temporary(entry.path())) {
            ++outputs.temporaries;
            continue;
        }
        try {
            valid_file(entry.path());
            ++outputs.valid;
        } catch (const std::exception& e) {
            ++outputs.invalid;
            outputs.bad.push_back(e.what());
        }
    }
    return outputs;
}

void valid_asset(const fs::path& path)
{
    (void)read_asset(path);
}

void valid_json(const fs::path& path)
{
    if (path.extension() == ".jsonl") {
        std::istringstream lines(read_text(path));
        for (std::string line; std::getline(lines, line);)
            if (nlohmann::json::parse(line).is_discarded()) throw std::runtime_error("empty trace line");
        return;
    }
    if (nlohmann::json::parse(read_text(path)).is_discarded()) throw std::runtime_error("empty state");
}

void valid_png(const fs::path& path)
{
    (void)raster::read_png(path);
}

std::vector<std::string> bake_all(const fs::path& out)
{
    return {MEKO_CLI, "bake", samples + "/hulls", "-a", "all", "-j", "1", "-o", out.string()};
}

TEST(CliFaults, KilledBatchBakeLeavesOnlyWholeAssets)
{
    const fs::path dir = scratch("kill_bake");
    // The whole bake's length, to spread the kills over it.
    const auto start = std::chrono::steady_clock::now();
    const ChildEnd full = run(bake_all(dir / "full"), dir);
    const auto whole =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
    ASSERT_EQ(full.exit_code, 0) << full.err;
    const int all_outputs = inspect(dir / "full", valid_asset).valid;
    ASSERT_GT(all_outputs, 20);
    int killed_midway = 0;
    for (int k = 1; k <= 8; ++k) {
        const fs::path out = dir / ("killed" + std::to_string(k));
        fs::create_directories(out);
        // An asset from an earlier bake at one of the output names: whole before, whole after.
        fs::copy_file(dir / "full" / "square.greedy.meko", out / "square.greedy.meko");
        const ChildEnd end = run_and_kill(bake_all(out), dir, whole * k / 9);
        const Outputs found = inspect(out, valid_asset);
        EXPECT_EQ(found.invalid, 0) << "kill " << k << ": " << (found.bad.empty() ? "" : found.bad[0]);
        killed_midway += end.signal == SIGKILL && found.valid > 1 && found.valid < all_outputs;
    }
    EXPECT_GE(killed_midway, 4) << "the kills were meant to land in the middle of the bake (" << whole.count()
                                << " ms)";
    fs::remove_all(dir);
}

std::vector<std::string> simulate_pile(const fs::path& dir, const std::string& seconds = "3")
{
    return {MEKO_CLI,
            "simulate",
            samples + "/scenes/pile.scene.json",
            "--seconds",
            seconds,
            "--out",
            (dir / "state.json").string(),
            "--trace",
            (dir / "trace.jsonl").string(),
            "--frames",
            (dir / "frames").string(),
            "--frame-every",
            "12",
            "--size",
            "96x96"};
}

TEST(CliFaults, KilledSimulateLeavesOnlyWholeStateTraceAndFrames)
{
    const fs::path dir = scratch("kill_simulate");
    const auto start = std::chrono::steady_clock::now();
    const ChildEnd full = run(simulate_pile(dir), dir);
    const auto whole =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
    ASSERT_EQ(full.exit_code, 0) << full.err;
    const std::string earlier_state = read_text(dir / "state.json");
    int killed_midway = 0;
    for (int k = 1; k <= 6; ++k) {
        const fs::path out = dir / ("killed" + std::to_string(k));
        fs::create_directories(out / "frames");
        std::ofstream(out / "state.json", std::ios::binary) << earlier_state;
        // Killed once 4k frames are written (the full run writes 31): mid-run on any machine.
        const auto frames_written = [&out, k] {
            std::size_t pngs = 0;
            std::error_code error;
            for (const auto& entry : fs::directory_iterator(out / "frames", error))
                pngs += entry.path().extension() == ".png";
            return pngs >= static_cast<std::size_t>(4 * k);
        };
        const ChildEnd end = run_and_kill_when(simulate_pile(out), dir, frames_written);
        const Outputs state = inspect(out, valid_json);
        const Outputs frames = inspect(out / "frames", valid_png);
        EXPECT_EQ(state.invalid, 0) << "kill " << k << ": " << (state.bad.empty() ? "" : state.bad[0]);
        EXPECT_EQ(frames.invalid, 0) << "kill " << k << ": " << (frames.bad.empty() ? "" : frames.bad[0]);
        // Killed before the end: the state from the earlier run is still there, untouched.
        if (end.signal == SIGKILL) {
            EXPECT_EQ(read_text(out / "state.json"), earlier_state) << "kill " << k;
        }
        killed_midway += end.signal == SIGKILL && frames.valid > 0;
    }
    EXPECT_GE(killed_midway, 3) << "the kills were meant to land while frames were written (" << whole.count()
                                << " ms)";
    fs::remove_all(dir);
}

// The error: one line, naming `path`, with a non-zero exit.
void expect_one_line_naming(const ChildEnd& end, const fs::path& path)
{
    EXPECT_NE(end.exit_code, 0) << end.err;
    EXPECT_EQ(end.signal, 0) << "killed by signal " << end.signal;
    EXPECT_EQ(line_count(end.err), 1u) << end.err;
    EXPECT_NE(end.err.find(path.string()), std::string::npos) << end.err;
}

std::vector<std::string> bake_blob(const fs::path& out)
{
    return {MEKO_CLI, "bake", samples + "/hulls/blob.hull.json", "-a", "refined", "-o", out.string()};
}

TEST(CliFaults, FullDiskDuringBakeKeepsTheEarlierAsset)
{
    const fs::path dir = scratch("full_disk_bake");
    const fs::path out = dir / "assets";
    fs::create_directories(out);
    fs::permissions(out, fs::perms::all);
    const fs::path asset = out / "blob.refined.meko";
    const std::string earlier = "an earlier file, not to be lost";
    std::ofstream(asset, std::ios::binary) << earlier;
    const ChildEnd end = run(bake_blob(out), dir, file_size_limit(4096)); // the asset is ~30 KB
    expect_one_line_naming(end, asset);
    EXPECT_EQ(read_text(asset), earlier);
    EXPECT_EQ(inspect(out, valid_asset).temporaries, 0) << "the failed write's temporary was left behind";
    fs::remove_all(dir);
}

TEST(CliFaults, FullDiskDuringSimulateKeepsTheEarlierState)
{
    const fs::path dir = scratch("full_disk_simulate");
    const fs::path state = dir / "state.json";
    const std::string earlier = "{\"earlier\": true}\n";
    std::ofstream(state, std::ios::binary) << earlier;
    const ChildEnd end = run(
        {MEKO_CLI, "simulate", samples + "/scenes/drop.scene.json", "--steps", "10", "--out", state.string()},
        dir, file_size_limit(1024));
    expect_one_line_naming(end, state);
    EXPECT_EQ(read_text(state), earlier);
    EXPECT_EQ(inspect(dir, valid_json).temporaries, 0);
    fs::remove_all(dir);
}

TEST(CliFaults, ReadOnlyOutputFolder)
{
    const fs::path dir = scratch("read_only");
    const fs::path out = dir / "assets";
    fs::create_directories(out);
    const fs::path asset = out / "blob.refined.meko";
    const std::string earlier = "an earlier file, not to be lost";
    std::ofstream(asset, std::ios::binary) << earlier;
    // The child runs as an unprivileged user (root ignores permissions); in a checkout under a folder
    // closed to others it cannot even start meko, and there is nothing to test.
    if (run({MEKO_CLI, "--help"}, dir, unprivileged()).exit_code != 0)
        GTEST_SKIP() << "the unprivileged user cannot run " << MEKO_CLI
                     << " (a folder on its path is closed)";
    fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                             fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    const ChildEnd end = run(bake_blob(out), dir, unprivileged());
    expect_one_line_naming(end, asset);
    EXPECT_EQ(read_text(asset), earlier);
    const ChildEnd sim = run({MEKO_CLI, "simulate", samples + "/scenes/drop.scene.json", "--steps", "10",
                              "--out", (out / "state.json").string()},
                             dir, unprivileged());
    expect_one_line_naming(sim, out / "state.json");
    EXPECT_FALSE(fs::exists(out / "state.json"));
    fs::permissions(out, fs::perms::all);
    fs::remove_all(dir);
}

TEST(CliFaults, OutputPathThatIsAFolder)
{
    const fs::path dir = scratch("path_is_folder");
    const fs::path out = dir / "assets";
    fs::create_directories(out / "blob.refined.meko" / "inside");
    const ChildEnd end = run(bake_blob(out), dir);
    expect_one_line_naming(end, out / "blob.refined.meko");
    EXPECT_TRUE(fs::is_directory(out / "blob.refined.meko" / "inside")) << "the folder must stay as it was";
    EXPECT_EQ(inspect(out, valid_asset).temporaries, 0);
    fs::create_directories(dir / "state.json" / "inside");
    const ChildEnd sim = run({MEKO_CLI, "simulate", samples + "/scenes/drop.scene.json", "--steps", "10",
                              "--out", (dir / "state.json").string()},
                             dir);
    expect_one_line_naming(sim, dir / "state.json");
    EXPECT_TRUE(fs::is_directory(dir / "state.json" / "inside"));
    fs::remove_all(dir);
}

} // namespace
} // namespace meko::fault_test
