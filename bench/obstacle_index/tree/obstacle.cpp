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
    build_grid();
    return first;
}

std::uint32_t Obstacles::build_node(std::uint32_t first, std::uint32_t count, std::vector<double>& centres)
{
    const std::uint32_t index = static_cast<std::uint32_t>(mNodes.size());
    mNodes.push_back({});
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
    double clo_x = 1e300, clo_y = 1e300, chi_x = -1e300, chi_y = -1e300;
    for (std::uint32_t i = first; i < first + count; ++i) {
        const double* b = &mBoxes[4 * mOrder[i]];
        lo_x = std::min(lo_x, b[0]);
        lo_y = std::min(lo_y, b[1]);
        hi_x = std::max(hi_x, b[2]);
        hi_y = std::max(hi_y, b[3]);
        const double cx = centres[2 * mOrder[i]], cy = centres[2 * mOrder[i] + 1];
        clo_x = std::min(clo_x, cx);
        clo_y = std::min(clo_y, cy);
        chi_x = std::max(chi_x, cx);
        chi_y = std::max(chi_y, cy);
    }
    if (count <= 4) {
        mNodes[index] = {lo_x, lo_y, hi_x, hi_y, first, count};
        return index;
    }
    const int axis = (chi_x - clo_x) >= (chi_y - clo_y) ? 0 : 1;
    const std::uint32_t half = count / 2;
    std::nth_element(
        mOrder.begin() + first, mOrder.begin() + first + half, mOrder.begin() + first + count,
        [&](std::uint32_t p, std::uint32_t q) { return centres[2 * p + axis] < centres[2 * q + axis]; });
    build_node(first, half, centres);
    const std::uint32_t right = build_node(first + half, count - half, centres);
    mNodes[index] = {lo_x, lo_y, hi_x, hi_y, right, 0};
    return index;
}

void Obstacles::build_grid()
{
    mNodes.clear();
    const std::size_t n = mSegments.size();
    mOrder.resize(n);
    std::vector<double> centres(2 * n);
    for (std::size_t k = 0; k < n; ++k) {
        mOrder[k] = static_cast<std::uint32_t>(k);
        centres[2 * k] = 0.5 * (mBoxes[4 * k] + mBoxes[4 * k + 2]);
        centres[2 * k + 1] = 0.5 * (mBoxes[4 * k + 1] + mBoxes[4 * k + 3]);
    }
    if (n > 0) build_node(0, static_cast<std::uint32_t>(n), centres);
}

} // namespace meko
