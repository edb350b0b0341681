// Body ids: a slot table from ids to positions in mBodies, with a generation per slot so that an id
// kept past destroy_body() is told apart from the slot's next body.

#include <string>

#include "meko/error.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

constexpr std::uint32_t free_slot = 0xffffffffu; // mSlotIndex of a slot without a body

std::string id_text(BodyId id)
{
    return "body id (slot " + std::to_string(id.slot) + ", generation " + std::to_string(id.generation) +
           ", world " + std::to_string(id.world) + ")";
}

} // namespace

bool WorldState::is_valid(BodyId id) const
{
    return id.world == mWorldNumber && id.slot < mSlotIndex.size() && mSlotIndex[id.slot] != free_slot &&
           mSlotGeneration[id.slot] == id.generation;
}

std::uint32_t WorldState::index_of(BodyId id) const
{
    if (is_valid(id)) return mSlotIndex[id.slot];
    const char* problem = "is not a body of this world";
    if (id.generation == 0)
        problem = "is null (no body)";
    else if (id.world != mWorldNumber)
        problem = "belongs to another world";
    else if (id.slot < mSlotIndex.size())
        problem = "names a destroyed body";
    throw Error("world", id_text(id), problem);
}

BodyId WorldState::new_body_id(std::uint32_t index)
{
    std::uint32_t slot = 0;
    if (mFreeSlots.empty()) {
        slot = static_cast<std::uint32_t>(mSlotIndex.size());
        mSlotIndex.push_back(index);
        mSlotGeneration.push_back(1);
        if (mFreeSlots.capacity() < mSlotIndex.size())
            mFreeSlots.reserve(2 * mSlotIndex.size()); // free_body_id never allocates
    } else {
        slot = mFreeSlots.back();
        mFreeSlots.pop_back();
        mSlotIndex[slot] = index;
    }
    return BodyId{slot, mSlotGeneration[slot], mWorldNumber};
}

void WorldState::free_body_id(BodyId id)
{
    mSlotIndex[id.slot] = free_slot;
    std::uint32_t& generation = mSlotGeneration[id.slot];
    if (++generation == 0) generation = 1; // 0 is the null id's
    mFreeSlots.push_back(id.slot);
}

} // namespace meko
