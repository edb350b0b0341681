#pragma once

// Marks the faces of a CGAL constrained triangulation by nesting level (CGAL 5.5 has no
// mark_domain_in_triangulation). Written against the triangulation's API only, so this header
// includes no CGAL header; it is instantiated inside the algorithm .cpp files.

#include <deque>
#include <unordered_map>

namespace meko::meshgen {

// Nesting level of every face: 0 for the infinite region, +1 across each constrained edge.
// Faces with an odd level are inside the polygon.
template <class Triangulation>
std::unordered_map<typename Triangulation::Face_handle, int> nesting_levels(const Triangulation& t)
{
    using Face = typename Triangulation::Face_handle;
    std::unordered_map<Face, int> level;
    std::deque<Face> borders{t.infinite_face()};
    int current = 0;
    while (!borders.empty()) {
        // Flood one level from each border face; constrained edges seed the next level.
        std::deque<Face> next_borders;
        while (!borders.empty()) {
            const Face start = borders.front();
            borders.pop_front();
            if (level.count(start) != 0) continue;
            std::deque<Face> queue{start};
            level[start] = current;
            while (!queue.empty()) {
                const Face f = queue.front();
                queue.pop_front();
                for (int i = 0; i < 3; ++i) {
                    const Face n = f->neighbor(i);
                    if (level.count(n) != 0) continue;
                    if (t.is_constrained(std::make_pair(f, i))) {
                        next_borders.push_back(n);
                    } else {
                        level[n] = current;
                        queue.push_back(n);
                    }
                }
            }
        }
        borders = std::move(next_borders);
        ++current;
    }
    return level;
}

} // namespace meko::meshgen
