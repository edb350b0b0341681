#include "meko/raster/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace meko::raster {
namespace {

// Sides of the polygon standing in for a disc: at a 0.25 px sagitta error for radii up to ~20 px.
int disc_sides(double radius)
{
    return std::clamp(static_cast<int>(std::ceil(
                          std::numbers::pi / std::acos(std::max(0.0, 1.0 - 0.25 / std::max(radius, 0.25))))),
                      8, 64);
}

} // namespace

Canvas::Canvas(Image& image)
    : mImage(&image), mStride(image.width() + 2),
      mCells(static_cast<std::size_t>(mStride) * std::max(image.height(), 0), 0.0f), mRowMin(image.height()),
      mRowMax(-1), mCellMin(mStride), mCellMax(-1)
{
}

void Canvas::add_cells(int row, double xa, double xb, double dy)
{
    // The piece of an edge inside one pixel row, from x = xa to x = xb, covering dy of the row's
    // height (signed by direction). In each pixel column it crosses, the pixel gets the part of the
    // piece's dy to its right, and every pixel further right the full dy (through the prefix sum).
    const int width = mImage->width();
    float* cells = mCells.data() + static_cast<std::size_t>(row) * mStride;
    const double left = std::min(xa, xb);
    const double right = std::max(xa, xb);
    const double span = right - left;
    const auto add = [&](int cell, double delta) {
        cells[cell] += static_cast<float>(delta);
        mCellMin = std::min(mCellMin, cell);
        mCellMax = std::max(mCellMax, cell);
    };
    if (right <= 0.0) {
        add(0, dy);
        return;
    }
    if (left >= width) return;
    // Clamped before the casts: a spike far outside the image must not overflow an int.
    int first = left < 0.0 ? -1 : static_cast<int>(std::floor(left));
    const int last = static_cast<int>(std::floor(std::min(right, width - 1.0)));
    if (first < 0) {
        add(0, dy * (0.0 - left) / span); // the part left of the image covers pixel 0 fully
        first = 0;
    }
    for (int cell = first; cell <= last; ++cell) {
        const double lo = std::max(left, static_cast<double>(cell));
        const double hi = std::min(right, cell + 1.0);
        if (hi < lo) continue;
        const double part = span > 0.0 ? dy * (hi - lo) / span : dy;
        const double middle = 0.5 * (lo + hi) - cell;
        add(cell, part * (1.0 - middle));
        add(cell + 1, part * middle);
    }
}

void Canvas::add_edge(Vec2 from, Vec2 to)
{
    if (from.y == to.y || !std::isfinite(from.x + from.y + to.x + to.y)) return;
    const double direction = from.y < to.y ? 1.0 : -1.0;
    if (from.y > to.y) std::swap(from, to);
    const double dxdy = (to.x - from.x) / (to.y - from.y);
    const double rows = mImage->height();
    const int row_first = static_cast<int>(std::floor(std::clamp(from.y, 0.0, rows)));
    const int row_last = static_cast<int>(std::ceil(std::clamp(to.y, 0.0, rows))) - 1;
    for (int row = row_first; row <= row_last; ++row) {
        const double ya = std::max(from.y, static_cast<double>(row));
        const double yb = std::min(to.y, row + 1.0);
        if (yb <= ya) continue;
        add_cells(row, from.x + (ya - from.y) * dxdy, from.x + (yb - from.y) * dxdy, direction * (yb - ya));
        mRowMin = std::min(mRowMin, row);
        mRowMax = std::max(mRowMax, row);
    }
}

void Canvas::composite(Rgba color)
{
    for (int row = mRowMin; row <= mRowMax; ++row) {
        float* cells = mCells.data() + static_cast<std::size_t>(row) * mStride;
        float coverage = 0.0f;
        for (int cell = mCellMin; cell <= mCellMax; ++cell) {
            coverage += cells[cell];
            cells[cell] = 0.0f;
            if (cell < mImage->width()) mImage->blend(cell, row, color, std::min(1.0f, std::fabs(coverage)));
        }
        // Pixels right of the last touched cell keep the running coverage (a shape cut by the
        // image's right border).
        if (std::fabs(coverage) > 1e-4f) {
            for (int cell = mCellMax + 1; cell < mImage->width(); ++cell)
                mImage->blend(cell, row, color, std::min(1.0f, std::fabs(coverage)));
        }
    }
    mRowMin = mImage->height();
    mRowMax = -1;
    mCellMin = mStride;
    mCellMax = -1;
}

void Canvas::fill_polygon(std::span<const Vec2> points, Rgba color)
{
    for (std::size_t k = 0; k < points.size(); ++k) add_edge(points[k], points[(k + 1) % points.size()]);
    composite(color);
}

void Canvas::fill_triangles(std::span<const Vec2> points, std::span<const std::uint32_t> indices, Rgba color)
{
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const Vec2 a = points[indices[t]];
        const Vec2 b = points[indices[t + 1]];
        const Vec2 c = points[indices[t + 2]];
        // One orientation for all, so that shared edges cancel and overlaps do not.
        if (cross(b - a, c - a) >= 0.0) {
            add_edge(a, b), add_edge(b, c), add_edge(c, a);
        } else {
            add_edge(a, c), add_edge(c, b), add_edge(b, a);
        }
    }
    composite(color);
}

void Canvas::add_segment_quad(Vec2 from, Vec2 to, double half_width)
{
    const Vec2 along = to - from;
    const double norm = length(along);
    if (norm == 0.0) return;
    const Vec2 side = perp(along) * (half_width / norm);
    // Counter-clockwise in the pixel frame, like add_disc, so overlapping pieces add up.
    add_edge(from - side, to - side);
    add_edge(to - side, to + side);
    add_edge(to + side, from + side);
    add_edge(from + side, from - side);
}

void Canvas::add_disc(Vec2 center, double radius)
{
    const int sides = disc_sides(radius);
    Vec2 previous{center.x + radius, center.y};
    for (int k = 1; k <= sides; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / sides;
        const Vec2 next{center.x + radius * std::cos(angle), center.y + radius * std::sin(angle)};
        add_edge(previous, next);
        previous = next;
    }
}

void Canvas::stroke_polyline(std::span<const Vec2> points, bool closed, double width, Rgba color)
{
    const double half = 0.5 * width;
    const std::size_t n = points.size();
    const std::size_t segments = closed ? n : (n > 0 ? n - 1 : 0);
    for (std::size_t k = 0; k < segments; ++k) add_segment_quad(points[k], points[(k + 1) % n], half);
    for (const Vec2 p : points) add_disc(p, half);
    composite(color);
}

void Canvas::stroke_lines(std::span<const Vec2> points, std::span<const std::uint32_t> pairs, double width,
                          Rgba color)
{
    const double half = 0.5 * width;
    for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
        const Vec2 a = points[pairs[k]];
        const Vec2 b = points[pairs[k + 1]];
        add_segment_quad(a, b, half);
        add_disc(a, half);
        add_disc(b, half);
    }
    composite(color);
}

void Canvas::fill_disc(Vec2 center, double radius, Rgba color)
{
    add_disc(center, radius);
    composite(color);
}

} // namespace meko::raster
