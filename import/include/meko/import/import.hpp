#pragma once

// meko::import: hulls from an artist's files. Raster images (PNG, JPEG, BMP, TGA, GIF) are
// thresholded and traced; SVG files are parsed, curves flattened. Outlines are simplified to a
// tolerance and validated by meshgen. The image decoder, the tracer, the SVG parser and CGAL stay
// inside the .cpp files.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meko/meshgen/meshgen.hpp"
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
// Parses SVG text: paths (every command), basic shapes and transforms, curves flattened to the
// tolerance, y flipped to point up. Throws meko::Error when the text is not SVG or holds no shape.
Outlines parse_svg(std::string_view text, const TraceOptions& options, std::string_view source);
// Whether file bytes look like SVG (XML text) rather than a raster image.
bool looks_like_svg(std::span<const std::byte> bytes);
// Reads a file and finds its outlines (SVG or raster, told apart by content).
Outlines read_outlines(const std::filesystem::path& path, const TraceOptions& options);

// How outlines become hull sources.
struct ImportOptions {
    TraceOptions trace;
    double scale = 0.0; // metres per input unit; 0 = chosen so the shape is 1 m across
    std::string name;   // hull name; empty = the file's stem
    bool all = false;   // one hull per outer contour instead of the largest only
};

// The hulls made from a file and how.
struct Imported {
    std::vector<meshgen::HullSource> hulls; // counter-clockwise, valid for meshgen
    double scale = 1.0;                     // metres per input unit used
    std::size_t holes_dropped = 0;
    const char* unit = "pixel";
};

// Scales, names and validates outlines (meshgen::normalised_hull); throws meko::Error naming
// `source` when an outline is not a valid hull.
Imported make_hulls(const Outlines& outlines, const ImportOptions& options, std::string_view source,
                    std::string_view default_name);
// read_outlines + make_hulls, with the file's stem as the default name.
Imported import_file(const std::filesystem::path& path, const ImportOptions& options);

// Checks the options' ranges; throws meko::Error naming the option.
void validate_options(const ImportOptions& options);

} // namespace meko::import
