#pragma once

// The queries' broad phase (query_state.hpp keeps it): every body's bounding box at the particles'
// current positions and a uniform grid over those boxes, built lazily on the first query after the
// world changed, plus what the queries need of the solid obstacles (their box, and each polyline's
// entry for its filter and user data). Storage is kept between builds and sized by bounds that
// depend on the number of bodies alone, so rebuilding for the same bodies never allocates.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko {

class WorldState;

class BodyIndex {
public:
    // Rebuilds everything from the world as it is now.
    void build(const WorldState& world);

    // Box of each body (position in World::bodies()); `indexed` tells whether the body is in the
    // grid (a body with a non-finite position is not: no query finds it).
    std::span<const Box> boxes() const { return mBoxes; }
    bool indexed(std::uint32_t body) const { return mIndexed[body] != 0; }
    // Whether any body is in the grid, its box, and the cell size (m).
    bool empty() const { return mColumns == 0; }
    const Box& bounds() const { return mBounds; }
    double cell_size() const { return mCellSize; }
    // Whether a body's box meets the closed box `box`.
    bool box_meets(std::uint32_t body, const Box& box) const { return overlap(mBoxes[body], box); }
    // Number of grid cells the closed box [lo, hi] overlaps (0 when it misses the grid).
    std::size_t cells_over(Vec2 lo, Vec2 hi) const;

    // Calls visit(body) once for every indexed body whose box overlaps the closed box [lo, hi], in
    // increasing body order within a cell (not overall); stops when visit returns false. A box with
    // a NaN coordinate overlaps nothing.
    template <class Visit>
    void visit_box(Vec2 lo, Vec2 hi, Visit&& visit) const;

    // The solid obstacles: their bounding box (empty() when there is none) and, per polyline of
    // World::obstacles(), its position in the world's obstacle entries.
    bool no_obstacles() const { return !mHaveObstacles; }
    const Box& obstacle_bounds() const { return mObstacleBounds; }
    std::uint32_t obstacle_entry(std::uint32_t polyline) const { return mSolidEntries[polyline]; }

private:
    void measure_boxes(const WorldState& world);
    void choose_cells();
    void fill_cells();
    void index_obstacles(const WorldState& world);
    void use_cell(double cell);
    std::size_t cell_entries() const;
    // The cells a box covers, clamped to the grid: columns c0..c1, rows r0..r1.
    struct CellRange {
        std::uint32_t c0 = 0, c1 = 0, r0 = 0, r1 = 0;
    };
    CellRange cells_of(const Box& box) const
    {
        return {column(box.min.x), column(box.max.x), row(box.min.y), row(box.max.y)};
    }
    std::uint32_t column(double x) const { return cell_index((x - mBounds.min.x) * mInverseCell, mColumns); }
    std::uint32_t row(double y) const { return cell_index((y - mBounds.min.y) * mInverseCell, mRows); }
    // Cell of a coordinate in cell units: its floor within [0, count - 1], and 0 for NaN. Never
    // decreasing in `units`, so every point of a body's box is in a cell the box was put in.
    static std::uint32_t cell_index(double units, std::uint32_t count)
    {
        const double last = static_cast<double>(count - 1);
        if (units >= last) return count - 1;
        return units > 0.0 ? static_cast<std::uint32_t>(units) : 0;
    }
    // The cell of `range` where a body whose box starts at `min` is reported: its own first cell,
    // or the range's first column or row when its box starts before the range.
    bool reported_in(std::uint32_t c, std::uint32_t r, Vec2 min, const CellRange& range) const
    {
        return c == std::max(column(min.x), range.c0) && r == std::max(row(min.y), range.r0);
    }
    // Whether two closed boxes share a point (false when a coordinate is NaN).
    static bool overlap(const Box& a, const Box& b)
    {
        return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
    }
    std::span<const std::uint32_t> cell(std::uint32_t c, std::uint32_t r) const
    {
        const std::size_t k = static_cast<std::size_t>(r) * mColumns + c;
        return std::span<const std::uint32_t>(mCellBodies)
            .subspan(mCellStart[k], mCellStart[k + 1] - mCellStart[k]);
    }
    template <class Each>
    void for_each_cell(const Box& box, Each&& each) const;

    std::vector<Box> mBoxes;
    std::vector<std::uint8_t> mIndexed;
    std::vector<double> mExtents; // scratch of choose_cells

    // Compressed rows: the bodies whose boxes overlap cell c (row * columns + column) are
    // mCellBodies[mCellStart[c] .. mCellStart[c + 1]), in increasing body order.
    Box mBounds;
    double mCellSize = 1.0;
    double mInverseCell = 1.0;
    std::uint32_t mColumns = 0;
    std::uint32_t mRows = 0;
    std::vector<std::uint32_t> mCellStart;
    std::vector<std::uint32_t> mCellBodies;
    std::vector<std::uint32_t> mFill; // scratch of fill_cells

    bool mHaveObstacles = false;
    Box mObstacleBounds;
    std::vector<std::uint32_t> mSolidEntries;
};

template <class Each>
void BodyIndex::for_each_cell(const Box& box, Each&& each) const
{
    const CellRange range = cells_of(box);
    for (std::uint32_t r = range.r0; r <= range.r1; ++r)
        for (std::uint32_t c = range.c0; c <= range.c1; ++c) each(static_cast<std::size_t>(r) * mColumns + c);
}

template <class Visit>
void BodyIndex::visit_box(Vec2 lo, Vec2 hi, Visit&& visit) const
{
    const Box query{lo, hi};
    if (mColumns == 0 || !overlap(query, mBounds)) return; // also false for a NaN
    const CellRange range = cells_of(query);
    // One cell: each body is in it once. Several: a body is reported in one of them only.
    const bool one_cell = range.c0 == range.c1 && range.r0 == range.r1;
    for (std::uint32_t r = range.r0; r <= range.r1; ++r) {
        for (std::uint32_t c = range.c0; c <= range.c1; ++c) {
            for (const std::uint32_t body : cell(c, r)) {
                const Box& box = mBoxes[body];
                if (!overlap(box, query) || !(one_cell || reported_in(c, r, box.min, range))) continue;
                if (!visit(body)) return;
            }
        }
    }
}

} // namespace meko
