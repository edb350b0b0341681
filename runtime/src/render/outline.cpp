#include <algorithm>
#include <cmath>
#include <utility>

#include "meko/error.hpp"
#include "meko/internal/shape_keeping.hpp"
#include "meko/render_geometry.hpp"

namespace meko {
namespace {

// Outward unit normal of hull spring k (to the right of its direction). A spring of zero length has
// no direction of its own, so it borrows the one of the path from its previous to its next point.
Vec2 outward_normal(std::span<const Vec2> points, std::size_t k)
{
    const std::size_t n = points.size();
    Vec2 along = points[(k + 1) % n] - points[k];
    if (length_squared(along) == 0.0) along = points[(k + 2) % n] - points[(k + n - 1) % n];
    const double norm = length(along);
    if (norm == 0.0) return {};
    return Vec2{along.y, -along.x} / norm;
}

} // namespace

double outline_height_scale(int segments, bool exact_area)
{
    const double s = segments;
    // The inscribed polyline of a parabola with s equal steps in x encloses (1 - 1/s^2) of its area.
    return exact_area ? s * s / (s * s - 1.0) : 1.0;
}

void tessellate_outline(std::span<const Vec2> hull_points, std::span<const double> heights, int segments,
                        bool exact_area, std::span<Vec2> out)
{
    const std::size_t n = hull_points.size();
    const double height_scale = outline_height_scale(segments, exact_area);
    const double s = segments;
    std::size_t o = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const Vec2 start = hull_points[k];
        out[o++] = start;
        const double height = heights[k] * height_scale;
        const Vec2 half = (hull_points[(k + 1) % n] - start) * 0.5;
        const Vec2 middle = start + half;
        const Vec2 normal = height != 0.0 ? outward_normal(hull_points, k) : Vec2{};
        for (int i = 1; i < segments; ++i) {
            const double x = -1.0 + 2.0 * i / s; // x / b along the chord
            out[o++] = middle + half * x + normal * (height * (1.0 - x * x));
        }
    }
}

BodyOutline::BodyOutline(const Asset& asset, double scale, ShapeKeeping keeping, int segments_per_spring)
    : BodyOutline(asset.hull, keeping == ShapeKeeping::none ? HullShape{} : make_hull_shape(asset, scale),
                  keeping, segments_per_spring)
{
}

BodyOutline::BodyOutline(std::vector<std::uint32_t> hull, HullShape shape, ShapeKeeping keeping,
                         int segments_per_spring)
    : mHull(std::move(hull)), mKeeping(keeping), mSegments(segments_per_spring < 2 ? 2 : segments_per_spring)
{
    if (mKeeping == ShapeKeeping::none) return;
    mShape = std::move(shape);
    mHullPoints.resize(mHull.size());
    mHeights.resize(mHull.size());
    mBoxes.resize(4 * mHull.size());
    mOrder.resize(mHull.size());
    for (std::size_t k = 0; k < mOrder.size(); ++k) mOrder[k] = static_cast<std::uint32_t>(k);
}

void BodyOutline::set_rest_shape(std::span<const double> rest_lengths, double rest_area)
{
    if (mKeeping == ShapeKeeping::none) return;
    if (rest_lengths.size() != mShape.rest_lengths.size())
        throw Error("BodyOutline", "set_rest_shape", "the rest lengths are not one per hull spring");
    std::copy(rest_lengths.begin(), rest_lengths.end(), mShape.rest_lengths.begin());
    mShape.rest_area = rest_area;
}

void BodyOutline::build(std::span<const Vec2> particles, std::span<Vec2> out)
{
    if (mKeeping == ShapeKeeping::none) {
        for (std::size_t k = 0; k < mHull.size(); ++k) out[k] = particles[mHull[k]];
        return;
    }
    build_kept(particles, out);
}

// Out of line, so that the plain copy above pays nothing for the kept outline's frame set-up.
void BodyOutline::build_kept(std::span<const Vec2> particles, std::span<Vec2> out)
{
    for (std::size_t k = 0; k < mHull.size(); ++k) mHullPoints[k] = particles[mHull[k]];
    compute_bend_heights(mKeeping, mHullPoints, mShape, mHeights);
    const bool exact_area = mKeeping == ShapeKeeping::area;
    keep_outline_simple(mHullPoints, mHeights, outline_height_scale(mSegments, exact_area), mBoxes, mOrder);
    tessellate_outline(mHullPoints, mHeights, mSegments, exact_area, out);
}

} // namespace meko
