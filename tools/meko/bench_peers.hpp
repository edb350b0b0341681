#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench_drop_problem.hpp"

namespace meko::bench {

// A peer physics engine the drop problem can run on (built only when its Debian package is found).
struct PeerEngine {
    std::string name;                           // "chipmunk2d" or "box2d"
    std::string version;                        // library version as reported by its headers
    DropRun (*run)(const DropProblem& problem); // simulates the problem, timing the steps only
};

// The peer engines compiled into this meko (may be empty).
std::vector<PeerEngine> available_peers();

// Chipmunk2D 7: one circle body per particle (infinite moment), a cpDampedSpring per spring.
std::optional<PeerEngine> chipmunk_engine();
// Box2D 2.4: one fixed-rotation circle body per particle, a soft b2DistanceJoint per spring.
std::optional<PeerEngine> box2d_engine();

} // namespace meko::bench
