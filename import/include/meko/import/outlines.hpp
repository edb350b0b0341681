#pragma once

// meko::import's outlines: closed polylines found in an artist's file, before they become hulls.
// Raster images are decoded and traced, SVG files parsed; nothing here needs meshgen.

#include <cstddef>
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
    double tolerance = 1.0;  // the simplified outline stays this close to the traced one (input units)
    double smoothness = 0.0; // raster: potrace's corner threshold, 0 = every corner sharp, 1.33 = round
};

// What a file holds: its outer contours (largest first) and how many holes were found in them.
struct Outlines {
    std::vector<Outline> outer;
    std::size_t holes = 0;
    const char* unit = "pixel"; // "pixel" or "SVG unit"
    double width = 0.0;         // raster: image size in pixels, the outlines lie in [0, width] x [0, height]
    double height = 0.0;
};

// Decodes an image file's bytes; throws meko::Error naming `source` when they are not an image or
// the image is empty.
Coverage decode_image(std::span<const std::byte> bytes, std::string_view source);
// Thresholds and traces coverage (potrace); image row 0 is the top, outlines have y up with the
// origin at the image's bottom-left corner. Throws meko::Error when no pixel is inside.
Outlines trace_coverage(const Coverage& coverage, const TraceOptions& options, std::string_view source);
// Renders SVG text as a viewer shows it (librsvg: fills, strokes, transforms, use, clip paths, text,
// CSS, viewBox and units) and traces its alpha like a sprite's, at a pixel of a quarter of the
// tolerance (coarser when the drawing would pass 4,096 pixels). Outlines are in CSS pixels of the
// document's viewport, y flipped to point up. Throws meko::Error when the text is not SVG or draws
// nothing visible.
Outlines parse_svg(std::string_view text, const TraceOptions& options, std::string_view source);
// Whether file bytes look like SVG (XML text) rather than a raster image.
bool looks_like_svg(std::span<const std::byte> bytes);
// Reads a file and finds its outlines (SVG or raster, told apart by content).
Outlines read_outlines(const std::filesystem::path& path, const TraceOptions& options);

} // namespace meko::import
