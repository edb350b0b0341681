#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench_drop_problem.hpp"

namespace meko::bench {

// A peer physics engine the drop problem can run on (built only when its library is found).
struct PeerEngine {
    std::string name;                               // "chipmunk2d", "box2d" or "box2d-v3"
    std::string version;                            // library version as reported by the library
    std::function<DropRun(const DropProblem&)> run; // simulates the problem, timing the steps only
    bool frame_step = false; // steps at the 60 Hz frame instead of the problem's common step
    int substeps = 1;        // sub-steps the engine takes inside each of its steps
    bool sleeping = false;   // bodies at rest may fall asleep (skipped until woken)
};

// The peer engines this meko can run (may be empty); `bin` is the folder of the meko executable,
// where peers built into their own executables are looked for.
std::vector<PeerEngine> available_peers(const std::filesystem::path& bin);

// Chipmunk2D 7: one circle body per particle (infinite moment), a cpDampedSpring per spring.
std::optional<PeerEngine> chipmunk_engine();
// Box2D 2.4: one fixed-rotation circle body per particle, a soft b2DistanceJoint per spring.
std::optional<PeerEngine> box2d_engine();
// Box2D v3, run in its own executable (bench/peers/box2d_v3/): $MEKO_BENCH_BOX2D_V3, else
// meko-bench-box2d-v3 in `bin` when meko was configured with MEKO_BOX2D_V3_DIR. Empty when neither.
std::optional<PeerEngine> box2d_v3_engine(const std::filesystem::path& bin);

} // namespace meko::bench
