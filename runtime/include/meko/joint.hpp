#pragma once

// What holds bodies (docs/runtime.md, "Holding, joining and tearing"): attachments between points of
// bodies or a fixed world point, pins that move a particle kinematically, drags that pull a body to
// the cursor, and the body settings that tear or dent it. world.hpp includes it.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>

#include "meko/body_id.hpp"
#include "meko/vec2.hpp"

namespace meko {

// Handles of an attachment (a drag is one) and of a pin: slot, generation and world, as BodyId.
// destroy_attachment() / destroy_pin() end the generation; a stale, foreign or null id makes the
// world throw meko::Error.
struct AttachmentId {
    std::uint32_t slot = 0;
    std::uint32_t generation = 0; // 0: no attachment
    std::uint32_t world = 0;
    friend constexpr bool operator==(AttachmentId, AttachmentId) = default;
};

struct PinId {
    std::uint32_t slot = 0;
    std::uint32_t generation = 0; // 0: no pin
    std::uint32_t world = 0;
    friend constexpr bool operator==(PinId, PinId) = default;
};

// Marker for AttachmentPoint::triangle: the point is one particle.
inline constexpr std::uint32_t no_triangle = 0xffffffffu;

// One end of an attachment: a particle of a body, a point inside one of its fill triangles (weights
// of the triangle's corners a, b, c, each in [0, 1], summing to 1), or, with a null body, a fixed
// world point. Particle and triangle indices are the body's own (0 = its first).
struct AttachmentPoint {
    BodyId body;                          // BodyId{}: the world point `point`
    std::uint32_t particle = 0;           // the body's particle, when triangle is no_triangle
    std::uint32_t triangle = no_triangle; // index into World::triangles(body)
    std::array<double, 3> weights{};      // barycentric weights in that triangle
    Vec2 point;                           // world point (m), when body is null
};

// The three kinds of end.
constexpr AttachmentPoint particle_point(BodyId body, std::uint32_t particle)
{
    AttachmentPoint end;
    end.body = body;
    end.particle = particle;
    return end;
}
constexpr AttachmentPoint triangle_point(BodyId body, std::uint32_t triangle, std::array<double, 3> weights)
{
    AttachmentPoint end;
    end.body = body;
    end.triangle = triangle;
    end.weights = weights;
    return end;
}
constexpr AttachmentPoint world_point(Vec2 point)
{
    AttachmentPoint end;
    end.point = point;
    return end;
}

// spring: pulls and pushes toward its rest length. rope: pulls only, while longer than its rest
// length; slack it exerts nothing, so the bodies move freely while closer.
enum class AttachmentKind : std::uint8_t { spring, rope };

// An attachment between two ends (Box2D-style definition with defaults). Its force acts along the
// line between the ends, spread over each end's particles by their weights:
//   F = -k (L - rest_length) - c (closing speed),  0 for a rope while L <= rest_length.
// Coefficients are either stiffness and damping, or (frequency > 0) Box2D's convention: the
// attached mass m (the reduced mass m_a m_b / (m_a + m_b) of the two bodies, a body's own mass
// against a world point) gives k = m (2 pi frequency)^2 and c = 2 m damping_ratio (2 pi frequency).
struct AttachmentDef {
    AttachmentPoint a;
    AttachmentPoint b;
    AttachmentKind kind = AttachmentKind::spring;
    std::optional<double> rest_length; // m, >= 0; default: the ends' distance when added
    double stiffness = 0.0;            // N/m, >= 0
    double damping = 0.0;              // N*s/m, >= 0
    double frequency = 0.0;            // Hz, >= 0; > 0 replaces stiffness and damping
    double damping_ratio = 0.0;        // >= 0, with frequency
    // The attachment breaks (is destroyed, and listed in World::broken_attachments()) in the first
    // step where its force exceeds this (N).
    double max_force = std::numeric_limits<double>::infinity();
};

constexpr AttachmentDef default_attachment_def()
{
    return AttachmentDef{};
}

// Mouse dragging (World::add_drag), as Box2D's samples drag bodies: the grabbed point follows the
// target through a soft spring of this frequency and damping ratio on the body's mass, whose force
// is capped (not broken) at max_acceleration times the body's mass.
struct DragDef {
    double frequency = 5.0;                  // Hz, > 0
    double damping_ratio = 0.7;              // >= 0
    double max_acceleration = 1000.0 * 9.81; // m/s^2, > 0 (Box2D: 1000 g)
};

constexpr DragDef default_drag_def()
{
    return DragDef{};
}

// Why an attachment left the world during a step.
struct AttachmentBreak {
    AttachmentId attachment; // stale now
    double force = 0.0;      // the force that broke it (N)
};

// An internal spring a body lost by tearing: its two particles (the body's own indices).
struct TornSpring {
    BodyId body;
    std::uint32_t i = 0, j = 0;
    double strain = 0.0; // (length - rest) / rest when it tore
};

// Plastic deformation of a body (BodyDef::plasticity), off while creep or limit is 0. A spring
// strained beyond yield_strain moves its rest length toward the length at which its strain would
// be yield_strain, at `creep` per second (creep * h of the way in a step of h, all of it at
// creep * h >= 1), never further than `limit` (a fraction) from its original rest length. What
// remembers the rest shape follows: shape matching's rest positions, the gas's rest area and the
// drawn outline's rest lengths, so a dent stays.
struct Plasticity {
    double yield_strain = 0.0; // >= 0
    double creep = 0.0;        // 1/s, >= 0; 0: not plastic
    double limit = 0.0;        // >= 0, fraction of the original rest length; 0: not plastic
};

} // namespace meko
