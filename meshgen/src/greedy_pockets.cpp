#include "greedy_pockets.hpp"

#include <algorithm>

#include "greedy_geometry.hpp"

namespace meko::meshgen::greedy {
namespace {

// Indices of the strict convex hull's vertices (no vertex with a straight angle), ascending.
std::vector<std::uint32_t> convex_hull_vertices(std::span<const Vec2> points)
{
    std::vector<std::uint32_t> order(points.size());
    for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return points[a].x < points[b].x || (points[a].x == points[b].x && points[a].y < points[b].y);
    });
    // Andrew's monotone chain: lower hull left to right, then upper hull right to left.
    std::vector<std::uint32_t> hull;
    const auto add_chain = [&](auto first, auto last) {
        const std::size_t floor = hull.size();
        for (auto it = first; it != last; ++it) {
            while (hull.size() >= floor + 2 &&
                   orientation(points[hull[hull.size() - 2]], points[hull.back()], points[*it]) <= 0)
                hull.pop_back();
            hull.push_back(*it);
        }
        hull.pop_back(); // the chain's last point starts the other chain
    };
    add_chain(order.begin(), order.end());
    add_chain(order.rbegin(), order.rend());
    std::sort(hull.begin(), hull.end());
    return hull;
}

// Appends the pockets under the lid from polygon vertex `from` to vertex `to` (counter-clockwise
// along the polygon, at least one vertex between them).
void add_pockets_under_lid(std::span<const Vec2> polygon, std::uint32_t from, std::uint32_t to,
                           std::vector<std::vector<std::uint32_t>>& out)
{
    const auto n = static_cast<std::uint32_t>(polygon.size());
    std::vector<std::uint32_t> splits{from};
    for (std::uint32_t k = (from + 1) % n; k != to; k = (k + 1) % n)
        if (orientation(polygon[from], polygon[to], polygon[k]) == 0) splits.push_back(k);
    splits.push_back(to);
    for (std::size_t s = 0; s + 1 < splits.size(); ++s) {
        const std::uint32_t start = splits[s];
        const std::uint32_t end = splits[s + 1];
        if ((start + 1) % n == end) continue;
        // The chain start..end has the pocket on its right: walk it backwards to go counter-clockwise.
        std::vector<std::uint32_t> cycle;
        for (std::uint32_t k = end; k != start; k = (k + n - 1) % n) cycle.push_back(k);
        cycle.push_back(start);
        out.push_back(std::move(cycle));
    }
}

} // namespace

std::vector<std::vector<std::uint32_t>> pockets(std::span<const Vec2> ccw_polygon)
{
    // The convex hull's vertices appear along a simple polygon in the same cyclic order.
    const std::vector<std::uint32_t> hull = convex_hull_vertices(ccw_polygon);
    const auto n = static_cast<std::uint32_t>(ccw_polygon.size());
    std::vector<std::vector<std::uint32_t>> out;
    for (std::size_t h = 0; h < hull.size(); ++h) {
        const std::uint32_t from = hull[h];
        const std::uint32_t to = hull[(h + 1) % hull.size()];
        if ((from + 1) % n != to) add_pockets_under_lid(ccw_polygon, from, to, out);
    }
    return out;
}

} // namespace meko::meshgen::greedy
