#pragma once

// Helpers for the CLI tests (bake, compare, inspect): run the real `meko` binary and capture it.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace meko::cli::test {

// What a run of `meko` printed and returned.
struct CliRun {
    int exit_code = -1;
    std::string out;
    std::string err;
};

inline std::string slurp(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs `meko <arguments>` (a shell-quoted argument string) with stdout and stderr captured in `dir`.
inline CliRun run_meko(const std::string& arguments, const std::filesystem::path& dir)
{
    const auto out = dir / "stdout.txt";
    const auto err = dir / "stderr.txt";
    const std::string command =
        std::string("'") + MEKO_CLI + "' " + arguments + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    CliRun run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = slurp(out);
    run.err = slurp(err);
    return run;
}

// A fresh, empty scratch directory for one test.
inline std::filesystem::path scratch_dir(const std::string& name)
{
    const auto dir =
        std::filesystem::temp_directory_path() / ("meko_cli_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void write_text(const std::filesystem::path& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

inline std::string samples_hulls()
{
    return std::string(MEKO_SAMPLES_DIR) + "/hulls";
}

inline std::size_t line_count(const std::string& text)
{
    std::size_t lines = 0;
    for (char c : text) lines += c == '\n';
    return lines;
}

} // namespace meko::cli::test
