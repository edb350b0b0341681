#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "meko/raster/image.hpp"
#include "meko/vec2.hpp"

namespace meko::raster {

// Anti-aliased drawing into an Image, in pixel coordinates (x right, y down, pixel (i, j) covers
// [i, i+1] x [j, j+1]). Each shape's exact area coverage per pixel is accumulated, then the
// colour is blended with that coverage, so shapes made of many pieces (a mesh's triangles, a
// polyline's segments) are drawn without seams or double blending where pieces meet.
class Canvas {
public:
    explicit Canvas(Image& image);

    Image& image() { return *mImage; }

    // Fills one closed polygon (any orientation, may be concave; overlapping windings count once).
    void fill_polygon(std::span<const Vec2> points, Rgba color);
    // Fills triangles given as index triples into `points`, all as one shape.
    void fill_triangles(std::span<const Vec2> points, std::span<const std::uint32_t> indices, Rgba color);
    // Strokes a polyline `width` pixels wide with round joins and caps; `closed` joins last to first.
    void stroke_polyline(std::span<const Vec2> points, bool closed, double width, Rgba color);
    // Strokes line segments given as index pairs into `points`, all as one shape.
    void stroke_lines(std::span<const Vec2> points, std::span<const std::uint32_t> pairs, double width,
                      Rgba color);
    // Fills a disc of `radius` pixels.
    void fill_disc(Vec2 center, double radius, Rgba color);

private:
    void add_edge(Vec2 from, Vec2 to);
    void add_cells(int row, double xa, double xb, double dy);
    void add_segment_quad(Vec2 from, Vec2 to, double half_width);
    void add_disc(Vec2 center, double radius);
    // Blends `color` with the accumulated coverage and clears the accumulator.
    void composite(Rgba color);

    Image* mImage;
    int mStride;               // accumulator cells per row: width + 2
    std::vector<float> mCells; // signed area deltas; a row's prefix sum is the pixel coverage
    int mRowMin, mRowMax, mCellMin, mCellMax;
};

} // namespace meko::raster
