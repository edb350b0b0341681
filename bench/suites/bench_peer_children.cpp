#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <optional>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "bench_peers.hpp"
#include "bench_peers_child.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"

extern char** environ;

#ifndef MEKO_BENCH_HAVE_PEERS
#define MEKO_BENCH_HAVE_PEERS 0
#endif
#ifndef MEKO_BENCH_HAVE_BOX2D_V3
#define MEKO_BENCH_HAVE_BOX2D_V3 0
#endif

namespace meko::bench {

namespace {

// The problem and run files of one child run, in the temporary folder, removed afterwards.
class ChildFiles {
public:
    ChildFiles()
    {
        static int runs = 0;
        const std::string stem =
            std::string("meko-bench-child-") + std::to_string(::getpid()) + "-" + std::to_string(++runs);
        const auto folder = std::filesystem::temp_directory_path();
        problem = folder / (stem + ".problem");
        run = folder / (stem + ".run");
        output = folder / (stem + ".out");
    }
    ChildFiles(const ChildFiles&) = delete;
    ChildFiles& operator=(const ChildFiles&) = delete;
    ~ChildFiles()
    {
        std::error_code ignored;
        for (const auto& path : {problem, run, output}) std::filesystem::remove(path, ignored);
    }

    std::filesystem::path problem; // written by meko
    std::filesystem::path run;     // written by the child
    std::filesystem::path output;  // the child's standard output, when captured
};

std::string command_line(const std::vector<std::string>& args)
{
    std::string line;
    for (const std::string& arg : args) line += (line.empty() ? "" : " ") + arg;
    return line;
}

// Starts `args` (no shell), its standard output into `output` when given, its standard error shared
// with meko's.
pid_t start_child(const std::vector<std::string>& args, const std::filesystem::path& output)
{
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (!output.empty())
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> argv;
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw Error(args[0], "", std::string("cannot start: ") + std::strerror(spawned));
    return pid;
}

// Waits for the child started with `args`; throws meko::Error unless it exits with status 0.
void wait_for_child(pid_t pid, const std::vector<std::string>& args)
{
    int status = 0;
    pid_t waited = 0;
    do waited = ::waitpid(pid, &status, 0);
    while (waited < 0 && errno == EINTR);
    if (waited < 0) throw Error(args[0], "", std::string("cannot wait for it: ") + std::strerror(errno));
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                              : "was killed by signal " + std::to_string(WTERMSIG(status));
    throw Error(args[0], "", how + " (command: " + command_line(args) + ")");
}

void run_child(const std::vector<std::string>& args, const std::filesystem::path& output = {})
{
    wait_for_child(start_child(args, output), args);
}

// The child's standard output, without its last line end; `args` ends with the child's query flag.
std::string child_output(const std::vector<std::string>& args)
{
    const ChildFiles files;
    run_child(args, files.output);
    const std::vector<std::byte> bytes = read_file_bytes(files.output);
    std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    if (text.empty()) throw Error(args[0], args.back(), "printed nothing");
    return text;
}

// A PeerEngine whose runs are `command PROBLEM RUN` in a child process.
PeerEngine child_engine(std::string name, std::string version, std::vector<std::string> command)
{
    auto run = [command = std::move(command)](const DropProblem& problem) {
        const ChildFiles files;
        write_drop_problem(files.problem, problem);
        std::vector<std::string> args = command;
        args.push_back(files.problem.string());
        args.push_back(files.run.string());
        run_child(args);
        return read_drop_run(files.run);
    };
    return PeerEngine{std::move(name), std::move(version), std::move(run)};
}

// The executable $variable names (it must be a file), else `name` in `bin` when this meko-bench was
// configured to build it (a stale one from an earlier configuration is ignored).
std::optional<std::filesystem::path> find_child(const std::filesystem::path& bin, const char* name,
                                                const char* variable, bool built)
{
    const char* named = std::getenv(variable);
    if (named != nullptr && *named != '\0') {
        if (!std::filesystem::is_regular_file(named))
            throw Error(variable, named, "not a file (unset it to look next to meko-bench)");
        return std::filesystem::path(named);
    }
    if (!built) return std::nullopt;
    const auto beside = bin / name;
    if (std::filesystem::is_regular_file(beside)) return beside;
    std::cerr << "[bench] peers: " << name << " skipped, " << beside.string()
              << " is not built (cmake --build ... --target " << name << ")\n";
    return std::nullopt;
}

// Chipmunk2D and Box2D 2.4, as meko-bench-peers lists them ("NAME VERSION" lines).
std::vector<PeerEngine> listed_engines(const std::filesystem::path& child)
{
    std::vector<PeerEngine> engines;
    std::istringstream lines(child_output({child.string(), "--list"}));
    std::string name;
    std::string version;
    while (lines >> name >> version) engines.push_back(child_engine(name, version, {child.string(), name}));
    return engines;
}

PeerEngine box2d_v3_engine(const std::filesystem::path& child)
{
    PeerEngine engine =
        child_engine("box2d-v3", child_output({child.string(), "--version"}), {child.string()});
    engine.frame_step = true; // Box2D v3 steps at the frame and sub-steps inside
    engine.substeps = box2d_v3::substeps;
    engine.sleeping = box2d_v3::sleeping;
    return engine;
}

} // namespace

std::vector<PeerEngine> available_peers(const std::filesystem::path& bin)
{
    std::vector<PeerEngine> peers;
    if (const auto child =
            find_child(bin, peers_executable::name, peers_executable::variable, MEKO_BENCH_HAVE_PEERS))
        peers = listed_engines(*child);
    if (const auto child =
            find_child(bin, box2d_v3::executable, box2d_v3::executable_variable, MEKO_BENCH_HAVE_BOX2D_V3))
        peers.push_back(box2d_v3_engine(*child));
    return peers;
}

} // namespace meko::bench
