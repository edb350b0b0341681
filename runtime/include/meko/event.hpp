#pragma once

// What happened during a step, as World lists it after each step()/advance()/update() call (Box2D
// v3's model: events are pulled after the step, never called back inside it). Every list is valid
// until the next call that steps; each is in a defined order, the same for any worker count.

#include <cstdint>

#include "meko/body_id.hpp"
#include "meko/obstacle.hpp"
#include "meko/vec2.hpp"

namespace meko {

// Two bodies, or a body and a solid obstacle polyline, began or ended touching, judged at the end
// of each frame (a fixed step): they begin when their hull polygons (the obstacle's segments) come
// within the contact distance of each other (ContactModel::resting_distance, at least 1 um between
// bodies) or share a point, and end when they are farther apart than 1% of the smaller one's size
// (so that a body settling on the floor does not end and begin its contact at every hop). Reported
// for bodies with BodyDef::contact_events (a pair when either has it), between bodies whose filters
// let them collide. A contact held by bodies that are all asleep stays begun.
struct ContactEvent {
    BodyId body;                       // the body with the lower position in World::bodies()
    BodyId other;                      // the second body, or null for an obstacle
    ObstacleId obstacle;               // the obstacle, or null for a body
    Vec2 point;                        // begin: the nearest points' midpoint (m)
    Vec2 normal;                       // begin: unit, from `other` (or the obstacle) toward `body`
    double approach_speed = 0.0;       // begin: closing speed along the normal before the step (m/s)
    std::uint64_t user_data = 0;       // body's
    std::uint64_t other_user_data = 0; // other's or the obstacle's
};

// A body entered or left a sensor (a sensor body's hull, or a sensor obstacle: a closed polyline's
// inside and its segments, an open one's segments): they share a point, or stopped sharing one.
struct SensorEvent {
    BodyId sensor_body;         // the sensor, when it is a body (else null)
    ObstacleId sensor_obstacle; // the sensor, when it is an obstacle (else null)
    BodyId visitor;             // the body that entered or left
    std::uint64_t sensor_user_data = 0;
    std::uint64_t visitor_user_data = 0;
};

// A body fell asleep or woke.
struct SleepEvent {
    BodyId body;
    bool asleep = false; // true: fell asleep; false: woke
    std::uint64_t user_data = 0;
};

} // namespace meko
