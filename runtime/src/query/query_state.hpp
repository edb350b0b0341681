#pragma once

// What World's queries keep (query/): the broad phase of the bodies, built on the first query after
// the world changed (a step, a body or an obstacle added or destroyed) and never by stepping, so a
// world that never queries pays nothing for it. Queries are const and may run on several threads at
// once: the first of them to find the index stale rebuilds it under the mutex; the others wait
// for it, then read it. The versions it was built for are atomics, read without the lock once built.

#include <atomic>
#include <cstdint>
#include <limits>
#include <mutex>

#include "query/body_index.hpp"

namespace meko {

struct QueryState {
    static constexpr std::uint64_t never = std::numeric_limits<std::uint64_t>::max();
    std::mutex rebuild;
    std::atomic<std::uint64_t> built_step{never};   // WorldState::mStepCount the index was built at
    std::atomic<std::uint64_t> built_layout{never}; // WorldState::mLayoutVersion it was built at
    BodyIndex index;
};

// The index for the world as it is now, rebuilt first when it is stale (query_state.cpp).
const BodyIndex& current_index(const WorldState& world);

} // namespace meko
