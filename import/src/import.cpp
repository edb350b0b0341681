// From a file's outlines to hull sources: choice of contours, scale, name, meshgen's validation.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "meko/error.hpp"
#include "meko/import/import.hpp"
#include "number_text.hpp"
#include "outline_geometry.hpp"
#include "outline_repair.hpp"

namespace meko::import {
namespace {

std::vector<std::byte> read_bytes(const std::filesystem::path& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw Error(path.string(), "", "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string(), "", "cannot be read (missing or not permitted)");
    std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw Error(path.string(), "", "read failed");
    std::vector<std::byte> bytes(chars.size());
    std::transform(chars.begin(), chars.end(), bytes.begin(),
                   [](char c) { return static_cast<std::byte>(c); });
    return bytes;
}

// Metres per input unit: as given, or so that the chosen outlines are 1 m across.
double chosen_scale(std::span<const Outline> outlines, double given)
{
    if (given > 0.0) return given;
    const auto [lo, hi] = bounds_of(outlines);
    const double across = std::max(hi.x - lo.x, hi.y - lo.y);
    return across > 0.0 ? 1.0 / across : 1.0;
}

// Where hulls made at `scale` lie on the picture under their outlines; no size when there is none.
meshgen::HullTexture texture_map(const Outlines& outlines, double scale)
{
    meshgen::HullTexture texture;
    const PictureFrame& frame = outlines.frame;
    if (frame.width <= 0 || frame.height <= 0) return texture;
    texture.width = static_cast<std::uint32_t>(frame.width);
    texture.height = static_cast<std::uint32_t>(frame.height);
    texture.metres_per_pixel = frame.pixel * scale;
    texture.origin = frame.top_left * scale;
    // The picture's rim reaches past the hull by the simplification's tolerance plus what tracing at
    // the alpha threshold leaves outside: the anti-aliased pixels and the corners the tracer rounds,
    // up to a traced pixel.
    texture.skirt = (outlines.tolerance + outlines.grid.pixel) * scale;
    return texture;
}

std::string hull_name(std::string_view base, std::size_t index, std::size_t count)
{
    std::string name(base);
    if (count > 1) name += "-" + std::to_string(index + 1);
    return name;
}

std::string_view text_of(const std::vector<std::byte>& bytes)
{
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

} // namespace

Outlines read_outlines(const std::filesystem::path& path, const TraceOptions& options)
{
    const std::vector<std::byte> bytes = read_bytes(path);
    const std::string source = path.string();
    if (looks_like_svg(bytes)) return parse_svg(text_of(bytes), options, source);
    return trace_coverage(decode_image(bytes, source), options, source);
}

Imported make_hulls(const Outlines& outlines, const ImportOptions& options, std::string_view source,
                    std::string_view default_name)
{
    const std::size_t count =
        options.all ? outlines.outer.size() : std::min<std::size_t>(1, outlines.outer.size());
    const std::span<const Outline> chosen(outlines.outer.data(), count);
    Imported imported;
    imported.scale = chosen_scale(chosen, options.scale);
    imported.holes_dropped = outlines.holes;
    imported.unit = outlines.unit;
    imported.tolerance = outlines.tolerance;
    imported.grid = outlines.grid;
    imported.warnings = outlines.warnings;
    if (options.texture) imported.texture = texture_map(outlines, imported.scale);
    const std::string base = options.name.empty() ? std::string(default_name) : options.name;
    for (std::size_t i = 0; i < count; ++i) {
        const std::string label =
            std::string(source) + (count > 1 ? " (shape " + std::to_string(i + 1) + ")" : "");
        if (chosen[i].size() > meshgen::max_hull_vertices)
            throw Error(label, "hull",
                        std::to_string(chosen[i].size()) + " vertices, more than " +
                            std::to_string(meshgen::max_hull_vertices) + "; raise --tolerance");
        std::vector<Vec2> scaled;
        scaled.reserve(chosen[i].size());
        for (const Vec2 p : chosen[i]) scaled.push_back(p * imported.scale);
        meshgen::HullSource hull;
        hull.name = hull_name(base, i, count);
        Repair repair = repaired(std::move(scaled));
        if (repair.pieces_dropped > 0) {
            const double kept = std::abs(signed_area(repair.outline));
            const double share = 100.0 * repair.area_dropped / std::max(kept + repair.area_dropped, 1e-300);
            imported.warnings.push_back(
                (count > 1 ? "shape " + std::to_string(i + 1) + ": " : std::string()) +
                "the outline touched itself: " + std::to_string(repair.pieces_dropped) +
                " piece(s) cut off there, " + number(share) + "% of its area (the larger side kept)");
        }
        hull.hull = meshgen::normalised_hull(std::move(repair.outline), label);
        imported.hulls.push_back(std::move(hull));
    }
    return imported;
}

Imported import_file(const std::filesystem::path& path, const ImportOptions& options)
{
    validate_options(options);
    const std::vector<std::byte> bytes = read_bytes(path);
    const std::string source = path.string();
    const bool svg = looks_like_svg(bytes);
    Outlines outlines = svg ? parse_svg(text_of(bytes), options.trace, source)
                            : trace_coverage(decode_image(bytes, source), options.trace, source);
    Picture picture;
    if (svg && options.texture) {
        PlacedPicture placed =
            render_svg_picture(text_of(bytes), outlines.grid, options.texture_size, source);
        picture = std::move(placed.picture);
        outlines.frame = placed.frame;
    }
    std::string stem = path.filename().string();
    stem = stem.substr(0, stem.find('.'));
    Imported imported = make_hulls(outlines, options, source, stem.empty() ? "imported" : stem);
    imported.picture = std::move(picture);
    return imported;
}

void validate_options(const ImportOptions& options)
{
    const TraceOptions& t = options.trace;
    if (!(t.threshold > 0.0 && t.threshold <= 1.0))
        throw Error("--threshold", "", "must be in (0, 1], got " + number(t.threshold));
    if (!(t.tolerance >= 0.0 && std::isfinite(t.tolerance)))
        throw Error("--tolerance", "",
                    "must be a positive number (or 0 for 1/500 of the picture), got " + number(t.tolerance));
    if (!(t.smoothness >= 0.0 && t.smoothness <= 1.3334))
        throw Error("--smoothness", "", "must be in [0, 1.3334], got " + number(t.smoothness));
    if (!(options.scale >= 0.0 && std::isfinite(options.scale)))
        throw Error("--scale", "", "must be positive (or 0 for 1 m across), got " + number(options.scale));
    if (options.texture_size < min_texture_size || options.texture_size > max_texture_size)
        throw Error("--texture-size", "",
                    "must be a whole number of pixels in [" + std::to_string(min_texture_size) + ", " +
                        std::to_string(max_texture_size) + "], got " + std::to_string(options.texture_size));
}

} // namespace meko::import
