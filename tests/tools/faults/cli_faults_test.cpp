// Faults against the real `meko` binary: SIGKILL at each point of one write of a batch bake and of a
// simulate run (the child kills itself where MEKO_KILL_AT says, so the point is the same on any
// machine at any load), one SIGKILL from outside at a random moment of each, a full disk
// (RLIMIT_FSIZE), a read-only output folder and an output path that is a folder. After each, every
// output name holds the old file or the whole new one (a killed process may leave its hidden
// temporary, never a partial output), and an error is one line naming the path with a non-zero exit.

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "meko/error.hpp"
#include "meko/faults/kill_point.hpp"

namespace meko::fault_test {
namespace {

const std::string samples = MEKO_SAMPLES_DIR;

Command bake_all(const fs::path& out, const std::vector<std::string>& environment)
{
    return {{MEKO_CLI, "bake", samples + "/hulls", "-a", "all", "-j", "1", "-o", out.string()}, environment};
}

// The outputs of a run are the visible files under its folder, by path relative to it, with their
// bytes; its hidden temporaries are listed apart.
struct Files {
    std::map<std::string, std::string> outputs;
    std::vector<fs::path> temporaries;
};

Files files_under(const fs::path& dir)
{
    Files files;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        if (is_temporary(entry.path())) {
            files.temporaries.push_back(entry.path());
        } else {
            files.outputs[fs::relative(entry.path(), dir).generic_string()] = read_text(entry.path());
        }
    }
    return files;
}

// The output a temporary (".<name>.<16 hex>.tmp") was to become, relative to `dir`.
std::string output_of(const fs::path& temporary, const fs::path& dir)
{
    const std::string name = temporary.filename().string();
    const std::string target = name.substr(1, name.size() - 1 - std::string(".0123456789abcdef.tmp").size());
    return fs::relative(temporary.parent_path() / target, dir).generic_string();
}

const std::string earlier = "an earlier file, not to be lost";

// Puts the earlier file at every output name of `reference` under `dir`.
void write_earlier_outputs(const Files& reference, const fs::path& dir)
{
    for (const auto& [name, bytes] : reference.outputs) {
        fs::create_directories((dir / name).parent_path());
        std::ofstream(dir / name, std::ios::binary) << earlier;
    }
}

// Every output name holds the earlier file or the whole new one (as the uninterrupted run wrote
// it); returns how many hold the new one.
int whole_outputs(const Files& left, const Files& reference)
{
    int replaced = 0;
    for (const auto& [name, bytes] : left.outputs) {
        const auto written = reference.outputs.find(name);
        EXPECT_NE(written, reference.outputs.end()) << name << " is not an output of the run";
        if (written == reference.outputs.end()) continue;
        EXPECT_TRUE(bytes == earlier || bytes == written->second)
            << name << " is neither the old file nor the new";
        replaced += bytes == written->second;
    }
    EXPECT_EQ(left.outputs.size(), reference.outputs.size()) << "an output was removed";
    return replaced;
}

// After a kill at `point` of the run's `write`-th write: the writes before it are in place, the
// others still hold the earlier file, and beside the interrupted one is what the point leaves.
void expect_left_by(const faults::KillPointInfo& point, int write, const fs::path& dir,
                    const Files& reference)
{
    const Files left = files_under(dir);
    EXPECT_EQ(whole_outputs(left, reference), write - 1 + point.replaced) << point.name;
    const bool temporary = point.temporary != faults::TemporaryLeft::none;
    ASSERT_EQ(left.temporaries.size(), temporary ? 1u : 0u) << point.name;
    if (!temporary) return;
    const std::string output = output_of(left.temporaries.front(), dir);
    ASSERT_TRUE(reference.outputs.contains(output)) << output;
    const std::string& whole = reference.outputs.at(output);
    const std::string bytes = read_text(left.temporaries.front());
    EXPECT_EQ(left.outputs.at(output), earlier) << point.name << ": " << output << " was replaced";
    if (point.temporary == faults::TemporaryLeft::whole) {
        EXPECT_EQ(bytes, whole) << point.name << ": the temporary of " << output << " is not whole";
        return;
    }
    EXPECT_GT(bytes.size(), 0u) << point.name;
    EXPECT_LT(bytes.size(), whole.size()) << point.name;
    EXPECT_EQ(bytes.size() % atomic_write_chunk, 0u) << point.name;
    EXPECT_TRUE(whole.starts_with(bytes))
        << point.name << ": the temporary of " << output << " is not its start";
}

std::string kill_at(const faults::KillPointInfo& point, int write)
{
    return std::string(faults::kill_point_variable) + "=" + std::string(point.name) + "@" +
           std::to_string(write);
}

// A random moment of a run that lasts `whole`.
std::chrono::milliseconds random_moment(std::chrono::milliseconds whole)
{
    std::mt19937 random{std::random_device{}()};
    return std::chrono::milliseconds(std::uniform_int_distribution<long long>(0, whole.count())(random));
}

// Runs `command` to its end; returns how long it took.
std::chrono::milliseconds timed_run(const Command& command, const fs::path& dir)
{
    const auto start = std::chrono::steady_clock::now();
    const ChildEnd end = run(command, dir);
    EXPECT_EQ(end.exit_code, 0) << end.err;
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
}

// A run of meko writing under a folder, with entries added to its environment.
using RunInto = Command (*)(const fs::path& out, const std::vector<std::string>& environment);

// Runs `command` uninterrupted into `dir`/full; returns what it wrote and how long it took.
std::pair<Files, std::chrono::milliseconds> reference_run(RunInto command, const fs::path& dir)
{
    const std::chrono::milliseconds whole = timed_run(command(dir / "full", {}), dir);
    return {files_under(dir / "full"), whole};
}

// Kills `command` at each point of its `write`-th write, over the earlier files, and checks what
// each kill leaves.
void kill_at_each_point(RunInto command, int write, const fs::path& dir, const Files& reference)
{
    for (const faults::KillPointInfo& point : faults::kill_points) {
        const fs::path out = dir / (std::string(point.name) + "@" + std::to_string(write));
        write_earlier_outputs(reference, out);
        const ChildEnd end = run(command(out, {kill_at(point, write)}), dir);
        ASSERT_EQ(end.signal, SIGKILL)
            << point.name << "@" << write << ": not killed (exit " << end.exit_code << "): " << end.err;
        expect_left_by(point, write, out, reference);
    }
}

// A smoke check of the real thing: one SIGKILL from outside at a random moment of `command`. Only
// "every output is whole" is asserted, not where the kill landed.
void kill_from_outside(RunInto command, const fs::path& dir)
{
    const auto [reference, whole] = reference_run(command, dir);
    write_earlier_outputs(reference, dir / "killed");
    (void)run_and_kill(command(dir / "killed", {}), dir, random_moment(whole));
    (void)whole_outputs(files_under(dir / "killed"), reference);
}

// The bake's third asset (samples/hulls/blob.hull.json with cdt-hull, 7.6 KB): two chunks long.
constexpr int killed_bake_write = 3;

TEST(CliFaults, BakeKilledAtEachPointOfAWriteLeavesOldOrNewAssets)
{
    const fs::path dir = scratch("kill_bake");
    const Files reference = reference_run(bake_all, dir).first;
    ASSERT_GT(reference.outputs.size(), 20u);
    kill_at_each_point(bake_all, killed_bake_write, dir, reference);
    fs::remove_all(dir);
}

TEST(CliFaults, BakeKilledFromOutsideLeavesOnlyWholeAssets)
{
    const fs::path dir = scratch("kill_bake_outside");
    kill_from_outside(bake_all, dir);
    fs::remove_all(dir);
}

Command simulate_pile(const fs::path& dir, const std::vector<std::string>& environment)
{
    return {{MEKO_CLI, "simulate", samples + "/scenes/pile.scene.json", "--seconds", "1", "--out",
             (dir / "state.json").string(), "--trace", (dir / "trace.jsonl").string(), "--frames",
             (dir / "frames").string(), "--frame-every", "12", "--size", "256x256"},
            environment};
}

// simulate writes its frames as it goes, then the state, then the trace.
TEST(CliFaults, SimulateKilledAtEachPointOfAFrameAndOfTheStateLeavesOldOrNewFiles)
{
    const fs::path dir = scratch("kill_simulate");
    const Files reference = reference_run(simulate_pile, dir).first;
    const int frames = static_cast<int>(reference.outputs.size()) - 2;
    ASSERT_GT(frames, 3);
    for (const int write : {3, frames + 1}) {
        kill_at_each_point(simulate_pile, write, dir, reference);
        if (::testing::Test::HasFatalFailure()) break;
    }
    fs::remove_all(dir);
}

TEST(CliFaults, SimulateKilledFromOutsideLeavesOnlyWholeFiles)
{
    const fs::path dir = scratch("kill_simulate_outside");
    kill_from_outside(simulate_pile, dir);
    fs::remove_all(dir);
}

TEST(CliFaults, KillPointThatIsNotOneIsRefused)
{
    const fs::path dir = scratch("bad_kill_point");
    for (const std::string value : {"mid-rename", "after-rename@0", "before-rename@", "after-rename@2x"}) {
        const ChildEnd end =
            run({{MEKO_CLI, "--help"}, {std::string(faults::kill_point_variable) + "=" + value}}, dir);
        EXPECT_EQ(end.exit_code, 2) << value;
        EXPECT_EQ(end.err, "meko: MEKO_KILL_AT: '" + value +
                               "': expected one of before-temporary, mid-temporary, before-rename, "
                               "after-rename, optionally followed by @N (the N-th write, from 1)\n");
    }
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

Command bake_blob(const fs::path& out, const std::string& meko = MEKO_CLI,
                  const std::string& hulls = samples + "/hulls")
{
    return {{meko, "bake", hulls + "/blob.hull.json", "-a", "refined", "-o", out.string()}};
}

Command simulate_drop(const fs::path& state, const std::string& meko = MEKO_CLI,
                      const std::string& scenes = samples + "/scenes")
{
    return {{meko, "simulate", scenes + "/drop.scene.json", "--steps", "10", "--out", state.string()}};
}

TEST(CliFaults, FullDiskDuringBakeKeepsTheEarlierAsset)
{
    const fs::path dir = scratch("full_disk_bake");
    const fs::path out = dir / "assets";
    fs::create_directories(out);
    fs::permissions(out, fs::perms::all);
    const fs::path asset = out / "blob.refined.meko";
    std::ofstream(asset, std::ios::binary) << earlier;
    const ChildEnd end = run(bake_blob(out), dir, file_size_limit(4096)); // the asset is ~30 KB
    expect_one_line_naming(end, asset);
    EXPECT_EQ(read_text(asset), earlier);
    EXPECT_EQ(files_under(out).temporaries.size(), 0u) << "the failed write's temporary was left behind";
    fs::remove_all(dir);
}

TEST(CliFaults, FullDiskDuringSimulateKeepsTheEarlierState)
{
    const fs::path dir = scratch("full_disk_simulate");
    const fs::path state = dir / "state.json";
    std::ofstream(state, std::ios::binary) << earlier;
    const ChildEnd end = run(simulate_drop(state), dir, file_size_limit(1024));
    expect_one_line_naming(end, state);
    EXPECT_EQ(read_text(state), earlier);
    EXPECT_EQ(files_under(dir).temporaries.size(), 0u);
    fs::remove_all(dir);
}

// Copies `file` into `folder`, readable (and executable, when it is) by anyone.
fs::path copy_for_anyone(const fs::path& file, const fs::path& folder)
{
    fs::create_directories(folder);
    fs::permissions(folder, fs::perms::all);
    const fs::path copy = folder / file.filename();
    fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
    const fs::perms exec = fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec;
    const bool executable = (fs::status(file).permissions() & fs::perms::owner_exec) != fs::perms::none;
    fs::permissions(copy, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read |
                              (executable ? exec : fs::perms::none));
    return copy;
}

TEST(CliFaults, ReadOnlyOutputFolder)
{
    const fs::path dir = scratch("read_only");
    // The child runs as an unprivileged user (root ignores permissions). The checkout may be under a
    // folder closed to that user, so meko and its inputs are copied into the scratch folder first.
    const std::string meko = copy_for_anyone(MEKO_CLI, dir / "bin").string();
    (void)copy_for_anyone(samples + "/hulls/blob.hull.json", dir / "hulls");
    (void)copy_for_anyone(samples + "/scenes/drop.scene.json", dir / "scenes");
    (void)copy_for_anyone(samples + "/assets/square.greedy.meko", dir / "assets");
    const ChildEnd help = run({{meko, "--help"}}, dir, unprivileged());
    ASSERT_EQ(help.exit_code, 0) << "the unprivileged user cannot run " << meko << ": " << help.err;
    const fs::path out = dir / "out";
    fs::create_directories(out);
    const fs::path asset = out / "blob.refined.meko";
    std::ofstream(asset, std::ios::binary) << earlier;
    fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                             fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    const ChildEnd end = run(bake_blob(out, meko, (dir / "hulls").string()), dir, unprivileged());
    expect_one_line_naming(end, asset);
    EXPECT_EQ(read_text(asset), earlier);
    const ChildEnd sim =
        run(simulate_drop(out / "state.json", meko, (dir / "scenes").string()), dir, unprivileged());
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
    EXPECT_EQ(files_under(out).temporaries.size(), 0u);
    fs::create_directories(dir / "state.json" / "inside");
    const ChildEnd sim = run(simulate_drop(dir / "state.json"), dir);
    expect_one_line_naming(sim, dir / "state.json");
    EXPECT_TRUE(fs::is_directory(dir / "state.json" / "inside"));
    fs::remove_all(dir);
}

} // namespace
} // namespace meko::fault_test
