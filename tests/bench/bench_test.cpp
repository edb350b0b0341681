// `meko bench` harness checks: a seconds-long --smoke run writes result files whose schema the
// plot script and docs rely on, and bad arguments fail with one line. No timing is asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Outcome {
    int status = -1;
    std::string output; // stdout and stderr together
};

Outcome run(const std::string& arguments, const std::string& environment = "")
{
    const std::string command = environment + " '" + MEKO_CLI + "' " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    Outcome outcome;
    if (pipe == nullptr) return outcome;
    std::array<char, 512> buffer{};
    while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr)
        outcome.output += buffer.data();
    const int status = pclose(pipe);
    outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return outcome;
}

nlohmann::json read_json(const fs::path& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

// One smoke run shared by every check below (ctest runs each TEST in its own process, so the
// checks live in one TEST to run the CLI once).
fs::path folder;
Outcome smoke;

nlohmann::json result(const std::string& suite)
{
    return read_json(folder / "results" / (suite + ".json"));
}

void expect_envelope(const nlohmann::json& doc, const std::string& suite)
{
    EXPECT_EQ(doc.at("format"), "meko-bench");
    EXPECT_EQ(doc.at("version"), 1);
    EXPECT_EQ(doc.at("suite"), suite);
    EXPECT_EQ(doc.at("scale"), "smoke");
    const auto& machine = doc.at("machine");
    for (const char* key : {"cpu", "nproc", "build_type", "compiler", "date", "git_commit"}) {
        EXPECT_TRUE(machine.contains(key)) << suite << ": machine." << key;
    }
    EXPECT_GE(machine.at("nproc").get<int>(), 1);
    // The load around the run, from /proc/loadavg: three numbers (or null where it cannot be read).
    for (const char* key : {"load_average_start", "load_average_end"}) {
        ASSERT_TRUE(machine.contains(key)) << suite << ": machine." << key;
        EXPECT_TRUE(machine.at(key).is_null() || machine.at(key).size() == 3u) << suite << ": " << key;
    }
    EXPECT_TRUE(doc.at("parameters").is_object());
    ASSERT_TRUE(doc.at("records").is_array());
    EXPECT_FALSE(doc.at("records").empty()) << suite;
}

void check_run_succeeds_and_prints_summary_table()
{
    ASSERT_EQ(smoke.status, 0) << smoke.output;
    EXPECT_NE(smoke.output.find("suite"), std::string::npos);
    EXPECT_NE(smoke.output.find("metric"), std::string::npos);
    EXPECT_NE(smoke.output.find("peers"), std::string::npos);
    EXPECT_NE(smoke.output.find("pile"), std::string::npos);
    EXPECT_NE(smoke.output.find("terrain"), std::string::npos);
}

void check_peers_schema_and_meko_never_tunnels()
{
    const auto doc = result("peers");
    expect_envelope(doc, "peers");
    bool saw_meko = false;
    for (const auto& r : doc["records"]) {
        for (const char* key : {"engine", "version", "bodies", "particles", "springs", "step_dt", "steps",
                                "simulated_s", "wall_s", "wall_per_simulated_s", "tunneled_particles",
                                "tunneled", "blew_up", "body_contacts", "obstacle_contacts"}) {
            EXPECT_TRUE(r.contains(key)) << key;
        }
        EXPECT_GT(r["particles"].get<int>(), 0);
        EXPECT_NEAR(r["simulated_s"].get<double>(), r["steps"].get<double>() * r["step_dt"].get<double>(),
                    1e-9);
        if (r["engine"].get<std::string>().rfind("meko", 0) == 0) { // meko, meko-60hz
            saw_meko = true;
            EXPECT_FALSE(r["tunneled"].get<bool>()) << r.dump();
            EXPECT_FALSE(r["blew_up"].get<bool>()) << r.dump();
        }
    }
    EXPECT_TRUE(saw_meko);
    // Bodies collide with each other in every engine.
    EXPECT_EQ(doc["parameters"].value("body_contact", false), true);
    // The peers run in meko-bench-peers, a child process: when it is built, they are in the results.
    if (MEKO_BENCH_PEERS_BUILT) {
        EXPECT_GE(doc["parameters"]["peers"].size(), 2u) << doc["parameters"].dump();
    }
    for (const auto& engine : doc["parameters"]["peers"]) {
        bool found = false;
        for (const auto& r : doc["records"]) found = found || r["engine"] == engine;
        EXPECT_TRUE(found) << engine;
    }
}

void check_work_precision_integrators_and_reference()
{
    const auto doc = result("work-precision");
    expect_envelope(doc, "work-precision");
    ASSERT_EQ(doc["parameters"]["references"].size(), 6u); // free, drop, stiff-30hz x1 x10 x100 x1000
    for (const auto& ref : doc["parameters"]["references"]) {
        // Smooth scenes: RK4's reference barely moves when its step is halved. With contact the
        // reference converges only to first order, so it is merely checked to be small.
        const double limit = ref["scene"] == "drop" ? 1e-2 : 1e-6;
        EXPECT_LT(ref["halving_change_m"].get<double>(), limit) << ref.dump();
    }
    for (const char* integrator :
         {"paper-euler", "euler", "symplectic-euler", "verlet", "rk2", "rk4", "implicit-euler", "xpbd"}) {
        bool found = false;
        for (const auto& r : doc["records"]) {
            if (r["integrator"] != integrator) continue;
            found = true;
            EXPECT_EQ(r["blew_up"].get<bool>(), r["error_m"].is_null());
            EXPECT_EQ(r["blew_up"].get<bool>(), r["energy_loss_w"].is_null());
        }
        EXPECT_TRUE(found) << integrator;
    }
}

void check_stability_brackets_largest_stable_step()
{
    const auto doc = result("stability");
    expect_envelope(doc, "stability");
    for (const auto& r : doc["records"]) {
        EXPECT_GT(r["largest_stable_dt"].get<double>(), 0.0);
        EXPECT_GT(r["predicted_stable_dt"].get<double>(), 0.0);
        // Symplectic Euler's limit, undamped or damped, is what the runtime predicts from the
        // asset's limiting mode; implicit-euler and xpbd are stable at any step.
        if (r["integrator"] == "symplectic-euler" && r["bound"] == "bracketed") {
            EXPECT_NEAR(r["ratio_to_runtime_prediction"].get<double>(), 1.0, 0.15) << r.dump();
        }
        // (xpbd's one Gauss-Seidel pass gains energy on the all-pairs mesh at large steps: docs/runtime.md)
        if (r["integrator"] == "implicit-euler" || r["integrator"] == "xpbd") {
            EXPECT_TRUE(r["runtime_predicted_stable_dt"].is_null()) << r.dump();
        }
        if (r["integrator"] == "implicit-euler") {
            EXPECT_EQ(r["bound"], "above_range") << r.dump();
        }
    }
}

void check_meshes_and_scaling_fields()
{
    const auto meshes = result("meshes");
    expect_envelope(meshes, "meshes");
    for (const auto& r : meshes["records"]) {
        for (const char* key : {"hull", "algorithm", "particles", "springs", "step_s", "area_error",
                                "perimeter_error", "max_strain", "inverted_triangles"}) {
            EXPECT_TRUE(r.contains(key)) << key;
        }
    }
    const auto scaling = result("scaling");
    expect_envelope(scaling, "scaling");
    for (const auto& r : scaling["records"]) EXPECT_GE(r["particles"].get<int>(), 10);
}

void check_pile_scenes_penetration_and_momentum()
{
    const auto doc = result("pile");
    expect_envelope(doc, "pile");
    for (const char* key : {"pile_bodies", "substeps", "step_dt", "body_size_m", "momentum_bodies"}) {
        EXPECT_TRUE(doc["parameters"].contains(key)) << key;
    }
    int seen = 0;
    for (const auto& r : doc["records"]) {
        for (const char* key :
             {"scene", "body_contact", "bodies", "particles", "springs", "step_dt", "steps", "simulated_s",
              "wall_s", "step_ms", "ns_per_particle_step", "max_penetration_m", "max_penetration_fraction",
              "momentum_drift", "max_body_contacts", "escaped_particles", "blew_up"}) {
            EXPECT_TRUE(r.contains(key)) << key << " in " << r.dump();
        }
        const std::string scene = r["scene"];
        EXPECT_TRUE(scene == "pile" || scene == "momentum" || scene == "one-body") << scene;
        EXPECT_GT(r["steps"].get<int>(), 0);
        EXPECT_GE(r["wall_s"].get<double>(), 0.0);
        EXPECT_GE(r["max_penetration_m"].get<double>(), 0.0);
        EXPECT_FALSE(r["blew_up"].get<bool>()) << r.dump();
        EXPECT_EQ(r["momentum_drift"].is_null(), scene != "momentum") << r.dump();
        EXPECT_EQ(r["escaped_particles"].is_null(), scene == "momentum") << r.dump();
        if (scene == "momentum") {
            // Springs and body contact exchange momentum in equal and opposite parts: round-off only.
            EXPECT_LT(r["momentum_drift"].get<double>(), 1e-9) << r.dump();
        } else {
            EXPECT_EQ(r["escaped_particles"].get<int>(), 0) << r.dump();
        }
        if (scene == "one-body") {
            EXPECT_EQ(r["bodies"].get<int>(), 1);
        }
        ++seen;
    }
    EXPECT_EQ(seen, 6); // three scenes, body contact on and off
}

void check_terrain_floors_and_ratio()
{
    const auto doc = result("terrain");
    expect_envelope(doc, "terrain");
    EXPECT_EQ(doc["parameters"].value("reference_segments", 0), 10);
    bool saw_10 = false;
    bool saw_2000 = false;
    for (const auto& r : doc["records"]) {
        for (const char* key :
             {"floor_segments", "shape", "obstacle_segments", "obstacle_corners", "bodies", "particles",
              "substeps", "steps", "load_s", "wall_s", "step_ms", "integrator_step_ms",
              "ratio_to_10_segments", "tunneled_particles", "blew_up"}) {
            EXPECT_TRUE(r.contains(key)) << key << " in " << r.dump();
        }
        const int segments = r["floor_segments"].get<int>();
        EXPECT_EQ(r["obstacle_segments"].get<int>(), segments + 2); // the floor between two walls
        EXPECT_GT(r["step_ms"].get<double>(), 0.0);
        EXPECT_EQ(r["tunneled_particles"].get<int>(), 0) << r.dump();
        EXPECT_FALSE(r["blew_up"].get<bool>()) << r.dump();
        if (segments == 10) {
            saw_10 = true;
            EXPECT_DOUBLE_EQ(r["ratio_to_10_segments"].get<double>(), 1.0);
        }
        saw_2000 = saw_2000 || segments == 2000;
    }
    EXPECT_TRUE(saw_10);
    EXPECT_TRUE(saw_2000);
}

void check_plot_script_draws_every_plot()
{
    ASSERT_EQ(smoke.status, 0) << smoke.output;
    if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
        std::cout << "python3-matplotlib is not installed: plots not checked\n";
        return;
    }
    const fs::path plots = folder / "plots";
    const std::string script = std::string(MEKO_SAMPLES_DIR) + "/../bench/plot.py";
    const std::string command = "/usr/bin/python3 '" + script + "' --results '" +
                                (folder / "results").string() + "' --plots '" + plots.string() +
                                "' >/dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0);
    for (const char* png :
         {"peers.png", "work-precision-free-oscillation.png", "work-precision-drop.png",
          "work-precision-stiff-30hz-x1.png", "work-precision-stiff-30hz-x100.png",
          "work-precision-stiff-30hz-x1000.png", "stability-stiffness.png", "stability-algorithms.png",
          "stability-damped.png", "meshes.png", "scaling.png", "pile.png", "terrain.png"}) {
        EXPECT_GT(fs::file_size(plots / png), 1000u) << png;
    }
}

// Suite names in lower case, after the command, so that `ctest -R bench` selects these tests.
TEST(bench_smoke, SmokeRunWritesEveryResultWithItsSchemaAndPlots)
{
    folder = fs::temp_directory_path() / ("meko_bench_test_" + std::to_string(::getpid()));
    fs::remove_all(folder);
    smoke = run("bench --smoke --no-plots --out '" + (folder / "results").string() + "' --samples '" +
                MEKO_SAMPLES_DIR + "/hulls'");
    check_run_succeeds_and_prints_summary_table();
    check_peers_schema_and_meko_never_tunnels();
    check_work_precision_integrators_and_reference();
    check_stability_brackets_largest_stable_step();
    check_meshes_and_scaling_fields();
    check_pile_scenes_penetration_and_momentum();
    check_terrain_floors_and_ratio();
    check_plot_script_draws_every_plot();
    fs::remove_all(folder);
}

TEST(bench_arguments, UnknownSuiteFailsWithOneLineNamingIt)
{
    const Outcome outcome = run("bench --smoke --only nonsense --no-plots --out /nonexistent-meko-dir");
    EXPECT_NE(outcome.status, 0);
    EXPECT_NE(outcome.output.find("nonsense"), std::string::npos) << outcome.output;
    EXPECT_NE(outcome.output.find("unknown suite"), std::string::npos) << outcome.output;
    EXPECT_FALSE(fs::exists("/nonexistent-meko-dir"));
}

TEST(bench_arguments, MissingSamplesFolderIsRejected)
{
    const Outcome outcome = run("bench --smoke --no-plots --samples /nonexistent-meko-samples");
    EXPECT_NE(outcome.status, 0);
    EXPECT_NE(outcome.output.find("/nonexistent-meko-samples"), std::string::npos) << outcome.output;
}

TEST(bench_arguments, MissingBenchExecutableIsOneLineNamingIt)
{
    const Outcome outcome = run("bench --smoke", "MEKO_BENCH=/nonexistent-meko-bench");
    EXPECT_NE(outcome.status, 0);
    EXPECT_NE(outcome.output.find("/nonexistent-meko-bench"), std::string::npos) << outcome.output;
    EXPECT_NE(outcome.output.find("MEKO_BUILD_BENCH"), std::string::npos) << outcome.output;
    EXPECT_EQ(std::count(outcome.output.begin(), outcome.output.end(), '\n'), 1) << outcome.output;
}

TEST(bench_arguments, HelpIsMekoBenchsHelp)
{
    const Outcome outcome = run("bench --help");
    EXPECT_EQ(outcome.status, 0) << outcome.output;
    EXPECT_NE(outcome.output.find("--only"), std::string::npos) << outcome.output;
    EXPECT_NE(outcome.output.find("--quick"), std::string::npos) << outcome.output;
}

} // namespace
