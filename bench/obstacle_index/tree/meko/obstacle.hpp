#pragma once

// The broad-phase candidate that lost: a drop-in replacement for runtime/include/meko/obstacle.hpp
// with a static AABB tree (median split on the longer axis of the segment centres, leaves of up to
// 4 segments, flattened depth-first) instead of the uniform grid. Not part of the runtime; only
// compare.sh compiles it. See docs/runtime.md, "Contact model".

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "meko/vec2.hpp"

namespace meko {

// One static obstacle segment from a to b (m). Obstacles have no thickness and no inside.
struct Segment {
    Vec2 a; // first end point
    Vec2 b; // second end point
};

// The static geometry of a world: polylines of segments, stored flat with their bounding boxes,
// and a static AABB tree over them, rebuilt whenever a polyline is added.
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

private:
    void build_grid(); // builds the tree (the name the runtime's obstacle.cpp calls)
    // Static AABB tree, flattened in depth-first order: an inner node's left child follows it,
    // `right` is the index of its right child; a leaf holds mOrder[first .. first + count).
    struct Node {
        double lo_x, lo_y, hi_x, hi_y;
        std::uint32_t right_or_first;
        std::uint32_t count; // 0 for inner nodes
    };
    std::uint32_t build_node(std::uint32_t first, std::uint32_t count, std::vector<double>& centres);
    std::vector<Segment> mSegments;
    std::vector<double> mBoxes;
    std::vector<Node> mNodes;
    std::vector<std::uint32_t> mOrder;
};

template <class Visit>
void Obstacles::visit_near(Vec2 lo, Vec2 hi, Visit&& visit) const
{
    if (mNodes.empty() || !(lo.x <= hi.x && lo.y <= hi.y)) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const Node& node = mNodes[index];
        if (node.lo_x > hi.x || node.hi_x < lo.x || node.lo_y > hi.y || node.hi_y < lo.y) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.right_or_first; i < node.right_or_first + node.count; ++i) {
                const std::uint32_t k = mOrder[i];
                const double* box = &mBoxes[4 * static_cast<std::size_t>(k)];
                if (box[0] > hi.x || box[2] < lo.x || box[1] > hi.y || box[3] < lo.y) continue;
                if (!visit(k)) return;
            }
            continue;
        }
        stack[top++] = node.right_or_first;
        stack[top++] = index + 1;
    }
}

} // namespace meko
