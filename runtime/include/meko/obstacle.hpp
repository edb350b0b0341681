#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "meko/vec2.hpp"
#include "meko/world_def.hpp"

namespace meko {

// Handle of an obstacle polyline (World::add_obstacle), with a generation like BodyId: an id kept
// after destroy_obstacle() is stale. ObstacleId{} is no obstacle's id.
struct ObstacleId {
    std::uint32_t slot = 0;
    std::uint32_t generation = 0; // 0: no obstacle
    std::uint32_t world = 0;
    friend constexpr bool operator==(ObstacleId, ObstacleId) = default;
};

// An obstacle polyline to add to a world (Box2D-style definition with defaults). A solid obstacle
// stops particles; a sensor stops nothing and reports the bodies that enter and leave it
// (World::sensor_enters): the inside of a closed polyline (last point equal to the first) and its
// segments, or an open polyline's segments. Bodies collide with every solid obstacle; category and
// mask filter what queries and sensors see (the bodies' rule, world_def.hpp).
struct ObstacleDef {
    std::span<const Vec2> points; // >= 2 finite points (m), read by add_obstacle only
    bool sensor = false;
    std::uint32_t category = default_category;
    std::uint32_t mask = default_mask;
    std::uint64_t user_data = 0; // returned by queries and events
    // A kinematic obstacle is solid and moved by the game (World::set_obstacle_transform or
    // set_obstacle_velocity); its points are in its own frame, placed at `position`, turned by
    // `angle` (radians, counter-clockwise). Static obstacles ignore position and angle.
    bool kinematic = false;
    Vec2 position;
    double angle = 0.0;
};

// Where a kinematic obstacle is: a point p of its own frame is at position + R(angle) p.
struct ObstaclePlacement {
    Vec2 position;
    double angle = 0.0;
};

// One static obstacle segment from a to b (m). Obstacles have no thickness and no inside.
struct Segment {
    Vec2 a; // first end point
    Vec2 b; // second end point
};

// The solid geometry of a world: polylines of segments, stored flat with their bounding boxes,
// and a uniform grid over the static ones (the broad phase), rebuilt whenever a polyline is added
// or removed. Moving (kinematic) polylines' segments are listed too, where they are now.
class Obstacles {
public:
    // Adds a polyline of >= 2 points as consecutive segments; returns the index of its first segment.
    // Zero-length segments are dropped. Throws meko::Error on fewer than 2 or non-finite points.
    std::size_t add_polyline(std::span<const Vec2> points);
    // Adds a moving polyline's segments as they are (none dropped); returns the index of its first
    // segment. Moving segments are not in the grid: visit_near and touches_box never report them.
    std::size_t add_moving_polyline(std::span<const Segment> segments);
    // Moves moving polyline `polyline` to `segments` (as many as it has).
    void place_moving_polyline(std::size_t polyline, std::span<const Segment> segments);
    // Whether polyline `polyline` is a moving one.
    bool is_moving(std::size_t polyline) const { return mPolylineMoving[polyline] != 0; }
    // First segment of polyline `polyline`.
    std::size_t polyline_start(std::size_t polyline) const { return mPolylineStarts[polyline]; }
    // Calls visit(k) for every segment k of a moving polyline, in index order (the grid has none).
    template <class Visit>
    void visit_moving(Visit&& visit) const
    {
        for (std::size_t p = 0; p < mPolylineStarts.size(); ++p) {
            if (mPolylineMoving[p] == 0) continue;
            const std::size_t end =
                p + 1 < mPolylineStarts.size() ? mPolylineStarts[p + 1] : mSegments.size();
            for (std::size_t k = mPolylineStarts[p]; k < end; ++k) visit(static_cast<std::uint32_t>(k));
        }
    }
    // Removes polyline `polyline` (its position in add order among those left): its segments
    // leave, the later ones move down.
    void remove_polyline(std::size_t polyline);
    // Every segment, in the order added.
    std::span<const Segment> segments() const { return mSegments; }
    // The polyline of each segment (its position among the polylines), parallel to segments().
    std::span<const std::uint32_t> segment_polylines() const { return mSegmentPolylines; }
    // Number of polylines (some may have no segment: every point the same).
    std::size_t polyline_count() const { return mPolylineStarts.size(); }
    // Bounding box of each segment, parallel to segments(): {min x, min y, max x, max y}.
    std::span<const double> boxes() const { return mBoxes; }
    // Number of segments.
    std::size_t size() const { return mSegments.size(); }
    // True when there is no segment.
    bool empty() const { return mSegments.empty(); }

    // Calls visit(k) once for every segment k whose bounding box overlaps the closed box [lo, hi]
    // (cell by cell, so not in index order); stops early when visit returns false. Reads only:
    // safe to call from several threads at once. A box with a NaN coordinate overlaps nothing.
    template <class Visit>
    void visit_near(Vec2 lo, Vec2 hi, Visit&& visit) const;
    // True when some segment's bounding box overlaps the closed box [lo, hi].
    bool touches_box(Vec2 lo, Vec2 hi) const
    {
        bool found = false;
        visit_near(lo, hi, [&found](std::uint32_t) { return !(found = true); });
        return found;
    }
    // Grid shape, for tests and benchmarks: columns, rows and cell size (m).
    std::uint32_t grid_columns() const { return mColumns; }
    std::uint32_t grid_rows() const { return mRows; }
    double grid_cell_size() const { return mCellSize; }

private:
    void build_grid();
    std::uint32_t column(double x) const { return cell_of(x, mLo.x, mColumns); }
    std::uint32_t row(double y) const { return cell_of(y, mLo.y, mRows); }
    std::uint32_t cell_of(double v, double origin, std::uint32_t count) const
    {
        // Monotonic in v, so a box and a segment whose boxes overlap share a cell (truncation is
        // the floor once f is known to be positive).
        const double f = (v - origin) * mInverseCell;
        if (!(f > 0.0)) return 0;
        if (f >= static_cast<double>(count - 1)) return count - 1;
        return static_cast<std::uint32_t>(f);
    }

    std::vector<Segment> mSegments;
    std::vector<double> mBoxes; // 4 per segment
    std::vector<std::uint32_t> mSegmentPolylines;
    std::vector<std::uint32_t> mPolylineStarts; // first segment of each polyline
    std::vector<std::uint8_t> mPolylineMoving;  // per polyline: 1 for a moving one (not in the grid)

    // Uniform grid over the box of all segments, compressed rows: the segments overlapping cell
    // c (index row * columns + column) are mCellSegments[mCellStart[c] .. mCellStart[c + 1]).
    Vec2 mLo, mHi; // box of all segments
    double mCellSize = 1.0;
    double mInverseCell = 1.0;
    std::uint32_t mColumns = 0;
    std::uint32_t mRows = 0;
    std::vector<std::uint32_t> mCellStart;
    std::vector<std::uint32_t> mCellSegments;
};

template <class Visit>
void Obstacles::visit_near(Vec2 lo, Vec2 hi, Visit&& visit) const
{
    if (!(lo.x <= mHi.x && hi.x >= mLo.x && lo.y <= mHi.y && hi.y >= mLo.y) || mColumns == 0) return;
    const std::uint32_t c0 = column(lo.x), c1 = column(hi.x);
    const std::uint32_t r0 = row(lo.y), r1 = row(hi.y);
    const bool single = c0 == c1 && r0 == r1;
    for (std::uint32_t r = r0; r <= r1; ++r) {
        for (std::uint32_t c = c0; c <= c1; ++c) {
            const std::size_t cell = static_cast<std::size_t>(r) * mColumns + c;
            for (std::uint32_t i = mCellStart[cell]; i < mCellStart[cell + 1]; ++i) {
                const std::uint32_t k = mCellSegments[i];
                const double* box = &mBoxes[4 * static_cast<std::size_t>(k)];
                if (box[0] > hi.x || box[2] < lo.x || box[1] > hi.y || box[3] < lo.y) continue;
                // A segment in several of the visited cells is reported in the first one only.
                if (!single) {
                    const std::uint32_t first_c = column(box[0]), first_r = row(box[1]);
                    if (c != (first_c > c0 ? first_c : c0) || r != (first_r > r0 ? first_r : r0)) continue;
                }
                if (!visit(k)) return;
            }
        }
    }
}

} // namespace meko
