#include "world/id_slots.hpp"

namespace meko {

std::array<std::uint32_t, 2> IdSlots::take(std::uint32_t position)
{
    std::uint32_t slot = 0;
    if (free.empty()) {
        slot = static_cast<std::uint32_t>(index.size());
        index.push_back(position);
        generation.push_back(1);
        if (free.capacity() < index.size()) free.reserve(2 * index.size()); // release never allocates
    } else {
        slot = free.back();
        free.pop_back();
        index[slot] = position;
    }
    return {slot, generation[slot]};
}

void IdSlots::release(std::uint32_t slot)
{
    index[slot] = free_slot;
    if (++generation[slot] == 0) generation[slot] = 1; // 0 is the null id's
    free.push_back(slot);
}

} // namespace meko
