#pragma once

// What sleeping keeps (world_sleep.cpp): per body, whether it sleeps, how long it has been slow and
// its island; the awake particles in chunks for the passes that skip sleepers.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace meko {

struct ParticleRange {
    std::uint32_t begin = 0, end = 0;
};

struct SleepState {
    std::vector<std::uint8_t> asleep;        // per body
    std::vector<double> timer;               // per body: how long it has been slow (s)
    std::vector<std::uint32_t> island;       // per body: union-find parent this step, island id asleep
    std::vector<ParticleRange> awake_ranges; // awake particles, in chunks of at most a grain
    std::size_t sleeping = 0;                // bodies asleep
    bool awake_ranges_stale = true;

    // Each per-body array with the value a new body starts with: sized and erased from this list.
    template <class Visit>
    void per_body(Visit&& visit)
    {
        visit(asleep, std::uint8_t{0});
        visit(timer, 0.0);
        visit(island, std::uint32_t{0});
    }
};

} // namespace meko
