// Body ids: a slot table from ids to positions in mBodies, with a generation per slot so that an id
// kept past destroy_body() is told apart from the slot's next body.

#include <string>

#include "meko/error.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

std::string id_text(BodyId id)
{
    return "body id (slot " + std::to_string(id.slot) + ", generation " + std::to_string(id.generation) +
           ", world " + std::to_string(id.world) + ")";
}

} // namespace

bool WorldState::is_valid(BodyId id) const
{
    return id.world == mWorldNumber && mBodySlots.holds(id.slot, id.generation);
}

std::uint32_t WorldState::index_of(BodyId id) const
{
    if (is_valid(id)) return mBodySlots.index[id.slot];
    const char* problem = "is not a body of this world";
    if (id.generation == 0)
        problem = "is null (no body)";
    else if (id.world != mWorldNumber)
        problem = "belongs to another world";
    else if (id.slot < mBodySlots.index.size())
        problem = "names a destroyed body";
    throw Error("world", id_text(id), problem);
}

BodyId WorldState::new_body_id(std::uint32_t index)
{
    const auto [slot, generation] = mBodySlots.take(index);
    return BodyId{slot, generation, mWorldNumber};
}

} // namespace meko
