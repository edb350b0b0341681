#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "bake_cli.hpp"
#include "meko/asset.hpp"
#include "meko/world.hpp"

namespace meko::cli::test {
namespace {

namespace fs = std::filesystem;

const char* good_hull =
    R"({"format": "meko-hull", "version": 1, "name": "good", "hull": [[0,0],[1,0],[1,1],[0,1]]})";
const char* crossing_hull =
    R"({"format": "meko-hull", "version": 1, "name": "good", "hull": [[0,0],[2,0],[0,1],[1,1.5]]})";

TEST(BakeCli, BakesEverySampleWithEveryAlgorithm)
{
    const fs::path dir = scratch_dir("bake_all");
    const CliRun run = run_meko("bake '" + samples_hulls() + "' -a all -j 2 -o '" + (dir / "out").string() +
                                    "' --report '" + (dir / "report.json").string() + "'",
                                dir);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
    const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
    std::size_t hulls = 0;
    for (const auto& entry : fs::directory_iterator(samples_hulls()))
        hulls += entry.path().string().ends_with(".hull.json");
    ASSERT_EQ(report["results"].size(), hulls * 5);
    for (const auto& r : report["results"]) {
        SCOPED_TRACE(r.dump());
        EXPECT_TRUE(r["ok"].get<bool>());
        const fs::path output = r["output"][0].get<std::string>();
        // Every output loads back and carries the metrics the report shows.
        const Asset asset = read_asset(output);
        EXPECT_EQ(asset.generator, r["algorithm"].get<std::string>());
        EXPECT_EQ(output.filename().string(), asset.name + "." + asset.generator + ".meko");
        EXPECT_EQ(asset.positions.size(), r["particles"].get<std::size_t>());
        EXPECT_EQ(asset.metrics.floppy_modes, r["metrics"]["floppy_modes"].get<int>());
    }
}

// Greedy's fan of slivers on the 200-gon would need a stiffness so high for the preset's sag that
// its stable step would be a few microseconds: the preset stops at the stiffness its mesh can carry
// within meshgen::preset_substep_budget substeps, and the bake says how much it sags instead and
// names the way out. Its refined mesh carries the preset.
TEST(BakeCli, WarnsWhenAMeshCannotCarryItsPreset)
{
    const fs::path dir = scratch_dir("bake_substeps");
    const CliRun run = run_meko("bake '" + samples_hulls() +
                                    "/circle200.hull.json' --preset rubber -a greedy -a refined -o '" +
                                    (dir / "out").string() + "'",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.err.find("circle200.hull.json (greedy): warning: "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("the preset's 2%: the mesh cannot carry that stiffness within 256 substeps"),
              std::string::npos)
        << run.err;
    EXPECT_NE(run.err.find("try -a refined"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("(refined): warning"), std::string::npos) << run.err;
    const Asset greedy = read_asset(dir / "out" / "circle200.greedy.meko");
    // Within the world's substeps, with the margin the world keeps below the stable step.
    EXPECT_GE(greedy.metrics.stable_dt * World::substep_margin,
              WorldDef{}.dt / World::max_auto_substeps * 0.999);
}

// Two bakes of the same hulls, each on two threads that take the jobs in whatever order they come:
// every asset is the same, byte for byte (CGAL's edge order and the build time used to differ).
TEST(BakeCli, TwoBakesGiveTheSameBytes)
{
    const fs::path dir = scratch_dir("bake_twice");
    for (const char* out : {"first", "second"}) {
        const CliRun run = run_meko("bake '" + samples_hulls() + "' -a all -j 2 --format both -o '" +
                                        (dir / out).string() + "'",
                                    dir);
        ASSERT_EQ(run.exit_code, 0) << run.err;
    }
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir / "first")) {
        SCOPED_TRACE(entry.path().filename().string());
        EXPECT_EQ(slurp(entry.path()), slurp(dir / "second" / entry.path().filename()));
        ++files;
    }
    EXPECT_GE(files, 20u);
    const fs::path star = dir / "first" / "star.cdt.meko";
    EXPECT_EQ(read_asset(star).metrics.build_ms, 0.0);
    const CliRun inspect = run_meko("inspect '" + star.string() + "'", dir);
    EXPECT_NE(inspect.out.find("not recorded"), std::string::npos) << inspect.out;
}

TEST(BakeCli, RecordsTheBuildTimeWhenAsked)
{
    const fs::path dir = scratch_dir("bake_build_time");
    write_text(dir / "good.hull.json", good_hull);
    const CliRun run = run_meko("bake '" + (dir / "good.hull.json").string() +
                                    "' -a cdt --record-build-time -o '" + dir.string() + "'",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_GT(read_asset(dir / "good.cdt.meko").metrics.build_ms, 0.0);
}

TEST(BakeCli, ReportFollowsTheSchema)
{
    const fs::path dir = scratch_dir("bake_schema");
    write_text(dir / "good.hull.json", good_hull);
    const CliRun run = run_meko("bake '" + (dir / "good.hull.json").string() + "' -a cdt -a refined -o '" +
                                    (dir / "out").string() + "' --report '" + (dir / "r.json").string() + "'",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(slurp(dir / "r.json"));
    ASSERT_EQ(report.size(), 1u);
    ASSERT_EQ(report["results"].size(), 2u);
    const auto& r = report["results"][0];
    for (const char* key : {"input", "algorithm", "ok", "error", "output", "particles", "metrics", "sag"})
        EXPECT_TRUE(r.contains(key)) << key;
    EXPECT_EQ(r.size(), 8u);
    // The default material is a preset: rubber, 2% of the body's height.
    EXPECT_TRUE(r["sag"]["rests"]);
    EXPECT_NEAR(r["sag"]["fraction"].get<double>(), 0.02, 0.2 * 0.02);
    EXPECT_EQ(r["algorithm"], "cdt");
    EXPECT_EQ(report["results"][1]["algorithm"], "refined");
    EXPECT_TRUE(r["error"].is_null());
    EXPECT_EQ(r["particles"], 4);
    // The metrics as the asset's .meko.json writes them: every field of the table, by its name.
    const Asset asset = read_asset(r["output"][0].get<std::string>());
    const auto written = nlohmann::json::parse(encode_asset_json(asset))["metrics"];
    const auto& m = r["metrics"];
    EXPECT_EQ(m.size(), written.size());
    for (const auto& [key, value] : written.items()) {
        ASSERT_TRUE(m.contains(key)) << key;
        if (key != "build_ms") { // the report keeps the measured time
            EXPECT_EQ(m[key], value) << key;
        }
    }
    EXPECT_EQ(m["hull_springs"], 4);
    EXPECT_EQ(m["internal_springs"], 1);
    EXPECT_EQ(m["triangles"], 2);
    EXPECT_NEAR(m["min_spring_angle_deg"].get<double>(), 45.0, 1e-9);
    EXPECT_EQ(m["floppy_modes"], 0);
    EXPECT_GT(m["stable_dt"].get<double>(), 0.0);
    EXPECT_GE(m["build_ms"].get<double>(), 0.0);
}

TEST(BakeCli, CsvAndMarkdownReports)
{
    const fs::path dir = scratch_dir("bake_csv");
    write_text(dir / "good.hull.json", good_hull);
    const std::string input =
        "'" + (dir / "good.hull.json").string() + "' -a cdt -o '" + (dir / "out").string() + "'";
    ASSERT_EQ(run_meko("bake " + input + " --report '" + (dir / "r.csv").string() + "'", dir).exit_code, 0);
    const std::string csv = slurp(dir / "r.csv");
    EXPECT_EQ(
        csv.substr(0, csv.find('\n')),
        "input,algorithm,ok,error,output,particles,hull_particles,added_particles,hull_springs,internal_"
        "springs,"
        "external_springs,triangles,floppy_modes,min_spring_angle_deg,max_spring_angle_deg,"
        "min_triangle_angle_deg,max_triangle_angle_deg,p5_min_angle_deg,worst_radius_edge,stable_dt,build_ms,"
        "critical_omega2,critical_damping,sag");
    EXPECT_EQ(line_count(csv), 2u);
    ASSERT_EQ(run_meko("bake " + input + " --report '" + (dir / "r.md").string() + "'", dir).exit_code, 0);
    const std::string md = slurp(dir / "r.md");
    EXPECT_EQ(md.rfind("| input | algorithm |", 0), 0u);
    EXPECT_EQ(line_count(md), 3u);
    const CliRun bad = run_meko("bake " + input + " --report '" + (dir / "r.txt").string() + "'", dir);
    EXPECT_NE(bad.exit_code, 0);
    EXPECT_NE(bad.err.find("r.txt"), std::string::npos);
}

TEST(BakeCli, PartialFailureBakesTheGoodInputsAndFails)
{
    const fs::path dir = scratch_dir("bake_partial");
    fs::create_directories(dir / "in");
    write_text(dir / "in" / "a.hull.json", good_hull);
    write_text(dir / "in" / "b.hull.json",
               R"({"format": "meko-hull", "version": 1, "name": "b", "hull": [[0,0],[1,0]]})");
    write_text(dir / "in" / "c.hull.json",
               R"({"format": "meko-hull", "version": 1, "name": "c", "hull": [[0,0],[3,0],[0,3]]})");
    const CliRun run = run_meko("bake '" + (dir / "in").string() + "' -a cdt -a cdt-hull --format both -o '" +
                                    (dir / "out").string() + "' --report '" + (dir / "r.json").string() + "'",
                                dir);
    EXPECT_EQ(run.exit_code, 1);
    // One line for the one failed input, naming it and the reason.
    EXPECT_EQ(line_count(run.err), 1u) << run.err;
    EXPECT_NE(run.err.find("b.hull.json"), std::string::npos);
    EXPECT_NE(run.err.find("needs at least 3 vertices"), std::string::npos);
    for (const char* name :
         {"good.cdt.meko", "good.cdt-hull.meko.json", "c.cdt.meko", "c.cdt-hull.meko.json"})
        EXPECT_TRUE(fs::exists(dir / "out" / name)) << name;
    const auto report = nlohmann::json::parse(slurp(dir / "r.json"));
    ASSERT_EQ(report["results"].size(), 6u);
    EXPECT_FALSE(report["results"][2]["ok"].get<bool>());
    EXPECT_NE(report["results"][2]["error"].get<std::string>().find("needs at least 3 vertices"),
              std::string::npos);
    // The JSON form loads and matches the binary one.
    EXPECT_EQ(read_asset(dir / "out" / "c.cdt.meko").springs.size(),
              read_asset(dir / "out" / "c.cdt.meko.json").springs.size());
}

TEST(BakeCli, FailedBakeLeavesAnExistingOutputUntouched)
{
    const fs::path dir = scratch_dir("bake_atomic");
    write_text(dir / "good.hull.json", good_hull);
    const std::string args =
        "bake '" + (dir / "good.hull.json").string() + "' -a cdt -o '" + dir.string() + "'";
    ASSERT_EQ(run_meko(args, dir).exit_code, 0);
    const std::string before = slurp(dir / "good.cdt.meko");
    ASSERT_FALSE(before.empty());
    write_text(dir / "good.hull.json", crossing_hull);
    const CliRun run = run_meko(args, dir);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("edges 1 and 3 cross"), std::string::npos);
    EXPECT_EQ(slurp(dir / "good.cdt.meko"), before);
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(BakeCli, FlagsOverrideTheHullFile)
{
    const fs::path dir = scratch_dir("bake_flags");
    write_text(dir / "good.hull.json", good_hull);
    const CliRun run = run_meko(
        "bake '" + (dir / "good.hull.json").string() +
            "' -a refined --max-edge 0.2 --coefficients calibrated --stretch-limit -o '" + dir.string() + "'",
        dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const Asset asset = read_asset(dir / "good.refined.meko");
    EXPECT_GT(asset.positions.size(), 20u);
    EXPECT_EQ(asset.features, feature::stretch_limit);
    EXPECT_NE(asset.parameters.find("\"calibrated\""), std::string::npos);
}

TEST(BakeCli, WarnsOncePerFloppyMeshAndStrictMakesItAnError)
{
    const fs::path dir = scratch_dir("bake_floppy");
    write_text(dir / "good.hull.json", good_hull);
    // The paper's greedy with a stop angle above 45 degrees leaves the square without a diagonal.
    const std::string args = "bake '" + (dir / "good.hull.json").string() +
                             "' -a greedy -a cdt --greedy-finish none --min-angle 50 -o '" +
                             (dir / "out").string() + "' --report '" + (dir / "r.json").string() + "'";
    const CliRun warned = run_meko(args, dir);
    EXPECT_EQ(warned.exit_code, 0) << warned.err;
    EXPECT_EQ(line_count(warned.err), 1u) << warned.err;
    EXPECT_NE(warned.err.find("good.hull.json (greedy): warning: 1 floppy mode(s)"), std::string::npos)
        << warned.err;
    EXPECT_TRUE(fs::exists(dir / "out" / "good.greedy.meko"));
    const auto report = nlohmann::json::parse(slurp(dir / "r.json"));
    EXPECT_EQ(report["results"][0]["metrics"]["floppy_modes"], 1);
    EXPECT_EQ(report["results"][1]["metrics"]["floppy_modes"], 0);

    fs::remove_all(dir / "out");
    const CliRun strict = run_meko(args + " --strict", dir);
    EXPECT_EQ(strict.exit_code, 1);
    EXPECT_EQ(line_count(strict.err), 1u) << strict.err;
    EXPECT_NE(strict.err.find("good.hull.json (greedy): --strict: 1 floppy mode(s)"), std::string::npos)
        << strict.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "good.greedy.meko"));
    EXPECT_TRUE(fs::exists(dir / "out" / "good.cdt.meko"));

    // The default finish makes the same bake rigid, so --strict passes.
    const CliRun finished = run_meko("bake '" + (dir / "good.hull.json").string() +
                                         "' --min-angle 50 --strict -o '" + (dir / "out").string() + "'",
                                     dir);
    EXPECT_EQ(finished.exit_code, 0) << finished.err;
    EXPECT_EQ(finished.err, "");
    EXPECT_NE(read_asset(dir / "out" / "good.greedy.meko").parameters.find("\"greedy_finish\":\"cdt\""),
              std::string::npos);
}

TEST(BakeCli, RejectsBadArguments)
{
    const fs::path dir = scratch_dir("bake_args");
    write_text(dir / "good.hull.json", good_hull);
    const std::string input = "'" + (dir / "good.hull.json").string() + "'";
    EXPECT_NE(run_meko("bake " + input + " -a nonsense", dir).exit_code, 0);
    EXPECT_NE(run_meko("bake " + input + " --format xml", dir).exit_code, 0);
    EXPECT_NE(run_meko("bake " + input + " --min-angle -3", dir).exit_code, 0);
    EXPECT_NE(run_meko("bake " + input + " --greedy-finish sometimes", dir).exit_code, 0);
    const CliRun missing =
        run_meko("bake '" + (dir / "missing.hull.json").string() + "' -a cdt -o '" + dir.string() + "'", dir);
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("missing.hull.json"), std::string::npos);
    EXPECT_EQ(line_count(missing.err), 1u);
}

TEST(BakeCli, DuplicateHullNamesFailTheLaterInput)
{
    const fs::path dir = scratch_dir("bake_dup");
    write_text(dir / "a.hull.json", good_hull);
    write_text(dir / "b.hull.json", good_hull);
    const CliRun run =
        run_meko("bake '" + (dir / "a.hull.json").string() + "' '" + (dir / "b.hull.json").string() +
                     "' -a cdt -o '" + (dir / "out").string() + "'",
                 dir);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("b.hull.json: name"), std::string::npos) << run.err;
    EXPECT_TRUE(fs::exists(dir / "out" / "good.cdt.meko"));
}

} // namespace
} // namespace meko::cli::test
