#pragma once

// meko::import's outlines: closed polylines found in an artist's file, before they become hulls.
// Raster images are decoded and traced, SVG files parsed; nothing here needs meshgen.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meko/vec2.hpp"

namespace meko::import {

// One closed outline in input units (pixels or SVG user units), y up, either orientation, the
// closing edge implied.
using Outline = std::vector<Vec2>;

// A raster image reduced to one coverage value in [0, 1] per pixel: the alpha channel, or
// 1 - luminance (dark ink on light paper) when the image has no alpha or is fully opaque.
struct Coverage {
    int width = 0;
    int height = 0;
    std::vector<float> values; // rows top to bottom
    bool from_alpha = true;    // false: from luminance

    float at(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
};

// How outlines are found and simplified.
struct TraceOptions {
    double threshold = 0.5;  // raster: a pixel is inside when its coverage is at least this
    double tolerance = 0.0;  // the simplified outline stays this close to the traced one (input units);
                             // 0 = relative_tolerance of the picture's longer side (raster: at most 1 pixel)
    double smoothness = 0.0; // raster: potrace's corner threshold, 0 = every corner sharp, 1.33 = round
};

// The default tolerance, as a share of the picture's longer side (an SVG drawing's ink, a raster
// image's width or height): 1/500, so that a 48-pixel icon and a 2,000-pixel poster are both traced
// to the same relative detail.
inline constexpr double relative_tolerance = 1.0 / 500.0;

// The pixel grid a file was traced on: a raster image's own, an SVG drawing's rendering. The
// rendering covers [x, x + columns * pixel] x [y, y + rows * pixel] in the document's CSS pixels
// (y down, as in the SVG), so that another renderer can draw the same pixels.
struct Grid {
    int columns = 0;
    int rows = 0;
    double pixel = 1.0; // input units per pixel
    double x = 0.0;     // the grid's top-left corner, input units (y down)
    double y = 0.0;
};

// What a file holds: its outer contours (the chosen shape first, then largest first) and how many
// holes were found in them. The chosen shape is the largest; shapes whose areas are within
// equal_area_share of it count as equal, and of those the topmost (its highest point, within a
// pixel), then the leftmost (its leftmost point) is chosen: six identical buttons give the top-left
// one. Regions are 4-connected: pixels touching only at a corner are separate shapes.
inline constexpr double equal_area_share = 0.01;

// Where a picture lies under the outlines traced from it: its size in pixels, the input units of one
// pixel and its top-left corner in outline coordinates (input units, y up). An outline point (x, y)
// is at pixel ((x - top_left.x) / pixel, (top_left.y - y) / pixel), y down.
struct PictureFrame {
    int width = 0;
    int height = 0;
    double pixel = 1.0;
    Vec2 top_left;
};

// A picture in 8-bit straight (not premultiplied) RGBA, rows top to bottom: an SVG's rendering.
struct Picture {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; // 4 bytes per pixel
    bool empty() const { return rgba.empty(); }
};

// A picture and where it lies under the outlines.
struct PlacedPicture {
    Picture picture;
    PictureFrame frame;
};

struct Outlines {
    std::vector<Outline> outer;
    std::size_t holes = 0;
    const char* unit = "pixel"; // "pixel" or "SVG unit"
    double width = 0.0;         // raster: image size in pixels, the outlines lie in [0, width] x [0, height]
    double height = 0.0;
    double tolerance = 0.0;            // the tolerance used (input units): given or relative
    Grid grid;                         // the pixels traced
    PictureFrame frame;                // the picture the outlines lie on (raster: the image itself)
    std::vector<std::string> warnings; // one line each, without the file's name
};

// The tolerance a trace uses: `given` when positive, else relative_tolerance of `longer_side`
// (input units), for a raster image at most 1 pixel.
double resolved_tolerance(double given, double longer_side, bool raster);
// Decodes an image file's bytes; throws meko::Error naming `source` when they are not an image or
// the image is empty.
Coverage decode_image(std::span<const std::byte> bytes, std::string_view source);
// Thresholds and traces coverage (potrace); image row 0 is the top, outlines have y up with the
// origin at the image's bottom-left corner. Throws meko::Error when no pixel is inside. Coverage
// from luminance (an opaque picture) that gives no clear shape (much mid-grey, or dark everywhere)
// is traced with a warning.
Outlines trace_coverage(const Coverage& coverage, const TraceOptions& options, std::string_view source);
// Renders SVG text as a viewer shows it (librsvg: fills, strokes, transforms, use, clip paths, text,
// CSS, viewBox and units) and traces its alpha like a sprite's, at a pixel of a quarter of the
// tolerance (coarser when the drawing would pass 4,096 pixels). A drawing whose lines are too thin
// to reach the threshold at that pixel (hairline strokes) is rendered again at the finest pixel
// (4,096 across), so that a closed hairline outline gives its filled shape. Outlines are in CSS
// pixels of the document's viewport, y flipped to point up. Throws meko::Error when the text is not
// SVG or draws nothing visible.
Outlines parse_svg(std::string_view text, const TraceOptions& options, std::string_view source);
// Renders SVG text as parse_svg() does, in colour, over the region a trace of it covers (`grid`,
// the drawing's ink box and its margin), `longer_side` pixels across its longer side. Gives the
// picture and where it lies under the traced outlines. Throws meko::Error naming `source`.
PlacedPicture render_svg_picture(std::string_view text, const Grid& grid, int longer_side,
                                 std::string_view source);
// Whether file bytes look like SVG (XML text) rather than a raster image.
bool looks_like_svg(std::span<const std::byte> bytes);
// Reads a file and finds its outlines (SVG or raster, told apart by content).
Outlines read_outlines(const std::filesystem::path& path, const TraceOptions& options);

} // namespace meko::import
