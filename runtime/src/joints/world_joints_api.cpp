// The public World's attachments, drags and pins: each call resolves its ids and forwards to
// WorldState (joints/).

#include "meko/error.hpp"
#include "world/world_state.hpp"

namespace meko {

AttachmentId World::add_attachment(const AttachmentDef& def)
{
    return mState->add_attachment(def);
}
void World::destroy_attachment(AttachmentId attachment)
{
    mState->destroy_attachment(mState->attachment_index(attachment));
}
bool World::is_valid(AttachmentId attachment) const
{
    return mState->is_valid(attachment);
}
double World::attachment_rest_length(AttachmentId attachment) const
{
    return mState->mJoints.attachments[mState->attachment_index(attachment)].rest;
}
double World::attachment_length(AttachmentId attachment) const
{
    const Attachment& a = mState->mJoints.attachments[mState->attachment_index(attachment)];
    return length(mState->end_position(a.a) - mState->end_position(a.b));
}
double World::attachment_force(AttachmentId attachment) const
{
    return mState->mJoints.attachments[mState->attachment_index(attachment)].force;
}
Vec2 World::attachment_point(AttachmentId attachment, int end) const
{
    const Attachment& a = mState->mJoints.attachments[mState->attachment_index(attachment)];
    if (end != 0 && end != 1) throw Error("world", "attachment_point", "end must be 0 (a) or 1 (b)");
    return mState->end_position(end == 0 ? a.a : a.b);
}
std::size_t World::attachment_count() const
{
    return mState->mJoints.attachments.size();
}

AttachmentId World::add_drag(BodyId body, Vec2 point, const DragDef& def)
{
    return mState->add_drag(mState->index_of(body), point, def);
}
void World::move_drag(AttachmentId drag, Vec2 target)
{
    mState->move_drag(mState->attachment_index(drag), target);
}
void World::end_drag(AttachmentId drag)
{
    destroy_attachment(drag);
}

PinId World::add_pin(BodyId body, std::uint32_t particle)
{
    return mState->add_pin(mState->index_of(body), particle, std::nullopt);
}
PinId World::add_pin(BodyId body, std::uint32_t particle, Vec2 target)
{
    return mState->add_pin(mState->index_of(body), particle, target);
}
void World::move_pin(PinId pin, Vec2 target)
{
    mState->move_pin(mState->pin_index(pin), target);
}
Vec2 World::pin_target(PinId pin) const
{
    return mState->mJoints.pins[mState->pin_index(pin)].to;
}
void World::destroy_pin(PinId pin)
{
    mState->destroy_pin(mState->pin_index(pin));
}
bool World::is_valid(PinId pin) const
{
    return mState->is_valid(pin);
}
std::size_t World::pin_count() const
{
    return mState->mJoints.pins.size();
}

std::span<const AttachmentBreak> World::broken_attachments() const
{
    return mState->mJoints.broken;
}
std::span<const TornSpring> World::torn_springs() const
{
    return mState->mJoints.torn;
}
std::uint64_t World::topology_version() const
{
    return mState->mJoints.topology_version;
}
std::uint64_t World::rest_version() const
{
    return mState->mJoints.rest_version;
}

} // namespace meko
