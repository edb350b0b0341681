#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "bench_suites.hpp"
#include "meko/error.hpp"

namespace meko::bench {

namespace {

// A Google Benchmark binary beside `meko` and the result file it writes.
struct MicroBinary {
    const char* target;
    const char* result;
};

constexpr MicroBinary binaries[] = {{"meko_bench_runtime", "runtime.json"},
                                    {"meko_bench_meshgen", "meshgen.json"}};

} // namespace

SuiteResult run_micro_suite(const SuiteContext& context)
{
    SuiteResult result;
    for (const MicroBinary& binary : binaries) {
        const auto path = context.bin / binary.target;
        if (!std::filesystem::is_regular_file(path)) {
            result.summary.push_back({"micro", binary.target, "not built, skipped"});
            continue;
        }
        std::filesystem::create_directories(context.out);
        const auto out = context.out / binary.result;
        const auto partial = context.out / (std::string(binary.result) + ".partial");
        const std::string quick = context.scale == Scale::full ? "" : " --benchmark_min_time=0.01";
        const std::string command = "'" + path.string() + "' --benchmark_out='" + partial.string() +
                                    "' --benchmark_out_format=json" + quick + " >&2";
        std::cerr << "[bench] micro: " << command << '\n';
        if (std::system(command.c_str()) != 0) throw Error(path.string(), "", "the micro-benchmark failed");
        std::filesystem::rename(partial, out); // atomic: a failed run keeps the previous results
        result.summary.push_back({"micro", binary.target, "wrote " + out.string()});
    }
    return result;
}

} // namespace meko::bench
