#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_report.hpp"

namespace meko::bench {

// What every suite is given.
struct SuiteContext {
    Scale scale = Scale::quick;
    std::filesystem::path samples; // folder of sample hulls (*.hull.json)
    std::filesystem::path out;     // results folder (suites that run external binaries write there)
    std::filesystem::path bin;     // folder of the meko binary (where the Google Benchmark binaries are)
};

// What a suite hands back: its result document and its rows of the summary table.
struct SuiteResult {
    nlohmann::json document;
    std::vector<SummaryRow> summary;
};

// A named benchmark suite of `meko bench`.
struct Suite {
    std::string name;        // --only name and result file stem
    std::string description; // one line for --help
    SuiteResult (*run)(const SuiteContext& context);
};

// Every suite, in the order a full run executes them.
const std::vector<Suite>& all_suites();

// The suites: meko vs Chipmunk2D vs Box2D; work-precision diagrams; stability maps; mesh
// algorithms; scaling with particle count; a pile of bodies with body contact; floors of few and
// many segments; the runtime and meshgen Google Benchmark binaries.
SuiteResult run_peers_suite(const SuiteContext& context);
SuiteResult run_work_precision_suite(const SuiteContext& context);
SuiteResult run_stability_suite(const SuiteContext& context);
SuiteResult run_meshes_suite(const SuiteContext& context);
SuiteResult run_models_suite(const SuiteContext& context);
SuiteResult run_scaling_suite(const SuiteContext& context);
SuiteResult run_pile_suite(const SuiteContext& context);
SuiteResult run_realtime_suite(const SuiteContext& context);
SuiteResult run_terrain_suite(const SuiteContext& context);
SuiteResult run_micro_suite(const SuiteContext& context);
SuiteResult run_meshgen_micro_suite(const SuiteContext& context);

} // namespace meko::bench
