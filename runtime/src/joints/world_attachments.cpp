// Attachments and drags: checking a definition, resolving its ends to world particles and weights,
// ids with generations, and removal (joint.hpp, docs/runtime.md "Holding, joining and tearing").

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "meko/error.hpp"
#include "world/capacity.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

void check_coefficient(double value, const char* field)
{
    if (!(value >= 0.0) || !std::isfinite(value))
        throw Error("world", std::string("attachment.") + field, "must be a finite number >= 0");
}

// The weights of a triangle end: each in [0, 1] and summing to 1 (to rounding).
void check_weights(const std::array<double, 3>& w, const std::string& field)
{
    for (const double v : w) {
        if (!(v >= 0.0 && v <= 1.0)) throw Error("world", field + ".weights", "each must be in [0, 1]");
    }
    if (!(std::abs(w[0] + w[1] + w[2] - 1.0) <= 1e-9))
        throw Error("world", field + ".weights", "must sum to 1");
}

double end_mass(const WorldState& world, const JointEnd& end)
{
    return end.count == 0 ? std::numeric_limits<double>::infinity() : world.mBodies[end.body].mass;
}

} // namespace

JointEnd WorldState::joint_end(const AttachmentPoint& point, const char* name) const
{
    JointEnd end;
    const std::string field = std::string("attachment.") + name;
    if (point.body == BodyId{}) {
        if (!std::isfinite(point.point.x) || !std::isfinite(point.point.y))
            throw Error("world", field + ".point", "must be finite");
        end.point = point.point;
        return end;
    }
    end.body = index_of(point.body);
    const Body& body = mBodies[end.body];
    if (point.triangle == no_triangle) {
        if (point.particle >= body.particle_count)
            throw Error("world", field + ".particle",
                        std::to_string(point.particle) + " is out of range (the body has " +
                            std::to_string(body.particle_count) + " particles)");
        end.particle[0] = body.first_particle + point.particle;
        end.weight[0] = 1.0;
        end.count = 1;
        return end;
    }
    if (point.triangle >= body.triangle_count)
        throw Error("world", field + ".triangle",
                    std::to_string(point.triangle) + " is out of range (the body has " +
                        std::to_string(body.triangle_count) + " triangles)");
    check_weights(point.weights, field);
    const AssetTriangle& t = mTriangles[body.first_triangle + point.triangle];
    end.particle = {t.a, t.b, t.c};
    end.weight = point.weights;
    end.count = 3;
    return end;
}

Vec2 WorldState::end_position(const JointEnd& end) const
{
    if (end.count == 0) return end.point;
    Vec2 p;
    for (std::uint32_t k = 0; k < end.count; ++k)
        p += Vec2{mX[end.particle[k]], mY[end.particle[k]]} * end.weight[k];
    return p;
}

AttachmentId WorldState::add_attachment(const AttachmentDef& def)
{
    Attachment a;
    a.a = joint_end(def.a, "a");
    a.b = joint_end(def.b, "b");
    if (a.a.count == 0 && a.b.count == 0)
        throw Error("world", "attachment", "joins two world points: one end must be on a body");
    if (a.a.count == 1 && a.b.count == 1 && a.a.particle[0] == a.b.particle[0])
        throw Error("world", "attachment", "joins a particle to itself");
    if (def.kind != AttachmentKind::spring && def.kind != AttachmentKind::rope)
        throw Error("world", "attachment.kind", "must be spring or rope");
    check_coefficient(def.stiffness, "stiffness");
    check_coefficient(def.damping, "damping");
    check_coefficient(def.frequency, "frequency");
    check_coefficient(def.damping_ratio, "damping_ratio");
    if (def.rest_length) check_coefficient(*def.rest_length, "rest_length");
    if (!(def.max_force > 0.0)) throw Error("world", "attachment.max_force", "must be > 0");
    a.kind = def.kind;
    a.rest = def.rest_length.value_or(length(end_position(a.a) - end_position(a.b)));
    a.stiffness = def.stiffness;
    a.damping = def.damping;
    if (def.frequency > 0.0) { // Box2D's soft spring on the attached (reduced) mass
        const double ma = end_mass(*this, a.a), mb = end_mass(*this, a.b);
        const double mass = std::isinf(ma) ? mb : std::isinf(mb) ? ma : ma * mb / (ma + mb);
        const double omega = 2.0 * std::numbers::pi * def.frequency;
        a.stiffness = mass * omega * omega;
        a.damping = 2.0 * mass * def.damping_ratio * omega;
    }
    a.max_force = def.max_force;
    const auto [slot, generation] =
        mJoints.attachment_slots.take(static_cast<std::uint32_t>(mJoints.attachments.size()));
    a.id = AttachmentId{slot, generation, mWorldNumber};
    mJoints.attachments.push_back(a);
    mJoints.implicit_blocks.resize(4 * mJoints.attachments.size());
    reserve_room(mJoints.broken, mJoints.attachments.size()); // breaking in a step never allocates
    reserve_room(mJoints.group_attachments, mJoints.attachments.size());
    for (const JointEnd* end : {&a.a, &a.b}) {
        if (end->count > 0) wake_island(end->body);
    }
    mJoints.groups_stale = true;
    count_attachment_stiffness();
    choose_substeps();
    return a.id;
}

void WorldState::destroy_attachment(std::uint32_t index)
{
    const Attachment gone = mJoints.attachments[index];
    mJoints.attachment_slots.remove(mJoints.attachments, index);
    for (const JointEnd* end : {&gone.a, &gone.b}) {
        if (end->count > 0) wake_island(end->body);
    }
    mJoints.groups_stale = true;
    count_attachment_stiffness();
    choose_substeps();
}

bool WorldState::is_valid(AttachmentId id) const
{
    return id.world == mWorldNumber && mJoints.attachment_slots.holds(id.slot, id.generation);
}

std::uint32_t WorldState::attachment_index(AttachmentId id) const
{
    if (is_valid(id)) return mJoints.attachment_slots.index[id.slot];
    const char* problem = id.generation == 0         ? "is null (no attachment)"
                          : id.world != mWorldNumber ? "belongs to another world"
                                                     : "names a destroyed or broken attachment";
    throw Error("world",
                "attachment id (slot " + std::to_string(id.slot) + ", generation " +
                    std::to_string(id.generation) + ")",
                problem);
}

// The body's fill triangle under `point` (barycentric weights), else its particle nearest to it.
AttachmentId WorldState::add_drag(std::uint32_t index, Vec2 point, const DragDef& def)
{
    if (!std::isfinite(point.x) || !std::isfinite(point.y))
        throw Error("world", "drag.point", "must be finite");
    if (!(def.frequency > 0.0) || !std::isfinite(def.frequency))
        throw Error("world", "drag.frequency", "must be a finite number > 0");
    if (!(def.damping_ratio >= 0.0) || !std::isfinite(def.damping_ratio))
        throw Error("world", "drag.damping_ratio", "must be a finite number >= 0");
    if (!(def.max_acceleration > 0.0)) throw Error("world", "drag.max_acceleration", "must be > 0");
    const Body& body = mBodies[index];
    AttachmentDef attachment;
    attachment.a = particle_point(body.id, 0);
    double nearest = std::numeric_limits<double>::infinity();
    for (std::uint32_t p = 0; p < body.particle_count; ++p) {
        const double d = length(position(body.first_particle + p) - point);
        if (d < nearest) {
            nearest = d;
            attachment.a.particle = p;
        }
    }
    for (std::uint32_t t = 0; t < body.triangle_count; ++t) {
        const AssetTriangle& tri = mTriangles[body.first_triangle + t];
        const Vec2 a = position(tri.a), b = position(tri.b), c = position(tri.c);
        const double area = cross(b - a, c - a);
        if (!(std::abs(area) > 0.0)) continue;
        const double wa = cross(b - point, c - point) / area, wb = cross(c - point, a - point) / area;
        const double wc = 1.0 - wa - wb;
        if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
        attachment.a = triangle_point(body.id, t, {wa, wb, wc});
        break;
    }
    attachment.b = world_point(point);
    attachment.rest_length = 0.0;
    attachment.frequency = def.frequency;
    attachment.damping_ratio = def.damping_ratio;
    attachment.max_force = def.max_acceleration * body.mass;
    const AttachmentId id = add_attachment(attachment);
    Attachment& added = mJoints.attachments.back();
    added.capped = true;
    added.b.point = end_position(added.a); // the grabbed point: no jump when the drag starts
    return id;
}

void WorldState::move_drag(std::uint32_t index, Vec2 target)
{
    Attachment& drag = mJoints.attachments[index];
    if (!drag.capped) throw Error("world", "drag", "is an attachment, not a drag");
    if (!std::isfinite(target.x) || !std::isfinite(target.y))
        throw Error("world", "drag.target", "must be finite");
    drag.b.point = target;
    wake_island(drag.a.body);
    mSleep.timer[drag.a.body] = 0.0;
}

} // namespace meko
