#pragma once

// The world's obstacles as the game named them (world_obstacles.cpp): one entry per polyline, in
// the order added, with its id, filter and user data. A solid polyline's segments are in Obstacles
// (the contact passes' geometry); a sensor's points are kept here, for the sensor pass only.

#include <cstdint>
#include <vector>

#include "meko/obstacle.hpp"
#include "meko/world.hpp"

namespace meko {

struct ObstacleEntry {
    ObstacleId id;
    bool sensor = false;
    std::uint32_t category = default_category, mask = default_mask;
    std::uint64_t user_data = 0;
};

// A sensor polyline: its points, whether it closes (its inside counts) and its box.
struct SensorObstacle {
    ObstacleId id;
    std::vector<Vec2> points;
    bool closed = false;
    Box box;
};

struct ObstacleEntries {
    std::vector<ObstacleEntry> entries; // every obstacle, in the order added
    std::vector<ObstacleId> solid;      // per Obstacles polyline: its id
    std::vector<SensorObstacle> sensors;
};

} // namespace meko
