#include "query/body_index.hpp"

#include <algorithm>
#include <cmath>

#include "world/world_state.hpp"

namespace meko {
namespace {

// At most this many cells and cell entries for n bodies, so that storage reserved for n bodies
// holds every later build for them (a body in a cell is one entry).
std::size_t max_cells(std::size_t bodies)
{
    return 4 * bodies + 16;
}
std::size_t max_entries(std::size_t bodies)
{
    return 8 * bodies + 16;
}

bool finite_box(const Box& b)
{
    return std::isfinite(b.min.x) && std::isfinite(b.min.y) && std::isfinite(b.max.x) &&
           std::isfinite(b.max.y);
}

Box merged(const Box& a, const Box& b)
{
    return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y)},
            {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y)}};
}

double cells_along(double extent, double cell)
{
    return std::max(1.0, std::ceil(extent / cell));
}

} // namespace

void BodyIndex::build(const WorldState& world)
{
    const std::size_t n = world.mBodies.size();
    if (mBoxes.capacity() < n) {
        for (auto* v : {&mCellStart, &mFill}) v->reserve(max_cells(n) + 1);
        mCellBodies.reserve(max_entries(n));
        mBoxes.reserve(n);
        mIndexed.reserve(n);
        mExtents.reserve(n);
    }
    measure_boxes(world);
    choose_cells();
    fill_cells();
    index_obstacles(world);
}

// Each body's box of particles; the box of the finite ones, which the grid covers.
void BodyIndex::measure_boxes(const WorldState& world)
{
    const std::size_t n = world.mBodies.size();
    mBoxes.resize(n);
    mIndexed.assign(n, 0);
    mExtents.clear();
    bool any = false;
    for (std::uint32_t b = 0; b < n; ++b) {
        mBoxes[b] = world.bounding_box(b);
        if (!finite_box(mBoxes[b])) continue;
        mIndexed[b] = 1;
        mBounds = any ? merged(mBounds, mBoxes[b]) : mBoxes[b];
        any = true;
        const Box& box = mBoxes[b];
        mExtents.push_back(std::max(box.max.x - box.min.x, box.max.y - box.min.y));
    }
}

std::size_t BodyIndex::cell_entries() const
{
    std::size_t entries = 0;
    for (std::size_t b = 0; b < mBoxes.size(); ++b) {
        if (!mIndexed[b]) continue;
        const Box& box = mBoxes[b];
        entries += static_cast<std::size_t>(column(box.max.x) - column(box.min.x) + 1) *
                   (row(box.max.y) - row(box.min.y) + 1);
    }
    return entries;
}

void BodyIndex::use_cell(double cell)
{
    mCellSize = cell;
    mInverseCell = 1.0 / cell;
    mColumns = static_cast<std::uint32_t>(cells_along(mBounds.max.x - mBounds.min.x, cell));
    mRows = static_cast<std::uint32_t>(cells_along(mBounds.max.y - mBounds.min.y, cell));
}

// Cells about as large as a typical body (the median of the boxes' longer sides), so that a query
// of a body's size looks at one to four cells; larger while there would be too many cells or
// entries (long thin layouts, a body flung far away, one body much larger than the others).
void BodyIndex::choose_cells()
{
    mColumns = mRows = 0;
    const std::size_t n = mExtents.size();
    if (n == 0) return;
    std::nth_element(mExtents.begin(), mExtents.begin() + static_cast<std::ptrdiff_t>(n / 2), mExtents.end());
    const double width = mBounds.max.x - mBounds.min.x;
    const double height = mBounds.max.y - mBounds.min.y;
    double cell = std::max({mExtents[n / 2], std::max(width, height) * 1e-6, 1e-300});
    use_cell(cell);
    while (static_cast<std::size_t>(mColumns) * mRows > max_cells(n)) use_cell(cell *= 1.25);
    while (cell_entries() > max_entries(n)) use_cell(cell *= 1.25);
}

// Counting sort of (cell, body) pairs into compressed rows; bodies stay in order within a cell.
void BodyIndex::fill_cells()
{
    const std::size_t cells = static_cast<std::size_t>(mColumns) * mRows;
    mCellStart.assign(cells + 1, 0);
    mCellBodies.clear();
    if (cells == 0) return;
    for (std::size_t b = 0; b < mBoxes.size(); ++b)
        if (mIndexed[b]) for_each_cell(mBoxes[b], [this](std::size_t c) { ++mCellStart[c + 1]; });
    for (std::size_t c = 0; c < cells; ++c) mCellStart[c + 1] += mCellStart[c];
    mCellBodies.resize(mCellStart[cells]);
    mFill.assign(mCellStart.begin(), mCellStart.end() - 1);
    for (std::size_t b = 0; b < mBoxes.size(); ++b) {
        if (!mIndexed[b]) continue;
        for_each_cell(mBoxes[b],
                      [&](std::size_t c) { mCellBodies[mFill[c]++] = static_cast<std::uint32_t>(b); });
    }
}

std::size_t BodyIndex::cells_over(Vec2 lo, Vec2 hi) const
{
    if (mColumns == 0 || !overlap({lo, hi}, mBounds)) return 0;
    const CellRange range = cells_of({lo, hi});
    return static_cast<std::size_t>(range.c1 - range.c0 + 1) * (range.r1 - range.r0 + 1);
}

// The solid obstacles' box and each polyline's entry (position in mObstacleEntries.entries).
void BodyIndex::index_obstacles(const WorldState& world)
{
    const auto& solid = world.mObstacleEntries.solid;
    mSolidEntries.resize(solid.size());
    for (std::size_t k = 0; k < solid.size(); ++k)
        mSolidEntries[k] = world.mObstacleSlots.index[solid[k].slot];
    const auto boxes = world.mObstacles.boxes();
    mHaveObstacles = !boxes.empty();
    if (!mHaveObstacles) return;
    mObstacleBounds = {{boxes[0], boxes[1]}, {boxes[2], boxes[3]}};
    for (std::size_t k = 4; k < boxes.size(); k += 4)
        mObstacleBounds = merged(mObstacleBounds, {{boxes[k], boxes[k + 1]}, {boxes[k + 2], boxes[k + 3]}});
}

const BodyIndex& current_index(const WorldState& world)
{
    QueryState& q = world.mQuery;
    const auto fresh = [&] {
        return q.built_step.load(std::memory_order_acquire) == world.mStepCount &&
               q.built_layout.load(std::memory_order_acquire) == world.mLayoutVersion;
    };
    if (fresh()) return q.index;
    const std::lock_guard<std::mutex> lock(q.rebuild);
    if (fresh()) return q.index;
    q.index.build(world);
    // Stored after the build: a reader that sees both versions current sees the index built.
    q.built_layout.store(world.mLayoutVersion, std::memory_order_release);
    q.built_step.store(world.mStepCount, std::memory_order_release);
    return q.index;
}

} // namespace meko
