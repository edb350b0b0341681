#include <algorithm>
#include <cmath>
#include <string>

#include "meko/error.hpp"
#include "meko/obstacle.hpp"

namespace meko {

std::size_t Obstacles::add_polyline(std::span<const Vec2> points)
{
    if (points.size() < 2) throw Error("obstacle", "points", "a polyline needs at least 2 points");
    for (std::size_t k = 0; k < points.size(); ++k) {
        if (!std::isfinite(points[k].x) || !std::isfinite(points[k].y))
            throw Error("obstacle", "points[" + std::to_string(k) + "]", "coordinate is not finite");
    }
    const std::size_t first = mSegments.size();
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        const Vec2 a = points[k];
        const Vec2 b = points[k + 1];
        if (a == b) continue; // a zero-length segment cannot be hit before its neighbours
        mSegments.push_back({a, b});
        mBoxes.insert(mBoxes.end(),
                      {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)});
    }
    return first;
}

} // namespace meko
