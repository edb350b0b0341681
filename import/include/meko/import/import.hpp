#pragma once

// meko::import: hulls from an artist's files. Raster images (PNG, JPEG, BMP, TGA, GIF) are
// thresholded and traced; SVG files are rendered, then traced the same way. Outlines are simplified to a
// tolerance and validated by meshgen. The image decoder, the tracer, the SVG parser and CGAL stay
// inside the .cpp files.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "meko/import/outlines.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace meko::import {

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
    double tolerance = 0.0;            // input units, as used (given or relative)
    Grid grid;                         // the pixels traced
    std::vector<std::string> warnings; // one line each, without the file's name: a picture with no
                                       // clear shape, pieces the repair cut off
};

// Scales, names and validates outlines (meshgen::normalised_hull), each first repaired where it
// touches itself (split there, the larger side kept, a warning naming the share of the area cut
// off when it is more than a hair); throws meko::Error naming `source` when an
// outline is still not a valid hull (fewer than 3 vertices, no area).
Imported make_hulls(const Outlines& outlines, const ImportOptions& options, std::string_view source,
                    std::string_view default_name);
// read_outlines + make_hulls, with the file's stem as the default name.
Imported import_file(const std::filesystem::path& path, const ImportOptions& options);

// Checks the options' ranges; throws meko::Error naming the option.
void validate_options(const ImportOptions& options);

} // namespace meko::import
