#pragma once

#include <filesystem>

#include "bench_drop_problem.hpp"

// The peer engines run in child processes of their own, so that neither `meko` nor `meko-bench`
// links a peer library: the drop problem goes to the child in a file and its run comes back in
// another. Two executables, each built only when its libraries are found:
//
//   meko-bench-peers --list                    the engines it holds, one per line: "NAME VERSION"
//   meko-bench-peers ENGINE PROBLEM RUN        Chipmunk2D ("chipmunk2d") or Box2D 2.4 ("box2d")
//   meko-bench-box2d-v3 --version              e.g. "3.2.0"
//   meko-bench-box2d-v3 PROBLEM RUN            Box2D v3, whose headers and CMake target clash
//                                              with Box2D 2.4's, hence an executable of its own
//
// This header and its source are compiled into `meko-bench` and both children, so the sides share
// one reader and one writer of each file.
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
//   body_contacts COUNT           touching contacts between bodies after the last step
//   obstacle_contacts COUNT       touching contacts with the terrain and walls after the last step
//
// A file that does not read throws meko::Error naming the file and the line:
// "<file>: line 4: expected 'steps COUNT', found 'step 360'".

namespace meko::bench {

// The peer executables, looked for next to `meko-bench` unless an environment variable names one.
namespace peers_executable {
inline constexpr const char* name = "meko-bench-peers";
inline constexpr const char* variable = "MEKO_BENCH_PEERS";
} // namespace peers_executable

// How the Box2D v3 peer runs, shared by its executable and the suite that records it.
namespace box2d_v3 {
inline constexpr const char* executable = "meko-bench-box2d-v3";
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
