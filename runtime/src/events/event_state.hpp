#pragma once

// What the event pass keeps (world_events.cpp): which pairs touched and which bodies were inside
// which sensors at the end of the last frame, this call's event lists, and the scratch the pass
// reuses, so that steady-state frames allocate nothing.

#include <cstdint>
#include <vector>

#include "meko/event.hpp"
#include "meko/world.hpp"

namespace meko {

// A body and what it touches or visits: another body (by id) or an obstacle (by id). Ordered by the
// body's slot, then bodies before obstacles, then the other's slot: a key, not the events' order.
struct EventPair {
    BodyId body;
    BodyId other;        // null for an obstacle
    ObstacleId obstacle; // null for a body
    friend bool operator==(const EventPair&, const EventPair&) = default;
};

struct EventState {
    // Some body reports contacts, or there is a sensor: the frame-end pass runs.
    bool active = false;
    std::uint64_t layout_version = ~std::uint64_t{0}; // of the world `active` was found for
    std::vector<EventPair> touching, touching_next;   // body, then a body or an obstacle
    std::vector<EventPair> inside, inside_next;       // visitor as `body`, sensor as other or obstacle
    std::vector<ContactEvent> begins, ends;
    std::vector<SensorEvent> enters, exits;
    std::vector<SleepEvent> sleep, sleep_next; // sleep_next: since the last call ended
    // The frame's scratch: every body's box (grown by its release distance), its size (the box's
    // longer side before growing) and the sweep order.
    std::vector<Box> boxes;
    std::vector<double> sizes;
    std::vector<std::uint32_t> order;
    std::vector<std::uint32_t> near_segments;
    // Velocities at the frame's start (active only), for approach speeds.
    std::vector<double> start_vx, start_vy;
};

} // namespace meko
