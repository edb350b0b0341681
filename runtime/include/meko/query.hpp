#pragma once

// What World's queries take and give back (Box2D v3's model: queries read the world between steps,
// through its broad phases, and never call back into it).

#include <cstdint>

#include "meko/body_id.hpp"
#include "meko/obstacle.hpp"
#include "meko/vec2.hpp"
#include "meko/world_def.hpp"

namespace meko {

// Which bodies and obstacles a query sees, with the bodies' filter rule (world_def.hpp): a body (or
// an obstacle, ObstacleDef::category and mask) is seen when (its category & mask) != 0 and
// (category & its mask) != 0. Sensors are seen unless `sensors` is false.
struct QueryFilter {
    std::uint32_t category = default_category; // what the query is
    std::uint32_t mask = default_mask;         // what it looks for
    bool obstacles = true;                     // ray casts: whether solid obstacles stop the ray
    bool sensors = true;                       // whether sensor bodies are seen
};

constexpr QueryFilter default_query_filter()
{
    return QueryFilter{};
}

// A body a query found.
struct BodyHit {
    BodyId body;
    std::uint64_t user_data = 0; // the body's (BodyDef::user_data)
};

// A body whose hull contains the point (query_point), and the fill triangle that does.
struct PointHit {
    static constexpr std::uint32_t no_triangle = 0xffffffffu;
    BodyId body;
    std::uint64_t user_data = 0;
    // Index in World::triangles(body) of the first fill triangle containing the point (closed, either
    // winding), or no_triangle when none does (a folded body); weights of its three corners, summing
    // to 1 (the point is sum weights[k] * corner k).
    std::uint32_t triangle = no_triangle;
    double weights[3] = {0.0, 0.0, 0.0};
};

// Where a ray (a segment from `from` to `to`) first touches a body's hull or a solid obstacle.
struct RayHit {
    static constexpr std::uint32_t none = 0xffffffffu;
    Vec2 point;                     // from + fraction * (to - from) (m)
    Vec2 normal;                    // unit normal of the edge or segment hit, facing the ray's start
    double fraction = 0.0;          // in [0, 1]
    BodyId body;                    // the body hit, or null for an obstacle
    std::uint32_t hull_edge = none; // the body's hull edge: hull(body)[e] -> hull(body)[e + 1]
    ObstacleId obstacle;            // the obstacle hit, or null for a body
    std::uint32_t segment = none;   // index in World::obstacles().segments()
    std::uint64_t user_data = 0;    // the body's or the obstacle's
};

// The particle nearest a point (closest_particle).
struct ParticleHit {
    BodyId body;
    std::uint32_t particle = 0; // the body's own index (world index: Body::first_particle + particle)
    Vec2 position;              // where it is (m)
    double distance = 0.0;      // from the point (m)
    std::uint64_t user_data = 0;
};

} // namespace meko
