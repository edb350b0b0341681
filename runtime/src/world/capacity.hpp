#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace meko {

// Reserves room for `size` elements, growing geometrically: adding bodies one by one stays linear.
template <class Vector>
void reserve_room(Vector& v, std::size_t size)
{
    if (v.capacity() < size) v.reserve(std::max(size, 2 * v.capacity()));
}

// Erases elements [first, first + count), `per` entries each, keeping the capacity; a vector left
// empty (an array the world's integrator or models do not use) stays empty.
template <class T>
void erase_entries(std::vector<T>& v, std::size_t first, std::size_t count, std::size_t per = 1)
{
    if (v.empty()) return;
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(per * first),
            v.begin() + static_cast<std::ptrdiff_t>(per * (first + count)));
}

} // namespace meko
