// `meko bench`: the user's entry point to the benchmarks, which live in their own executable,
// meko-bench (bench/), so that the shipped meko contains no benchmark and links no peer engine.
// Every argument after `bench` goes to meko-bench unchanged (`meko bench --help` is its help).
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "commands.hpp"
#include "meko/error.hpp"

namespace meko::cli {

namespace {

constexpr const char* bench_executable = "meko-bench";
constexpr const char* bench_variable = "MEKO_BENCH"; // names meko-bench when it is elsewhere

// $MEKO_BENCH, else meko-bench in the folder of this meko.
std::filesystem::path find_bench()
{
    const char* named = std::getenv(bench_variable);
    if (named != nullptr && *named != '\0') return named;
    std::error_code error;
    return std::filesystem::read_symlink("/proc/self/exe", error).parent_path() / bench_executable;
}

// Replaces this process with meko-bench; returns only by throwing.
[[noreturn]] void run_bench(const std::vector<std::string>& arguments)
{
    const std::filesystem::path bench = find_bench();
    if (!std::filesystem::is_regular_file(bench)) {
        throw Error(bench.string(), "",
                    "meko-bench is not there: the benchmarks are built with MEKO_BUILD_BENCH=ON (set "
                    "MEKO_BENCH to run one from elsewhere)");
    }
    std::vector<std::string> args{bench.string()};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    throw Error(bench.string(), "", std::string("cannot run it: ") + std::strerror(errno));
}

} // namespace

void add_bench_command(CLI::App& app, int& exit_code)
{
    auto* sub =
        app.add_subcommand("bench", "Run the benchmark suites (meko-bench, built with the benchmarks; "
                                    "`meko bench --help` lists its options).");
    sub->prefix_command();
    sub->set_help_flag(); // --help goes to meko-bench
    sub->callback([sub, &exit_code] {
        run_bench(sub->remaining());
        exit_code = 1; // not reached: run_bench replaces the process or throws
    });
}

} // namespace meko::cli
