#pragma once

// The queries' broad phase (query_state.hpp keeps it): every body's bounding box at the particles'
// current positions and a uniform grid over those boxes, built lazily on the first query after the
// world changed, plus what the queries need of the solid obstacles (their box, and each polyline's
// entry for its filter and user data). Storage is kept between builds and sized by bounds that
// depend on the number of bodies alone, so rebuilding for the same bodies never allocates.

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
    std::uint32_t column(double x) const { return cell_of(x, mBounds.min.x, mColumns); }
    std::uint32_t row(double y) const { return cell_of(y, mBounds.min.y, mRows); }
    std::uint32_t cell_of(double v, double origin, std::uint32_t count) const
    {
        // Monotonic in v: a point of a body's box lies in one of the cells the box was put in.
        const double f = (v - origin) * mInverseCell;
        if (!(f > 0.0)) return 0;
        if (f >= static_cast<double>(count - 1)) return count - 1;
        return static_cast<std::uint32_t>(f);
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
    const std::uint32_t c0 = column(box.min.x), c1 = column(box.max.x);
    const std::uint32_t r0 = row(box.min.y), r1 = row(box.max.y);
    for (std::uint32_t r = r0; r <= r1; ++r)
        for (std::uint32_t c = c0; c <= c1; ++c) each(static_cast<std::size_t>(r) * mColumns + c);
}

template <class Visit>
void BodyIndex::visit_box(Vec2 lo, Vec2 hi, Visit&& visit) const
{
    if (mColumns == 0 ||
        !(lo.x <= mBounds.max.x && hi.x >= mBounds.min.x && lo.y <= mBounds.max.y && hi.y >= mBounds.min.y))
        return;
    const std::uint32_t c0 = column(lo.x), c1 = column(hi.x);
    const std::uint32_t r0 = row(lo.y), r1 = row(hi.y);
    const bool single = c0 == c1 && r0 == r1;
    for (std::uint32_t r = r0; r <= r1; ++r) {
        for (std::uint32_t c = c0; c <= c1; ++c) {
            const std::size_t cell = static_cast<std::size_t>(r) * mColumns + c;
            for (std::uint32_t i = mCellStart[cell]; i < mCellStart[cell + 1]; ++i) {
                const std::uint32_t body = mCellBodies[i];
                const Box& box = mBoxes[body];
                if (box.min.x > hi.x || box.max.x < lo.x || box.min.y > hi.y || box.max.y < lo.y) continue;
                // A body in several of the visited cells is reported in the first one only.
                if (!single) {
                    const std::uint32_t first_c = column(box.min.x), first_r = row(box.min.y);
                    if (c != (first_c > c0 ? first_c : c0) || r != (first_r > r0 ? first_r : r0)) continue;
                }
                if (!visit(body)) return;
            }
        }
    }
}

} // namespace meko
