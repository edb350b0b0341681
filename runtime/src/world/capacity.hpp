#pragma once

#include <algorithm>
#include <cstddef>

namespace meko {

// Reserves room for `size` elements, growing geometrically: adding bodies one by one stays linear.
template <class Vector>
void reserve_room(Vector& v, std::size_t size)
{
    if (v.capacity() < size) v.reserve(std::max(size, 2 * v.capacity()));
}

} // namespace meko
