#pragma once

// World's queries on its state (world.hpp documents them; docs/runtime.md gives the rules): points,
// boxes and the nearest particle in point_queries.cpp, rays in ray_cast.cpp, forwarded to by
// world_queries_api.cpp.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "meko/query.hpp"
#include "meko/world.hpp"
#include "world/obstacle_entries.hpp"

namespace meko {

class WorldState;

std::size_t find_point_hits(const WorldState& world, Vec2 point, std::span<PointHit> out,
                            const QueryFilter& filter);
std::size_t find_box_hits(const WorldState& world, const Box& box, std::span<BodyHit> out,
                          const QueryFilter& filter);
std::optional<RayHit> first_ray_hit(const WorldState& world, Vec2 from, Vec2 to, const QueryFilter& filter);
std::size_t all_ray_hits(const WorldState& world, Vec2 from, Vec2 to, std::vector<RayHit>& out,
                         const QueryFilter& filter);
std::optional<ParticleHit> nearest_particle(const WorldState& world, Vec2 point, double max_distance,
                                            const QueryFilter& filter);

// The filter rule (query.hpp): both ways round, and sensors only when the query wants them.
inline bool filter_sees(const QueryFilter& filter, std::uint32_t category, std::uint32_t mask)
{
    return (category & filter.mask) != 0 && (filter.category & mask) != 0;
}
inline bool body_seen(const Body& body, const QueryFilter& filter)
{
    return filter_sees(filter, body.category, body.mask) && (filter.sensors || !body.sensor);
}
inline bool obstacle_seen(const ObstacleEntry& entry, const QueryFilter& filter)
{
    return filter.obstacles && !entry.sensor && filter_sees(filter, entry.category, entry.mask);
}

} // namespace meko
