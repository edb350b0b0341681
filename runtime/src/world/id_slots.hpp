#pragma once

// Ids with generations (Box2D v3's model): a slot table from ids to positions in a list, with a
// generation per slot, so that an id kept past its entry's removal is told apart from the slot's
// next entry. Bodies, attachments and pins each have one.

#include <array>
#include <cstdint>
#include <vector>

namespace meko {

struct IdSlots {
    static constexpr std::uint32_t free_slot = 0xffffffffu;
    std::vector<std::uint32_t> index;      // per slot: position in the list, or free_slot
    std::vector<std::uint32_t> generation; // per slot: the generation in use, or the next one
    std::vector<std::uint32_t> free;       // free slots, reused last in first out

    // A slot for the entry at `position`; returns {slot, generation}.
    std::array<std::uint32_t, 2> take(std::uint32_t position);
    // Ends the slot's generation and frees it (never allocates).
    void release(std::uint32_t slot);
    bool holds(std::uint32_t slot, std::uint32_t gen) const
    {
        return slot < index.size() && index[slot] != free_slot && generation[slot] == gen;
    }
    // Removes list[position] (an entry with an `id` from this table) and moves the later entries'
    // positions down.
    template <class Entry>
    void remove(std::vector<Entry>& list, std::uint32_t position)
    {
        release(list[position].id.slot);
        list.erase(list.begin() + position);
        for (std::uint32_t k = position; k < list.size(); ++k) index[list[k].id.slot] = k;
    }
};

} // namespace meko
