#include "hull_validation.hpp"

#include <algorithm>
#include <set>

namespace meko::editor {

std::vector<int> offendingEdges(const meshgen::HullReport& report, std::size_t vertexCount, bool closed)
{
    const std::size_t n = vertexCount;
    const std::size_t closing = n - 1;
    std::set<int> bad;
    for (const meshgen::HullProblem& problem : report.problems) {
        const auto& own = problem.edges;
        if (!closed && std::find(own.begin(), own.end(), closing) != own.end()) continue;
        std::vector<std::size_t> edges = own;
        for (std::size_t v : problem.vertices) {
            edges.push_back((v + n - 1) % n);
            edges.push_back(v);
        }
        for (std::size_t e : edges)
            if (closed || e != closing) bad.insert(static_cast<int>(e));
    }
    return {bad.begin(), bad.end()};
}

std::vector<int> offendingEdges(std::span<const Vec2> points, bool closed)
{
    return offendingEdges(meshgen::check_hull(points), points.size(), closed);
}

HullCheck checkHull(std::span<const Vec2> points, bool closed)
{
    const meshgen::HullReport report = meshgen::check_hull(points);
    HullCheck check;
    check.badEdges = offendingEdges(report, points.size(), closed);
    if (!closed) {
        check.reason = points.size() < 3
                           ? QStringLiteral("hull: click to add vertices (%1 so far)").arg(points.size())
                           : QStringLiteral("hull: open; click the first vertex or press C to close it");
    } else if (!report.valid()) {
        const meshgen::HullProblem& first = report.problems.front();
        // The field already names the hull ("hull" or "hull[i]"): "hull[2]: repeats vertex 1".
        check.reason = QString::fromStdString(first.field + ": " + first.message);
    }
    return check;
}

} // namespace meko::editor
