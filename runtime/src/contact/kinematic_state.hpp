#pragma once

// Kinematic obstacles (world_kinematic.cpp): the polylines the game moves, where they are and how
// they move, and the moving segments of the substep being stepped.

#include <cstdint>
#include <vector>

#include "meko/internal/moving_collision.hpp"
#include "meko/obstacle.hpp"

namespace meko {

struct KinematicPolyline {
    ObstacleId id;
    std::uint32_t polyline = 0;         // its polyline in Obstacles
    std::vector<Vec2> local;            // its points in its own frame, repeats dropped
    std::vector<std::uint32_t> corners; // the points of `local` that are corners (body contact's)
    ObstaclePlacement placement;        // now: where the last step left it
    // set_obstacle_transform: from where (the placement when it was called) to where, reached at the
    // end of the next step (travel 1); velocity mode otherwise.
    ObstaclePlacement from, to;
    bool pending = false;
    Vec2 velocity;
    double angular_velocity = 0.0;
};

struct KinematicState {
    std::vector<KinematicPolyline> polylines;
    MovingObstacles moving;          // this substep's segments (those of every kinematic polyline)
    std::vector<Segment> start, end; // scratch: one polyline's segments at both ends of the substep
    // This substep's corners of every kinematic polyline, at its start and end, for body contact.
    std::vector<Vec2> corner_start, corner_end;
    bool empty() const { return polylines.empty(); }
};

} // namespace meko
