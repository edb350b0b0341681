#pragma once

// What holds bodies (joint.hpp): attachments, pins, and the bodies that tear or yield, with the ids
// of attachments and pins and what the last step broke or tore. Particle indices are world indices
// and bodies positions in mBodies, moved down by destroy_body like every other stage's.

#include <array>
#include <cstdint>
#include <vector>

#include "meko/joint.hpp"
#include "meko/vec2.hpp"
#include "world/id_slots.hpp"

namespace meko {

// One end: up to three particles with weights (a particle: one, weight 1; a triangle point: three),
// or none: the fixed world point.
struct JointEnd {
    std::array<std::uint32_t, 3> particle{};
    std::array<double, 3> weight{};
    std::uint32_t count = 0;          // 0: world point
    std::uint32_t body = 0xffffffffu; // position in mBodies, when count > 0
    Vec2 point;                       // world point (m), when count == 0
};

struct Attachment {
    AttachmentId id;
    JointEnd a, b;
    AttachmentKind kind = AttachmentKind::spring;
    double rest = 0.0, stiffness = 0.0, damping = 0.0;
    double max_force = 0.0;
    bool capped = false; // a drag: the force is capped at max_force, never broken
    double force = 0.0;  // magnitude at the end of the last step (N)
};

struct Pin {
    PinId id;
    std::uint32_t particle = 0; // world index
    std::uint32_t body = 0;     // position in mBodies
    Vec2 from, to;              // target at the start of the next step and at its end
    Vec2 target, velocity;      // this substep's target and the velocity that reaches it
};

// A body that tears or yields, and (plastic) where its springs' original rest lengths are kept.
struct PlasticBody {
    std::uint32_t body = 0;
    std::uint32_t first_rest = 0;  // its springs' original rest lengths in JointState::original_rest
    std::uint32_t first_shape = 0; // its shape matching rest offsets at add time (shape_rest0), if matched
    double original_area = 0.0;    // rest area when added (m^2)
};

struct JointState {
    std::vector<Attachment> attachments;
    IdSlots attachment_slots;
    std::vector<Pin> pins;
    IdSlots pin_slots;
    std::vector<std::uint32_t> tearing_bodies; // bodies with tear_strain > 0, in body order
    std::vector<PlasticBody> plastic_bodies;   // bodies with plasticity, in body order
    std::vector<double> original_rest;         // per spring of the plastic bodies
    std::vector<double> shape_rest0_x, shape_rest0_y;
    std::vector<AttachmentBreak> broken;
    std::vector<TornSpring> torn;
    std::vector<std::uint32_t> torn_scratch; // springs of one body torn in a step
    std::vector<std::uint8_t> hull_spring_scratch;
    std::uint64_t topology_version = 0;
    std::uint64_t rest_version = 0;
    // implicit-euler: bodies joined by attachments, solved together (groups of positions in mBodies).
    std::vector<std::uint32_t> group_bodies;      // bodies, group after group
    std::vector<std::uint32_t> group_start;       // group g: group_bodies[group_start[g], group_start[g + 1])
    std::vector<std::uint32_t> group_of;          // per body: its group
    std::vector<std::uint32_t> group_attachments; // attachments by group, starts in attachment_start
    std::vector<std::uint32_t> attachment_start;
    std::vector<std::uint32_t> group_number, group_next; // scratch of the grouping
    bool groups_stale = true;
    std::vector<double> implicit_blocks; // implicit-euler: 4 per attachment

    // Attachments or pins: forces and kinematics inside the integrators.
    bool any() const { return !attachments.empty() || !pins.empty(); }
    // Anything to do after an integrator step.
    bool active() const { return any() || !tearing_bodies.empty() || !plastic_bodies.empty(); }
};

} // namespace meko
