#pragma once

#include <optional>

#include "bench_peers.hpp"

// The peer engines linked into meko-bench-peers (main.cpp); each is empty when its library was not
// found at configure time.
namespace meko::bench {

// Chipmunk2D 7: one circle body per particle (infinite moment), a cpDampedSpring per spring.
std::optional<PeerEngine> chipmunk_engine();
// Box2D 2.4: one fixed-rotation circle body per particle, a soft b2DistanceJoint per spring.
std::optional<PeerEngine> box2d_engine();

} // namespace meko::bench
