#pragma once

// What body contact keeps (world_body_contacts.cpp, world_bodies_apart.cpp), sized when bodies and
// obstacles are added: this step's hull edges, boxes, pairs and contacts, the sweep order, and the
// rooms that let bodies far apart skip the pair search.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "meko/world.hpp"

namespace meko {

// One contact: a hull particle (or an obstacle corner) against a hull edge a -> b of a body.
struct EdgeContact {
    static constexpr std::uint32_t no_particle = 0xffffffffu;
    std::uint32_t particle = 0; // world particle index, or no_particle for an obstacle corner
    std::uint32_t a = 0, b = 0; // the edge's particles, in the other body's hull order
    // Bodies of the particle and of the edge. For an obstacle corner particle_body is 0 for a static
    // one, 1 + its index in KinematicState::corner_start / corner_end for a kinematic one.
    std::uint32_t particle_body = 0, edge_body = 0;
    Vec2 corner;         // the obstacle corner (particle == no_particle)
    Vec2 normal;         // outward normal of the edge at the velocity solve
    double s = 0.0;      // where along the edge (0 at a, 1 at b)
    double budget = 0.0; // how far projection may still separate it this step (m)
    double mass = 0.0;   // effective mass of the contact along the normal (kg)
    double target = 0.0; // normal relative speed wanted after the solve (restitution)
    double normal_impulse = 0.0, tangent_impulse = 0.0; // accumulated (N s)
};

// A hull edge a -> b over this step (positions at its start and end, the body's inside on its
// left: a mirrored hull's edges are reversed).
struct HullEdge {
    Vec2 a0, a1, b0, b1;
    std::uint32_t a = 0, b = 0;
};

// The same edges' boxes and end positions as separate arrays, like the hull: the tests every
// candidate edge gets run over them without branches.
struct HullEdgeArrays {
    std::vector<double> min_x, min_y, max_x, max_y; // box of the edge's four positions
    std::vector<double> end_ax, end_ay, end_bx, end_by;
};

// The obstacle segments touching a box around a body.
struct ObstaclesAround {
    static constexpr std::uint32_t capacity = 15, too_many = 0xffffffffu;
    Box box;
    std::uint32_t count = 0; // or too_many
    std::uint32_t segments[capacity];
};

struct ContactChunk { // where one chunk of detection left its contacts
    unsigned worker = 0;
    std::size_t begin = 0, end = 0;
};

struct BodyContactState {
    std::vector<HullEdge> hull_edges; // this step's hull edges, like the hull
    HullEdgeArrays hull_edge_arrays;
    std::vector<std::uint8_t> needs_edges;         // per body: in a pair or near an obstacle corner
    std::vector<ObstaclesAround> obstacles_around; // per body
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs; // bodies whose boxes overlap this step
    std::vector<std::vector<EdgeContact>> worker_contacts;      // detection output per worker
    std::vector<ContactChunk> chunks;
    std::vector<Box> boxes;           // per body: swept box over the step, grown by the reach
    std::vector<Box> end_boxes;       // per body: box at the end of the step, grown by the reach
    std::vector<std::int8_t> turn;    // per body: hull runs +1 counter-clockwise, -1 mirrored, 0 flat
    std::vector<std::uint32_t> order; // bodies sorted by box min x, then index (sweep and prune)
    // Bodies apart (world_bodies_apart.cpp): while `apart`, each body's boxes (grown by the reach)
    // stay inside its room, and no two rooms overlap. room_slack: how much farther (m) its particles
    // may drift in x or y and stay inside (0 when unknown). apart_retry_step: the first step to try
    // again after bodies were found too close for rooms.
    bool apart = false;
    std::vector<Box> room;
    std::vector<double> room_slack;
    std::uint64_t apart_retry_step = 0;
    std::vector<EdgeContact> contacts; // this step's contacts
    std::vector<std::uint8_t> pinned;  // per particle: may not move for contact (an obstacle blocks it)
    std::vector<Vec2> corners;         // obstacle segment end points, sorted by x
    double reach = 0.0;                // resting-contact distance of body contact (m)

    template <class Visit>
    void per_body(Visit&& visit)
    {
        visit(needs_edges, std::uint8_t{0});
        visit(obstacles_around, ObstaclesAround{});
        visit(boxes, Box{});
        visit(end_boxes, Box{});
        visit(turn, std::int8_t{1});
        visit(room, Box{});
        visit(room_slack, 0.0);
    }
    template <class Visit>
    void per_particle(Visit&& visit)
    {
        visit(pinned, std::uint8_t{0});
    }
    template <class Visit>
    void per_hull(Visit&& visit)
    {
        visit(hull_edges, HullEdge{});
        HullEdgeArrays& e = hull_edge_arrays;
        for (std::vector<double>* v :
             {&e.min_x, &e.min_y, &e.max_x, &e.max_y, &e.end_ax, &e.end_ay, &e.end_bx, &e.end_by})
            visit(*v, 0.0);
    }
};

} // namespace meko
