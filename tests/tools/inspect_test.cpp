#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bake_cli.hpp"
#include "meko/asset.hpp"
#include "meko/world.hpp"

namespace meko::cli::test {
namespace {

TEST(InspectCli, PrintsContentsAndMetrics)
{
    const auto dir = scratch_dir("inspect");
    ASSERT_EQ(run_meko("bake '" + samples_hulls() + "/star.hull.json' -a cdt-hull --format both -o '" +
                           dir.string() + "'",
                       dir)
                  .exit_code,
              0);
    const Asset asset = read_asset(dir / "star.cdt-hull.meko");
    for (const char* file : {"star.cdt-hull.meko", "star.cdt-hull.meko.json"}) {
        const CliRun text = run_meko("inspect '" + (dir / file).string() + "'", dir);
        ASSERT_EQ(text.exit_code, 0) << text.err;
        EXPECT_NE(text.out.find("name:        star"), std::string::npos);
        EXPECT_NE(text.out.find("generator:   cdt-hull"), std::string::npos);
        EXPECT_NE(text.out.find("floppy modes"), std::string::npos);
        EXPECT_NE(text.out.find("external"), std::string::npos);
    }
    const CliRun json = run_meko("inspect --json '" + (dir / "star.cdt-hull.meko").string() + "'", dir);
    ASSERT_EQ(json.exit_code, 0) << json.err;
    const auto j = nlohmann::json::parse(json.out);
    EXPECT_EQ(j["name"], "star");
    EXPECT_EQ(j["particles"], asset.positions.size());
    EXPECT_EQ(j["springs"]["external"]["count"], asset.metrics.external_springs);
    EXPECT_EQ(j["metrics"]["floppy_modes"], asset.metrics.floppy_modes);
    EXPECT_EQ(j["metrics"]["stable_dt"].get<double>(), asset.metrics.stable_dt);
    // Each integrator's stable step, as the runtime derives it from the recorded mode.
    EXPECT_NEAR(j["stable_steps"]["symplectic-euler"].get<double>(), asset.metrics.stable_dt, 1e-9);
    EXPECT_GT(j["stable_steps"]["rk4"].get<double>(), asset.metrics.stable_dt);
    EXPECT_TRUE(j["stable_steps"]["implicit-euler"].is_null());
    double mass = 0.0;
    for (double m : asset.masses) mass += m;
    EXPECT_NEAR(j["total_mass"].get<double>(), mass, 1e-12);
}

TEST(InspectCli, ShowsTheBakedBodyModel)
{
    const auto dir = scratch_dir("inspect_model");
    ASSERT_EQ(run_meko("bake '" + samples_hulls() +
                           "/star.hull.json' --pressure 250 --shape-stiffness 0.5 -o '" + dir.string() + "'",
                       dir)
                  .exit_code,
              0);
    const std::string file = "'" + (dir / "star.greedy.meko").string() + "'";
    const CliRun text = run_meko("inspect " + file, dir);
    EXPECT_NE(text.out.find("model:       pressure 250 N/m, shape matching 0.5\n"), std::string::npos)
        << text.out;
    const auto j = nlohmann::json::parse(run_meko("inspect --json " + file, dir).out);
    EXPECT_EQ(j["model"]["pressure"], 250.0);
    EXPECT_EQ(j["model"]["shape_stiffness"], 0.5);
    EXPECT_EQ(read_asset(dir / "star.greedy.meko").model.pressure, 250.0);
    // The gas is part of the stable step inspect reports.
    const Asset plain = [&] {
        Asset a = read_asset(dir / "star.greedy.meko");
        a.model = {};
        return a;
    }();
    World world;
    EXPECT_LT(j["stable_steps"]["symplectic-euler"].get<double>(), world.stable_step(world.add_body(plain)));
}

TEST(InspectCli, RejectsAMalformedAssetWithTheLoadersMessage)
{
    const auto dir = scratch_dir("inspect_bad");
    ASSERT_EQ(
        run_meko("bake '" + samples_hulls() + "/square.hull.json' -a cdt -o '" + dir.string() + "'", dir)
            .exit_code,
        0);
    std::string bytes = slurp(dir / "square.cdt.meko");
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
    write_text(dir / "broken.meko", bytes);
    std::string loader_message;
    try {
        read_asset(dir / "broken.meko");
    } catch (const std::exception& e) {
        loader_message = e.what();
    }
    ASSERT_FALSE(loader_message.empty());
    const CliRun run = run_meko("inspect '" + (dir / "broken.meko").string() + "'", dir);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_EQ(line_count(run.err), 1u);
    EXPECT_NE(run.err.find(loader_message), std::string::npos) << run.err;
    EXPECT_EQ(run.out, "");

    write_text(dir / "garbage.meko.json", "{\"format\": 1}");
    EXPECT_NE(run_meko("inspect '" + (dir / "garbage.meko.json").string() + "'", dir).exit_code, 0);
}

} // namespace
} // namespace meko::cli::test
