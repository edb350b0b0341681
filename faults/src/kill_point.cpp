#include "meko/faults/kill_point.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <cstdlib>
#include <string>

#include "meko/error.hpp"

namespace meko::faults {
namespace {

KillPoint chosen;
std::atomic<int> writes_begun{0};
thread_local int this_write = 0; // the number of the write this thread is in

bool is_middle(const WriteProgress& progress)
{
    return progress.stage == WriteStage::temporary_growing && progress.written < progress.total;
}

void kill_if_chosen(const WriteProgress& progress)
{
    // Each write passes before_temporary first, once: that is where it gets its number (writes on
    // several threads are numbered in the order they begin).
    if (progress.stage == WriteStage::before_temporary) this_write = writes_begun.fetch_add(1) + 1;
    if (this_write != chosen.write) return;
    const bool here =
        chosen.stage == WriteStage::temporary_growing ? is_middle(progress) : progress.stage == chosen.stage;
    if (here) ::kill(::getpid(), SIGKILL);
}

std::string expected()
{
    std::string names;
    for (const KillPointInfo& point : kill_points)
        names += (names.empty() ? "" : ", ") + std::string(point.name);
    return "expected one of " + names + ", optionally followed by @N (the N-th write, from 1)";
}

} // namespace

KillPoint parse_kill_point(std::string_view text, std::string_view source)
{
    const auto bad = [&] {
        return Error(std::string(source), "", "'" + std::string(text) + "': " + expected());
    };
    const std::size_t at = text.find('@');
    const std::string_view name = text.substr(0, at);
    KillPoint point;
    bool known = false;
    for (const KillPointInfo& candidate : kill_points) {
        if (name != candidate.name) continue;
        point.stage = candidate.stage;
        known = true;
    }
    if (!known) throw bad();
    if (at == std::string_view::npos) return point;
    const std::string_view count = text.substr(at + 1);
    const auto [end, error] = std::from_chars(count.data(), count.data() + count.size(), point.write);
    if (error != std::errc() || end != count.data() + count.size() || point.write < 1) throw bad();
    return point;
}

void kill_at(const KillPoint& point)
{
    chosen = point;
    writes_begun = 0;
    set_write_observer(kill_if_chosen);
}

void kill_at_point_from_environment()
{
    const char* value = std::getenv(kill_point_variable);
    if (value != nullptr) kill_at(parse_kill_point(value, kill_point_variable));
}

} // namespace meko::faults
