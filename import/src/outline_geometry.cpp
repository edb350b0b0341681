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

void sort_chosen_first(std::vector<Outline>& outlines, double row)
{
    sort_largest_first(outlines);
    if (outlines.size() < 2) return;
    const double largest = std::abs(signed_area(outlines.front()));
    std::size_t equal = 1;
    while (equal < outlines.size() &&
           std::abs(signed_area(outlines[equal])) >= (1.0 - equal_area_share) * largest)
        ++equal;
    if (equal == 1) return;
    std::vector<std::array<Vec2, 2>> boxes;
    for (std::size_t i = 0; i < equal; ++i)
        boxes.push_back(bounds_of(std::span<const Outline>(&outlines[i], 1)));
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& box : boxes) top = std::max(top, box[1].y);
    std::size_t chosen = equal;
    for (std::size_t i = 0; i < equal; ++i)
        if (boxes[i][1].y >= top - row && (chosen == equal || boxes[i][0].x < boxes[chosen][0].x)) chosen = i;
    std::rotate(outlines.begin(), outlines.begin() + static_cast<std::ptrdiff_t>(chosen),
                outlines.begin() + static_cast<std::ptrdiff_t>(chosen) + 1);
}

} // namespace meko::import
