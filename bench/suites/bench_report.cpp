#include "bench_report.hpp"

#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"

#ifndef MEKO_BENCH_BUILD_TYPE
#define MEKO_BENCH_BUILD_TYPE "unknown"
#endif
#ifndef MEKO_BENCH_COMPILER
#define MEKO_BENCH_COMPILER "unknown"
#endif

namespace meko::bench {

namespace {

std::string cpu_model()
{
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpuinfo, line)) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
        }
    }
    return "unknown";
}

// The first line a shell command prints, or "unknown" when it fails.
std::string command_line_output(const std::string& command)
{
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return "unknown";
    std::array<char, 256> buffer{};
    std::string text;
    if (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) text = buffer.data();
    const int status = pclose(pipe);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return status == 0 && !text.empty() ? text : "unknown";
}

std::string utc_now()
{
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    std::array<char, 32> text{};
    std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text.data();
}

} // namespace

const char* to_string(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return "smoke";
    case Scale::quick: return "quick";
    case Scale::full: return "full";
    }
    return "unknown";
}

nlohmann::json machine_facts()
{
    // The commit of the working directory's checkout (the results land there by default): found
    // when the run starts, not compiled in.
    const std::string git = "git ";
    return {
        {"cpu", cpu_model()},
        {"nproc", std::thread::hardware_concurrency()},
        {"build_type", MEKO_BENCH_BUILD_TYPE},
        {"compiler", MEKO_BENCH_COMPILER},
        {"date", utc_now()},
        {"git_commit", command_line_output(git + "rev-parse HEAD 2>/dev/null")},
        {"git_dirty",
         command_line_output(
             git + "status --porcelain --untracked-files=no 2>/dev/null | head -c1 | wc -c") != "0"},
    };
}

nlohmann::json result_document(const std::string& suite, Scale scale, nlohmann::json parameters,
                               nlohmann::json records)
{
    return {
        {"format", "meko-bench"},
        {"version", 1},
        {"suite", suite},
        {"scale", to_string(scale)},
        {"machine", machine_facts()},
        {"parameters", std::move(parameters)},
        {"records", std::move(records)},
    };
}

std::filesystem::path write_result(const std::filesystem::path& dir, const nlohmann::json& document)
{
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) throw Error(dir.string(), "", "cannot create the results folder: " + error.message());
    const auto path = dir / (document.at("suite").get<std::string>() + ".json");
    write_file_atomically(path, document.dump(1) + "\n");
    return path;
}

std::string format_number(double value, int digits)
{
    std::ostringstream text;
    text.precision(digits);
    text << value;
    return text.str();
}

} // namespace meko::bench
