#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "bench_suites.hpp"
#include "meko/error.hpp"

namespace meko::bench {

namespace {

// Runs a Google Benchmark binary built beside `meko` (bin/ or bench/ of the same build tree),
// writing its JSON output to <out>/<result> atomically.
SuiteResult run_google_benchmark(const SuiteContext& context, const std::string& target,
                                 const std::string& result_name)
{
    SuiteResult result;
    std::filesystem::path path;
    for (const auto& folder : {context.bin, context.bin.parent_path() / "bench"}) {
        if (std::filesystem::is_regular_file(folder / target)) path = folder / target;
    }
    if (path.empty()) {
        result.summary.push_back({"micro", target, "not built, skipped"});
        return result;
    }
    std::filesystem::create_directories(context.out);
    const auto out = context.out / result_name;
    const auto partial = context.out / (result_name + ".partial");
    const std::string quick = context.scale == Scale::full ? "" : " --benchmark_min_time=0.01";
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "'" + std::string&&.
    std::string command = "'";
    command.append(path.string()).append("' --benchmark_out='").append(partial.string());
    command.append("' --benchmark_out_format=json").append(quick).append(" >&2");
    std::cerr << "[bench] micro: " << command << '\n';
    if (std::system(command.c_str()) != 0) throw Error(path.string(), "", "the micro-benchmark failed");
    std::filesystem::rename(partial, out); // a failed run keeps the previous results
    result.summary.push_back({"micro", target, "wrote " + out.string()});
    return result;
}

} // namespace

SuiteResult run_micro_suite(const SuiteContext& context)
{
    return run_google_benchmark(context, "meko_bench_runtime", "runtime.json");
}

SuiteResult run_meshgen_micro_suite(const SuiteContext& context)
{
    return run_google_benchmark(context, "meko_bench_meshgen", "meshgen.json");
}

} // namespace meko::bench
