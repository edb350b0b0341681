#pragma once

// Real child processes for the fault tests: fork + exec of a program with its output captured,
// optional limits set in the child before exec (a file-size limit, dropped privileges), optional
// environment variables (MEKO_KILL_AT: the child kills itself at a chosen point of a write), and a
// SIGKILL from outside after a delay.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "meko/internal/file_io.hpp"

namespace meko::fault_test {

namespace fs = std::filesystem;

inline std::string read_text(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// How a child ended: its exit code, or the signal that killed it.
struct ChildEnd {
    int exit_code = -1; // -1 when killed
    int signal = 0;     // 0 when it exited
    std::string err;    // what it wrote on stderr
};

// Set-up run in the child between fork and exec (async-signal-safe calls only).
using ChildSetup = std::function<void()>;

// What a child runs: its arguments, and "NAME=value" entries added to this process's environment.
struct Command {
    std::vector<std::string> argv;
    std::vector<std::string> environment = {};
};

// Pointers to the strings, ending in nullptr, as execve takes them.
inline std::vector<char*> pointers_to(const std::vector<std::string>& strings)
{
    std::vector<char*> pointers;
    for (const std::string& s : strings) pointers.push_back(const_cast<char*>(s.c_str()));
    pointers.push_back(nullptr);
    return pointers;
}

// This process's environment with `added` entries in place of any of the same name.
inline std::vector<std::string> environment_with(const std::vector<std::string>& added)
{
    std::vector<std::string> entries = added;
    for (char** entry = environ; *entry != nullptr; ++entry) {
        const std::string text = *entry;
        const std::string name = text.substr(0, text.find('='));
        bool replaced = false;
        for (const std::string& a : added) replaced = replaced || a.substr(0, a.find('=')) == name;
        if (!replaced) entries.push_back(text);
    }
    return entries;
}

// Starts `command` with stdout and stderr into files in `dir`; returns the child's pid.
inline pid_t start(const Command& command, const fs::path& dir, const ChildSetup& setup = {})
{
    const std::string out = (dir / "stdout.txt").string();
    const std::string err = (dir / "stderr.txt").string();
    const std::vector<std::string> environment = environment_with(command.environment);
    std::vector<char*> args = pointers_to(command.argv);
    std::vector<char*> variables = pointers_to(environment);
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (o < 0 || e < 0) ::_exit(126);
        ::dup2(o, 1);
        ::dup2(e, 2);
        if (setup) setup();
        ::execve(args[0], args.data(), variables.data());
        ::_exit(127);
    }
    return pid;
}

inline ChildEnd wait_for(pid_t pid, const fs::path& dir)
{
    int status = 0;
    ::waitpid(pid, &status, 0);
    ChildEnd end;
    if (WIFEXITED(status)) end.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) end.signal = WTERMSIG(status);
    end.err = read_text(dir / "stderr.txt");
    return end;
}

// Runs `command` to its end.
inline ChildEnd run(const Command& command, const fs::path& dir, const ChildSetup& setup = {})
{
    return wait_for(start(command, dir, setup), dir);
}

// Runs `command` and kills it with SIGKILL after `delay` (if it is still running then).
inline ChildEnd run_and_kill(const Command& command, const fs::path& dir, std::chrono::milliseconds delay)
{
    const pid_t pid = start(command, dir);
    std::this_thread::sleep_for(delay);
    ::kill(pid, SIGKILL);
    return wait_for(pid, dir);
}

// A full disk, as the child sees it: files may not grow beyond `bytes`, and writing past that
// fails with EFBIG instead of killing the process with SIGXFSZ.
inline ChildSetup file_size_limit(rlim_t bytes)
{
    return [bytes] {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{bytes, bytes};
        ::setrlimit(RLIMIT_FSIZE, &limit);
    };
}

// The child runs as an unprivileged user, so that permission bits apply to it (root ignores them).
inline ChildSetup unprivileged()
{
    return [] {
        if (::geteuid() != 0) return;
        if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(125);
    };
}

// Lines of a text (a last line without a newline counts).
inline std::size_t line_count(const std::string& text)
{
    std::size_t lines = 0;
    for (char c : text) lines += c == '\n';
    return lines + (!text.empty() && text.back() != '\n');
}

// Whether `name` is one of write_file_atomically's temporaries (".<name>.<16 hex>.tmp").
inline bool is_temporary(const fs::path& file)
{
    const std::string name = file.filename().string();
    return name.size() > 22 && name.front() == '.' && name.ends_with(".tmp");
}

// A scratch folder for one test, readable and writable by anyone (an unprivileged child writes
// its output files there).
inline fs::path scratch(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("meko_faults_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::permissions(dir, fs::perms::all);
    return dir;
}

} // namespace meko::fault_test
