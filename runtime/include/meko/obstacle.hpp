#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "meko/vec2.hpp"

namespace meko {

// One static obstacle segment from a to b (m). Obstacles have no thickness and no inside.
struct Segment {
    Vec2 a; // first end point
    Vec2 b; // second end point
};

// The static geometry of a world: polylines of segments, stored flat with their bounding boxes.
class Obstacles {
public:
    // Adds a polyline of >= 2 points as consecutive segments; returns the index of its first segment.
    // Zero-length segments are dropped. Throws meko::Error on fewer than 2 or non-finite points.
    std::size_t add_polyline(std::span<const Vec2> points);
    // Every segment, in the order added.
    std::span<const Segment> segments() const { return mSegments; }
    // Bounding box of each segment, parallel to segments(): {min x, min y, max x, max y}.
    std::span<const double> boxes() const { return mBoxes; }
    // Number of segments.
    std::size_t size() const { return mSegments.size(); }
    // True when there is no segment.
    bool empty() const { return mSegments.empty(); }

private:
    std::vector<Segment> mSegments;
    std::vector<double> mBoxes; // 4 per segment
};

} // namespace meko
