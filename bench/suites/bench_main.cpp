#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "bench_suites.hpp"
#include "meko/error.hpp"

// meko-bench: the benchmark suites, run by `meko bench` (which finds this executable next to
// itself) or directly. Every path it needs is found when it runs, never compiled in.

namespace meko::bench {

namespace {

// The folder of this executable, where the Google Benchmark binaries and the peer children are.
std::filesystem::path executable_folder()
{
    std::error_code error;
    return std::filesystem::read_symlink("/proc/self/exe", error).parent_path();
}

// `relative` (a file or folder of meko's source tree) in the working directory, else in the nearest
// ancestor of this executable's folder that has it (a build tree inside the checkout); the working
// directory's path when neither has it, so that the error names where it was expected.
std::filesystem::path source_path(const std::filesystem::path& relative)
{
    if (std::filesystem::exists(relative)) return relative;
    for (auto folder = executable_folder(); !folder.empty(); folder = folder.parent_path()) {
        if (std::filesystem::exists(folder / relative)) return folder / relative;
        if (folder == folder.root_path()) break;
    }
    return relative;
}

struct BenchOptions {
    bool quick = false;
    bool smoke = false;
    std::string out;
    std::string plots;
    bool no_plots = false;
    std::vector<std::string> only;
    std::string samples = source_path("samples/hulls").string();
    std::string python; // empty: the first of python_candidates that has matplotlib
    std::string plot_script = source_path("bench/plot.py").string();
};

std::string quoted(const std::string& text)
{
    std::string q = "'";
    for (const char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::vector<const Suite*> chosen_suites(const BenchOptions& options, Scale scale)
{
    std::vector<const Suite*> chosen;
    for (const std::string& name : options.only) {
        const auto& suites = all_suites();
        const auto found =
            std::find_if(suites.begin(), suites.end(), [&](const auto& s) { return s.name == name; });
        if (found == suites.end()) {
            std::string known;
            for (const auto& s : suites) known += (known.empty() ? "" : ", ") + s.name;
            throw Error("--only", name, "unknown suite (known: " + known + ")");
        }
    }
    for (const Suite& suite : all_suites()) {
        const bool named =
            std::find(options.only.begin(), options.only.end(), suite.name) != options.only.end();
        // The Google Benchmark binaries take minutes: a full run includes them, others only on request.
        const bool micro = suite.name == "micro" || suite.name == "meshgen-micro";
        const bool wanted = options.only.empty() ? (!micro || scale == Scale::full) : named;
        if (wanted) chosen.push_back(&suite);
    }
    return chosen;
}

// The 1, 5 and 15 minute load averages from /proc/loadavg (null when it cannot be read): how busy
// the machine was, recorded in every result file next to its timings.
nlohmann::json load_average()
{
    std::ifstream in("/proc/loadavg");
    double one = 0.0;
    double five = 0.0;
    double fifteen = 0.0;
    if (!(in >> one >> five >> fifteen)) return nullptr;
    return nlohmann::json::array({one, five, fifteen});
}

void print_summary(const std::vector<SummaryRow>& rows)
{
    std::size_t suite_width = 5;
    std::size_t metric_width = 6;
    for (const auto& row : rows) {
        suite_width = std::max(suite_width, row.suite.size());
        metric_width = std::max(metric_width, row.metric.size());
    }
    std::cout << std::left << std::setw(static_cast<int>(suite_width)) << "suite"
              << "  " << std::setw(static_cast<int>(metric_width)) << "metric"
              << "  value\n";
    for (const auto& row : rows) {
        std::cout << std::setw(static_cast<int>(suite_width)) << row.suite << "  "
                  << std::setw(static_cast<int>(metric_width)) << row.metric << "  " << row.value << '\n';
    }
}

// Pythons tried when --python is not given: the one on PATH, then Debian's (a PATH python from
// pyenv or a virtual environment often lacks python3-matplotlib).
constexpr std::array<const char*, 2> python_candidates{"python3", "/usr/bin/python3"};

bool has_matplotlib(const std::string& python)
{
    const std::string probe = quoted(python) + " -c 'import matplotlib' >/dev/null 2>&1";
    return std::system(probe.c_str()) == 0;
}

// The python to draw with: --python when given, else the first candidate with matplotlib; empty
// when none has it.
std::string plotting_python(const BenchOptions& options)
{
    if (!options.python.empty()) return has_matplotlib(options.python) ? options.python : "";
    for (const char* candidate : python_candidates)
        if (has_matplotlib(candidate)) return candidate;
    return "";
}

// Runs bench/plot.py when a python with matplotlib is there; says plainly when none is.
void write_plots(const BenchOptions& options, const std::filesystem::path& out,
                 const std::filesystem::path& plots)
{
    const std::string python = plotting_python(options);
    if (python.empty()) {
        const std::string who = options.python.empty()
                                    ? std::string("neither python3 on PATH nor /usr/bin/python3 can")
                                    : options.python + " cannot";
        std::cout << "plots: skipped, " << who
                  << " import matplotlib (install python3-matplotlib); results are in " << out.string()
                  << '\n';
        return;
    }
    const std::string command = quoted(python) + " " + quoted(options.plot_script) + " --results " +
                                quoted(out.string()) + " --plots " + quoted(plots.string());
    if (std::system(command.c_str()) != 0) {
        throw Error(options.plot_script, "", "the plot script failed (command: " + command + ")");
    }
    std::cout << "plots: written to " << plots.string() << '\n';
}

void run_bench(const BenchOptions& options, const std::filesystem::path& bin)
{
    if (options.quick && options.smoke) throw Error("--smoke", "", "cannot be combined with --quick");
    const Scale scale = options.smoke ? Scale::smoke : options.quick ? Scale::quick : Scale::full;
    const std::filesystem::path default_root = scale == Scale::full ? "." : "meko-bench-quick";
    const std::filesystem::path out =
        options.out.empty() ? default_root / "bench" / "results" : std::filesystem::path(options.out);
    const std::filesystem::path plots =
        options.plots.empty()
            ? (scale == Scale::full ? std::filesystem::path("docs/bench") : default_root / "plots")
            : std::filesystem::path(options.plots);
    if (!std::filesystem::is_directory(options.samples)) {
        throw Error(options.samples, "--samples", "not a folder of sample hulls");
    }

    const SuiteContext context{scale, options.samples, out, bin};
    std::vector<SummaryRow> summary;
    for (const Suite* suite : chosen_suites(options, scale)) {
        std::cerr << "[bench] " << suite->name << " (" << to_string(scale) << ")\n";
        const nlohmann::json load_before = load_average();
        SuiteResult result = suite->run(context);
        if (!result.document.is_null()) {
            // The load around the suite's run: timings are only comparable from quiet runs.
            result.document["machine"]["load_average_start"] = load_before;
            result.document["machine"]["load_average_end"] = load_average();
            std::cout << "wrote " << write_result(out, result.document).string() << '\n';
        }
        summary.insert(summary.end(), result.summary.begin(), result.summary.end());
    }
    print_summary(summary);
    if (!options.no_plots) write_plots(options, out, plots);
}

} // namespace

void add_options(CLI::App& app, BenchOptions& options)
{
    app.add_flag("--quick", options.quick,
                 "the quick subset: under two minutes, results in meko-bench-quick/");
    app.add_flag("--smoke", options.smoke, "a seconds-long run of the harness itself (for tests)");
    app.add_option("--out", options.out, "results folder (full run default: bench/results)");
    app.add_option("--plots", options.plots, "plots folder (full run default: docs/bench)");
    app.add_flag("--no-plots", options.no_plots, "write the JSON results only");
    std::string names;
    for (const auto& s : all_suites()) names += "\n  " + s.name + ": " + s.description;
    app.add_option("--only", options.only, "run only these suites (separated by spaces or commas):" + names)
        ->delimiter(',');
    app.add_option("--samples", options.samples, "folder of sample hulls")->capture_default_str();
    app.add_option(
        "--python", options.python,
        "Python with matplotlib (default: python3 on PATH, else /usr/bin/python3, whichever has it)");
    app.add_option("--plot-script", options.plot_script, "the plot script")->capture_default_str();
}

} // namespace meko::bench

int main(int argc, char** argv)
{
    meko::bench::BenchOptions options;
    CLI::App app{"Run the benchmark suite: writes JSON results, then PNG plots through bench/plot.py. "
                 "Run it from meko's source tree (samples and the plot script are found there, or above "
                 "this executable's folder).",
                 "meko bench"};
    app.set_version_flag("--version", "meko-bench " MEKO_VERSION);
    meko::bench::add_options(app, options);
    try {
        app.parse(argc, argv);
        meko::bench::run_bench(options, meko::bench::executable_folder());
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        std::cerr << "meko bench: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
