#pragma once

#include <filesystem>

#include "bench_drop_problem.hpp"

// A peer engine that runs in a child process: the drop problem goes to it in a file and its run
// comes back in another. Box2D v3 is such a peer: its headers and CMake target clash with Debian's
// Box2D 2.4, which `meko` links, so it is built into its own executable, `meko-bench-box2d-v3`
// (bench/peers/box2d_v3/), run as `meko-bench-box2d-v3 PROBLEM_FILE RUN_FILE`. This header and its
// source are compiled into both `meko` and that executable, so the two sides share one reader and one
// writer of each file.
//
// Both files are text, one item per line: a keyword and its values separated by single spaces.
// Numbers are written in the shortest form that reads back to the same double (std::to_chars);
// non-finite values are written "nan", "inf" or "-inf". A point is a line "X Y". Problem file:
//
//   meko-drop-problem 1
//   gravity X Y                   m/s^2
//   step_dt SECONDS               one engine step
//   steps COUNT                   engine steps to run
//   friction VALUE
//   restitution VALUE
//   particle_radius METRES        the circle per particle
//   body_contact 0|1              bodies collide with each other
//   body_origins COUNT            then COUNT points: each body's starting centre of mass
//   terrain COUNT                 then COUNT points: the ground polyline
//   obstacles COUNT               then COUNT polylines, each a line "polyline COUNT" and its points
//   body BYTES                    then a newline and BYTES bytes: the body asset as a binary .meko
//                                 image (meko::encode_asset_binary), the end of the file
//
// Run file:
//
//   meko-drop-run 1
//   wall_seconds SECONDS          the stepping loop alone
//   positions COUNT               then COUNT points: final particle positions, body by body
//
// A file that does not read throws meko::Error naming the file and the line:
// "<file>: line 4: expected 'steps COUNT', found 'step 360'".

namespace meko::bench {

// How the Box2D v3 peer runs, shared by its executable and the suite that records it.
namespace box2d_v3 {
inline constexpr const char* executable = "meko-bench-box2d-v3";
// Environment variable naming the executable; when unset, it is looked for next to `meko`.
inline constexpr const char* executable_variable = "MEKO_BENCH_BOX2D_V3";
inline constexpr int substeps = 4;     // b2World_Step's sub-steps per step: Box2D v3's default
inline constexpr bool sleeping = true; // Box2D v3's default (b2WorldDef::enableSleep), kept
} // namespace box2d_v3

// Writes the problem file atomically.
void write_drop_problem(const std::filesystem::path& path, const DropProblem& problem);
// Reads a problem file; throws meko::Error naming the file and line when it does not read.
DropProblem read_drop_problem(const std::filesystem::path& path);

// Writes the run file atomically.
void write_drop_run(const std::filesystem::path& path, const DropRun& run);
// Reads a run file; throws meko::Error naming the file and line when it does not read.
DropRun read_drop_run(const std::filesystem::path& path);

} // namespace meko::bench
