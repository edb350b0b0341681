#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench_drop_problem.hpp"

namespace meko::bench {

// A peer physics engine the drop problem can run on.
struct PeerEngine {
    std::string name;                               // "chipmunk2d", "box2d" or "box2d-v3"
    std::string version;                            // library version as reported by the library
    std::function<DropRun(const DropProblem&)> run; // simulates the problem, timing the steps only
    bool frame_step = false; // steps at the 60 Hz frame instead of the problem's common step
    int substeps = 1;        // sub-steps the engine takes inside each of its steps
    bool sleeping = false;   // bodies at rest may fall asleep (skipped until woken)
};

// The peer engines found (may be empty), each run in its child executable (bench_peers_child.hpp):
// those of meko-bench-peers, then Box2D v3. `bin` is the folder of meko-bench, where the children
// are looked for unless $MEKO_BENCH_PEERS or $MEKO_BENCH_BOX2D_V3 names one.
std::vector<PeerEngine> available_peers(const std::filesystem::path& bin);

} // namespace meko::bench
