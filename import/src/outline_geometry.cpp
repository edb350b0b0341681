#include "outline_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meko::import {

double signed_area(std::span<const Vec2> outline)
{
    double twice = 0.0;
    for (std::size_t i = 0, n = outline.size(); i < n; ++i) {
        const Vec2 a = outline[i];
        const Vec2 b = outline[(i + 1) % n];
        twice += a.x * b.y - b.x * a.y;
    }
    return 0.5 * twice;
}

std::array<Vec2, 2> bounds_of(std::span<const Outline> outlines)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec2 lo{inf, inf};
    Vec2 hi{-inf, -inf};
    for (const Outline& outline : outlines)
        for (const Vec2 p : outline) {
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
        }
    if (lo.x > hi.x) return {Vec2{}, Vec2{}};
    return {lo, hi};
}

Outline without_repeats(Outline outline, double epsilon)
{
    Outline kept;
    kept.reserve(outline.size());
    for (const Vec2 p : outline)
        if (kept.empty() || std::hypot(p.x - kept.back().x, p.y - kept.back().y) > epsilon) kept.push_back(p);
    while (kept.size() > 1 &&
           std::hypot(kept.front().x - kept.back().x, kept.front().y - kept.back().y) <= epsilon)
        kept.pop_back();
    return kept;
}

void sort_largest_first(std::vector<Outline>& outlines)
{
    std::stable_sort(outlines.begin(), outlines.end(), [](const Outline& a, const Outline& b) {
        return std::abs(signed_area(a)) > std::abs(signed_area(b));
    });
}

} // namespace meko::import
