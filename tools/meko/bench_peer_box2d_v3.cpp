#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <optional>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "bench_peers.hpp"
#include "bench_peers_child.hpp"
#include "meko/asset_io.hpp"
#include "meko/error.hpp"

extern char** environ;

namespace meko::bench {

namespace {

// The problem and run files of one child run, in the temporary folder, removed afterwards.
class ChildFiles {
public:
    ChildFiles()
    {
        static int runs = 0;
        const std::string stem = std::string(box2d_v3::executable) + "-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(++runs);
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

// The Box2D version the child reports with --version, e.g. "3.2.0".
std::string child_version(const std::filesystem::path& child)
{
    const ChildFiles files;
    run_child({child.string(), "--version"}, files.output);
    const std::vector<std::byte> bytes = read_file_bytes(files.output);
    std::string version(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    while (!version.empty() && (version.back() == '\n' || version.back() == '\r')) version.pop_back();
    if (version.empty()) throw Error(child.string(), "--version", "printed nothing");
    return version;
}

DropRun run_in_child(const std::filesystem::path& child, const DropProblem& problem)
{
    const ChildFiles files;
    write_drop_problem(files.problem, problem);
    run_child({child.string(), files.problem.string(), files.run.string()});
    return read_drop_run(files.run);
}

// $MEKO_BENCH_BOX2D_V3 when set (it must name a file), else the executable next to meko when this
// meko was configured with MEKO_BOX2D_V3_DIR (a stale one from an earlier configuration is ignored).
std::optional<std::filesystem::path> find_child(const std::filesystem::path& bin)
{
    const char* named = std::getenv(box2d_v3::executable_variable);
    if (named != nullptr && *named != '\0') {
        if (!std::filesystem::is_regular_file(named))
            throw Error(box2d_v3::executable_variable, named, "not a file (unset it to look next to meko)");
        return std::filesystem::path(named);
    }
#if MEKO_BENCH_HAVE_BOX2D_V3
    const auto beside = bin / box2d_v3::executable;
    if (std::filesystem::is_regular_file(beside)) return beside;
    std::cerr << "[bench] peers: box2d-v3 skipped, " << beside.string()
              << " is not built (cmake --build ... --target " << box2d_v3::executable << ")\n";
#else
    (void)bin;
#endif
    return std::nullopt;
}

} // namespace

std::optional<PeerEngine> box2d_v3_engine(const std::filesystem::path& bin)
{
    const std::optional<std::filesystem::path> child = find_child(bin);
    if (!child) return std::nullopt;
    PeerEngine engine{"box2d-v3", child_version(*child),
                      [path = *child](const DropProblem& problem) { return run_in_child(path, problem); }};
    engine.frame_step = true; // Box2D v3 steps at the frame and sub-steps inside
    engine.substeps = box2d_v3::substeps;
    engine.sleeping = box2d_v3::sleeping;
    return engine;
}

} // namespace meko::bench
