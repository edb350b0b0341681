// The public World's queries: each forwards to its function on the state (query/world_queries.hpp).

#include "query/world_queries.hpp"
#include "world/world_state.hpp"

namespace meko {

std::size_t World::query_point(Vec2 point, std::span<PointHit> out, const QueryFilter& filter) const
{
    return find_point_hits(*mState, point, out, filter);
}

std::size_t World::query_box(const Box& box, std::span<BodyHit> out, const QueryFilter& filter) const
{
    return find_box_hits(*mState, box, out, filter);
}

std::optional<RayHit> World::ray_cast(Vec2 from, Vec2 to, const QueryFilter& filter) const
{
    return first_ray_hit(*mState, from, to, filter);
}

std::size_t World::ray_cast_all(Vec2 from, Vec2 to, std::vector<RayHit>& out, const QueryFilter& filter) const
{
    return all_ray_hits(*mState, from, to, out, filter);
}

std::optional<ParticleHit> World::closest_particle(Vec2 point, double max_distance,
                                                   const QueryFilter& filter) const
{
    return nearest_particle(*mState, point, max_distance, filter);
}

} // namespace meko
