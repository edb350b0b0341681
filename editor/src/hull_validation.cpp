#include "hull_validation.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace meko::editor {
namespace {

int orientation(Vec2 a, Vec2 b, Vec2 c)
{
    const double d = cross(b - a, c - a);
    return d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
}

bool onSegment(Vec2 a, Vec2 b, Vec2 p)
{
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}

// Closed-segment intersection (touching counts), by orientation signs.
bool segmentsMeet(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    const int o1 = orientation(a, b, c);
    const int o2 = orientation(a, b, d);
    const int o3 = orientation(c, d, a);
    const int o4 = orientation(c, d, b);
    if (o1 != o2 && o3 != o4) return true;
    return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
           (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

double extent(std::span<const Vec2> points)
{
    double size = 0.0;
    for (Vec2 p : points) size = std::max({size, std::abs(p.x), std::abs(p.y)});
    return size;
}

} // namespace

std::vector<int> offendingEdges(std::span<const Vec2> points, bool closed)
{
    const int n = static_cast<int>(points.size());
    const int edgeCount = closed ? n : n - 1;
    if (edgeCount < 1) return {};
    // Near-duplicate vertices make a zero-length edge; the tolerance scales with the drawing.
    const double tiny = 1e-9 * std::max(1.0, extent(points));
    auto at = [&](int k) { return points[static_cast<std::size_t>(k % n)]; };
    std::set<int> bad;
    for (int e = 0; e < edgeCount; ++e)
        if (length(at(e + 1) - at(e)) <= tiny) bad.insert(e);
    for (int e = 0; e < edgeCount; ++e) {
        for (int f = e + 1; f < edgeCount; ++f) {
            const bool adjacent = f == e + 1 || (closed && e == 0 && f == n - 1);
            if (adjacent) {
                // Adjacent edges share a vertex; they only offend when they fold back onto each other.
                const Vec2 shared = f == e + 1 ? at(f) : at(e);
                const Vec2 a = f == e + 1 ? at(e) : at(e + 1);
                const Vec2 b = f == e + 1 ? at(f + 1) : at(f);
                if (orientation(a, shared, b) == 0 && dot(a - shared, b - shared) > 0.0) {
                    bad.insert(e);
                    bad.insert(f);
                }
                continue;
            }
            if (segmentsMeet(at(e), at(e + 1), at(f), at(f + 1))) {
                bad.insert(e);
                bad.insert(f);
            }
        }
    }
    return {bad.begin(), bad.end()};
}

HullCheck checkHull(std::span<const Vec2> points, bool closed)
{
    HullCheck check;
    check.badEdges = offendingEdges(points, closed);
    if (!closed) {
        check.reason = points.size() < 3
                           ? QStringLiteral("hull: click to add vertices (%1 so far)").arg(points.size())
                           : QStringLiteral("hull: open; click the first vertex or press C to close it");
        return check;
    }
    try {
        (void)meshgen::normalised_hull(points, "hull");
    } catch (const Error& error) {
        check.reason = QString::fromStdString(error.what());
        return check;
    }
    // meshgen's tolerance is the authority: what it accepts is not highlighted.
    check.badEdges.clear();
    return check;
}

} // namespace meko::editor
