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

// The size of an SVG's picture, in pixels along its longer side: default and range.
inline constexpr int default_texture_size = 1024;
inline constexpr int min_texture_size = 16;
inline constexpr int max_texture_size = 8192;

// How outlines become hull sources.
struct ImportOptions {
    TraceOptions trace;
    double scale = 0.0;                      // metres per input unit; 0 = chosen so the shape is 1 m across
    std::string name;                        // hull name; empty = the file's stem
    bool all = false;                        // one hull per outer contour instead of the largest only
    bool texture = true;                     // record the picture each hull lies on (false: the outline only)
    int texture_size = default_texture_size; // an SVG's picture: pixels along its longer side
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
    // Where every hull lies on its picture (size, metres per pixel, origin, skirt), its image not yet
    // named (attach_pictures() names it); untouched when the options ask for no texture.
    meshgen::HullTexture texture;
    Picture picture; // an SVG's rendering, to be written as the picture; empty for a raster image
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

// Gives each hull its texture for the hull file it is written to (`hull_files[i]` for hull i): a
// raster input is the picture itself, referenced relative to the hull file's folder; an SVG's
// rendering is written beside the hull file as "<hull name>.png" (atomically). Does nothing when
// `imported.texture` has no size (no texture asked for). Throws meko::Error naming a file it cannot
// write.
void attach_pictures(Imported& imported, const std::filesystem::path& input,
                     const std::vector<std::filesystem::path>& hull_files);
// A picture as PNG bytes (8-bit RGBA).
std::vector<std::byte> encode_png(const Picture& picture);

} // namespace meko::import
