#pragma once

#include <cstdint>

namespace meko {

// Handle of a body: a slot in its world's table, the slot's generation when the body was added, and
// the world's own number (Box2D v3's model). destroy_body() ends the generation, so an id kept after
// it is recognised as stale, and an id from another world as foreign; both make the world throw
// meko::Error. BodyId{} is no body's id.
struct BodyId {
    std::uint32_t slot = 0;
    std::uint32_t generation = 0; // 0: no body (generations start at 1)
    std::uint32_t world = 0;      // 0: no world (worlds are numbered from 1)
    friend constexpr bool operator==(BodyId, BodyId) = default;
};

} // namespace meko
