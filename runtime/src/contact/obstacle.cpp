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
    const auto polyline = static_cast<std::uint32_t>(mPolylineStarts.size());
    mPolylineStarts.push_back(static_cast<std::uint32_t>(first));
    mPolylineMoving.push_back(0);
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        const Vec2 a = points[k];
        const Vec2 b = points[k + 1];
        if (a == b) continue; // a zero-length segment cannot be hit before its neighbours
        mSegments.push_back({a, b});
        mSegmentPolylines.push_back(polyline);
        mBoxes.insert(mBoxes.end(),
                      {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)});
    }
    build_grid();
    return first;
}

std::size_t Obstacles::add_moving_polyline(std::span<const Segment> segments)
{
    const std::size_t first = mSegments.size();
    const auto polyline = static_cast<std::uint32_t>(mPolylineStarts.size());
    mPolylineStarts.push_back(static_cast<std::uint32_t>(first));
    mPolylineMoving.push_back(1);
    for (const Segment& s : segments) {
        mSegments.push_back(s);
        mSegmentPolylines.push_back(polyline);
        mBoxes.insert(mBoxes.end(), 4, 0.0);
    }
    place_moving_polyline(polyline, segments);
    build_grid(); // unchanged but for the new segments' indices
    return first;
}

void Obstacles::place_moving_polyline(std::size_t polyline, std::span<const Segment> segments)
{
    std::size_t k = mPolylineStarts[polyline];
    for (const Segment& s : segments) {
        mSegments[k] = s;
        double* box = &mBoxes[4 * k];
        box[0] = std::min(s.a.x, s.b.x);
        box[1] = std::min(s.a.y, s.b.y);
        box[2] = std::max(s.a.x, s.b.x);
        box[3] = std::max(s.a.y, s.b.y);
        ++k;
    }
}

void Obstacles::remove_polyline(std::size_t polyline)
{
    const std::uint32_t first = mPolylineStarts[polyline];
    const std::uint32_t end = polyline + 1 < mPolylineStarts.size() ? mPolylineStarts[polyline + 1]
                                                                    : static_cast<std::uint32_t>(size());
    const std::uint32_t count = end - first;
    mSegments.erase(mSegments.begin() + first, mSegments.begin() + end);
    mBoxes.erase(mBoxes.begin() + 4 * std::ptrdiff_t{first}, mBoxes.begin() + 4 * std::ptrdiff_t{end});
    mSegmentPolylines.erase(mSegmentPolylines.begin() + first, mSegmentPolylines.begin() + end);
    for (std::uint32_t& p : mSegmentPolylines) p -= p > polyline ? 1 : 0;
    mPolylineStarts.erase(mPolylineStarts.begin() + static_cast<std::ptrdiff_t>(polyline));
    mPolylineMoving.erase(mPolylineMoving.begin() + static_cast<std::ptrdiff_t>(polyline));
    for (std::size_t k = polyline; k < mPolylineStarts.size(); ++k) mPolylineStarts[k] -= count;
    build_grid();
}

// Cells about as large as a typical segment (the median of the boxes' longer sides), so a short
// move looks at one to four cells holding a few segments each; at most 4 cells per segment (plus
// a few), so long thin layouts and outliers cannot blow up memory. Only static segments.
void Obstacles::build_grid()
{
    mCellStart.clear();
    mCellSegments.clear();
    mColumns = mRows = 0;
    std::vector<std::uint32_t> grid_segments;
    for (std::size_t k = 0; k < mSegments.size(); ++k)
        if (!mPolylineMoving[mSegmentPolylines[k]]) grid_segments.push_back(static_cast<std::uint32_t>(k));
    const std::size_t n = grid_segments.size();
    if (n == 0) return;
    mLo = {mBoxes[4 * std::size_t{grid_segments[0]}], mBoxes[4 * std::size_t{grid_segments[0]} + 1]};
    mHi = {mBoxes[4 * std::size_t{grid_segments[0]} + 2], mBoxes[4 * std::size_t{grid_segments[0]} + 3]};
    std::vector<double> extents(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double* box = &mBoxes[4 * std::size_t{grid_segments[i]}];
        mLo = {std::min(mLo.x, box[0]), std::min(mLo.y, box[1])};
        mHi = {std::max(mHi.x, box[2]), std::max(mHi.y, box[3])};
        extents[i] = std::max(box[2] - box[0], box[3] - box[1]);
    }
    std::nth_element(extents.begin(), extents.begin() + static_cast<std::ptrdiff_t>(n / 2), extents.end());
    const double width = mHi.x - mLo.x;
    const double height = mHi.y - mLo.y;
    // The cell must not be so small that (v - origin) / cell overflows the cell counts below.
    double cell = std::max({extents[n / 2], std::max(width, height) * 1e-6, 1e-300});
    const double max_cells = 4.0 * static_cast<double>(n) + 16.0;
    const auto count = [](double extent, double size) { return std::max(1.0, std::ceil(extent / size)); };
    while (count(width, cell) * count(height, cell) > max_cells) cell *= 1.25;
    mCellSize = cell;
    mInverseCell = 1.0 / cell;
    mColumns = static_cast<std::uint32_t>(count(width, cell));
    mRows = static_cast<std::uint32_t>(count(height, cell));

    // Counting sort of (cell, segment) pairs into compressed rows; segments stay in index order
    // within a cell.
    const std::size_t cells = static_cast<std::size_t>(mColumns) * mRows;
    mCellStart.assign(cells + 1, 0);
    const auto for_each_cell = [this](std::size_t k, auto&& f) {
        const double* box = &mBoxes[4 * k];
        const std::uint32_t c0 = column(box[0]), c1 = column(box[2]);
        const std::uint32_t r0 = row(box[1]), r1 = row(box[3]);
        for (std::uint32_t r = r0; r <= r1; ++r)
            for (std::uint32_t c = c0; c <= c1; ++c) f(static_cast<std::size_t>(r) * mColumns + c);
    };
    for (const std::uint32_t k : grid_segments)
        for_each_cell(k, [this](std::size_t c) { ++mCellStart[c + 1]; });
    for (std::size_t c = 0; c < cells; ++c) mCellStart[c + 1] += mCellStart[c];
    mCellSegments.resize(mCellStart[cells]);
    std::vector<std::uint32_t> fill(mCellStart.begin(), mCellStart.end() - 1);
    for (const std::uint32_t k : grid_segments)
        for_each_cell(k, [&](std::size_t c) { mCellSegments[fill[c]++] = k; });
}

} // namespace meko
