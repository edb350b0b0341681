#pragma once

// Kill points: a process told to kill itself with SIGKILL at a chosen point of one of its atomic
// writes, so that a fault test sees exactly what a crash there leaves (the old file, the new one,
// or a temporary beside the old one) on any machine at any load, instead of guessing when to kill.
//
//   MEKO_KILL_AT=<point>[@<write>]
//
// <point> is before-temporary, mid-temporary (after the first 4 KiB chunk of a write that has more),
// before-rename or after-rename; <write> counts the process's atomic writes from 1 (default 1).
// A write of 4 KiB or less has no middle: mid-temporary does not fire on it, and the process goes on.

#include <array>
#include <string_view>

#include "meko/internal/file_io.hpp"

namespace meko::faults {

// The environment variable that the meko and meko-editor programs read.
inline constexpr const char* kill_point_variable = "MEKO_KILL_AT";

// What a kill at a point leaves beside the output: no temporary, one cut short, or a whole one.
enum class TemporaryLeft { none, cut, whole };

// Each point, with what a process killed there leaves: the contract of an atomic write.
struct KillPointInfo {
    std::string_view name;
    WriteStage stage;
    bool replaced; // the output holds the new file (otherwise still the old one, or none)
    TemporaryLeft temporary;
};

inline constexpr std::array<KillPointInfo, 4> kill_points{{
    {"before-temporary", WriteStage::before_temporary, false, TemporaryLeft::none},
    {"mid-temporary", WriteStage::temporary_growing, false, TemporaryLeft::cut},
    {"before-rename", WriteStage::before_rename, false, TemporaryLeft::whole},
    {"after-rename", WriteStage::after_rename, true, TemporaryLeft::none},
}};

struct KillPoint {
    WriteStage stage = WriteStage::before_temporary;
    int write = 1; // the process's write it applies to, from 1
};

// Parses "<point>[@<write>]"; throws meko::Error naming `source` when it is anything else.
KillPoint parse_kill_point(std::string_view text, std::string_view source);

// From now on the process kills itself (SIGKILL) at `point`.
void kill_at(const KillPoint& point);

// kill_at the point MEKO_KILL_AT names, when it is set; throws meko::Error naming the variable when
// its value is not a kill point. Called by the programs' main()s only.
void kill_at_point_from_environment();

} // namespace meko::faults
