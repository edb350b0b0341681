// SVG through a real renderer (librsvg, Debian's librsvg2): the picture is drawn as any SVG viewer
// draws it (fills, strokes and their widths, transforms, use/defs, clip paths, text, CSS, viewBox
// and units), then its alpha is traced like a sprite's. The outline is the silhouette of what is
// drawn, not of the shapes' centre lines.

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "meko/error.hpp"
#include "meko/import/outlines.hpp"
#include "number_text.hpp"

namespace meko::import {
namespace {

// A pixel of the rendering is this share of the tolerance, so the traced staircase stays well
// inside it...
constexpr double pixels_per_tolerance = 4.0;
// ...unless the drawing's longer side would then pass this many pixels: the cap bounds memory
// (a 4,096 x 4,096 coverage is 64 MiB) and time; the outline is then within about a pixel.
constexpr double max_render_pixels = 4096.0;
// Lengths in physical units (mm, in, pt) become CSS pixels at this many per inch.
constexpr double css_pixels_per_inch = 96.0;
// Transparent pixels around the drawing, so that no shape touches the image's edge.
constexpr int margin_pixels = 2;

struct HandleUnref {
    void operator()(RsvgHandle* handle) const { g_object_unref(handle); }
};
struct SurfaceDestroy {
    void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
struct ContextDestroy {
    void operator()(cairo_t* context) const { cairo_destroy(context); }
};
using Handle = std::unique_ptr<RsvgHandle, HandleUnref>;

// The message of a GLib error, which it frees.
std::string message_of(GError* error)
{
    std::string message = error != nullptr ? error->message : "unknown error";
    g_clear_error(&error);
    std::replace(message.begin(), message.end(), '\n', ' ');
    return message;
}

Handle parsed(std::string_view text, const std::string& name)
{
    GError* error = nullptr;
    Handle handle(
        rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(text.data()), text.size(), &error));
    if (!handle) throw Error(name, "", "not an SVG file (XML or SVG error): " + message_of(error));
    // CSS's 96 pixels per inch, as browsers and rsvg-convert use (librsvg's own default is 90).
    rsvg_handle_set_dpi(handle.get(), css_pixels_per_inch);
    return handle;
}

// The document's viewport in CSS pixels: its intrinsic size, or its viewBox's size when it gives
// no absolute width and height; none when it has neither.
std::optional<RsvgRectangle> viewport_of(RsvgHandle* handle)
{
    gdouble width = 0.0;
    gdouble height = 0.0;
    if (rsvg_handle_get_intrinsic_size_in_pixels(handle, &width, &height) && width > 0.0 && height > 0.0)
        return RsvgRectangle{0.0, 0.0, width, height};
    gboolean has_width = FALSE;
    gboolean has_height = FALSE;
    gboolean has_viewbox = FALSE;
    RsvgLength w{};
    RsvgLength h{};
    RsvgRectangle viewbox{};
    rsvg_handle_get_intrinsic_dimensions(handle, &has_width, &w, &has_height, &h, &has_viewbox, &viewbox);
    if (has_viewbox && viewbox.width > 0.0 && viewbox.height > 0.0)
        return RsvgRectangle{0.0, 0.0, viewbox.width, viewbox.height};
    return std::nullopt;
}

// What gets rendered: the viewport the document is fitted to, and the part of it that is drawn.
struct Drawing {
    RsvgRectangle viewport;
    RsvgRectangle drawn; // the ink, clipped to the viewport when the document has one
};

RsvgRectangle intersection(const RsvgRectangle& a, const RsvgRectangle& b)
{
    const double x0 = std::max(a.x, b.x);
    const double y0 = std::max(a.y, b.y);
    const double x1 = std::min(a.x + a.width, b.x + b.width);
    const double y1 = std::min(a.y + a.height, b.y + b.height);
    return {x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

Drawing drawing_of(RsvgHandle* handle, const std::string& name)
{
    const std::optional<RsvgRectangle> viewport = viewport_of(handle);
    // Without a size or a viewBox a document is drawn in its own user units: any viewport will do
    // for the ink, which is then taken whole.
    Drawing drawing{viewport.value_or(RsvgRectangle{0.0, 0.0, 1.0, 1.0}), {}};
    RsvgRectangle ink{};
    RsvgRectangle logical{};
    GError* error = nullptr;
    if (!rsvg_handle_get_geometry_for_layer(handle, nullptr, &drawing.viewport, &ink, &logical, &error))
        throw Error(name, "", "SVG: " + message_of(error));
    drawing.drawn = viewport ? intersection(ink, *viewport) : ink;
    if (!(drawing.drawn.width > 0.0 && drawing.drawn.height > 0.0))
        throw Error(name, "",
                    viewport ? "draws nothing visible inside its viewport" : "draws nothing visible");
    return drawing;
}

// The rendered picture as coverage (its alpha), with the map back to CSS pixels.
struct Rendering {
    Coverage coverage;
    double unit_per_pixel = 1.0;
    RsvgRectangle drawn{};
};

Coverage alpha_of(cairo_surface_t* surface)
{
    cairo_surface_flush(surface);
    Coverage coverage;
    coverage.width = cairo_image_surface_get_width(surface);
    coverage.height = cairo_image_surface_get_height(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    coverage.values.resize(static_cast<std::size_t>(coverage.width) * coverage.height);
    for (int y = 0; y < coverage.height; ++y)
        for (int x = 0; x < coverage.width; ++x)
            coverage.values[static_cast<std::size_t>(y) * coverage.width + x] =
                static_cast<float>(data[static_cast<std::size_t>(y) * stride + x]) / 255.0f;
    return coverage;
}

// Cairo's premultiplied native-endian ARGB as straight RGBA bytes.
Picture straight_rgba(cairo_surface_t* surface)
{
    cairo_surface_flush(surface);
    Picture picture;
    picture.width = cairo_image_surface_get_width(surface);
    picture.height = cairo_image_surface_get_height(surface);
    const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface));
    const unsigned char* data = cairo_image_surface_get_data(surface);
    picture.rgba.resize(4 * static_cast<std::size_t>(picture.width) *
                        static_cast<std::size_t>(picture.height));
    std::uint8_t* out = picture.rgba.data();
    for (int y = 0; y < picture.height; ++y)
        for (int x = 0; x < picture.width; ++x, out += 4) {
            std::uint32_t argb = 0;
            std::memcpy(&argb, data + static_cast<std::size_t>(y) * stride + 4 * static_cast<std::size_t>(x),
                        4);
            const std::uint32_t a = argb >> 24;
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t premultiplied = (argb >> (16 - 8 * c)) & 0xFFu;
                out[c] = static_cast<std::uint8_t>(
                    a == 0 ? 0 : std::min(255u, (premultiplied * 255u + a / 2) / a));
            }
            out[3] = static_cast<std::uint8_t>(a);
        }
    return picture;
}

// The finest pixel a drawing is rendered at (CSS pixels).
double finest_pixel(const Drawing& drawing)
{
    return std::max(drawing.drawn.width, drawing.drawn.height) / max_render_pixels;
}

Rendering rendered(RsvgHandle* handle, const Drawing& drawing, double pixel, const std::string& name)
{
    Rendering rendering;
    rendering.drawn = drawing.drawn;
    rendering.unit_per_pixel = std::max(pixel, finest_pixel(drawing));
    const double p = rendering.unit_per_pixel;
    const int width = static_cast<int>(std::ceil(drawing.drawn.width / p)) + 2 * margin_pixels;
    const int height = static_cast<int>(std::ceil(drawing.drawn.height / p)) + 2 * margin_pixels;
    std::unique_ptr<cairo_surface_t, SurfaceDestroy> surface(
        cairo_image_surface_create(CAIRO_FORMAT_A8, width, height));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
        throw Error(name, "",
                    "out of memory for a " + std::to_string(width) + " x " + std::to_string(height) +
                        " rendering");
    std::unique_ptr<cairo_t, ContextDestroy> context(cairo_create(surface.get()));
    cairo_scale(context.get(), 1.0 / p, 1.0 / p);
    cairo_translate(context.get(), margin_pixels * p - drawing.drawn.x, margin_pixels * p - drawing.drawn.y);
    GError* error = nullptr;
    if (!rsvg_handle_render_document(handle, context.get(), &drawing.viewport, &error))
        throw Error(name, "", "SVG: " + message_of(error));
    rendering.coverage = alpha_of(surface.get());
    return rendering;
}

// A traced point (rendering pixels, y up from the rendering's bottom edge) in CSS pixels, y up.
Vec2 in_svg_units(Vec2 traced, const Rendering& rendering)
{
    const double p = rendering.unit_per_pixel;
    const double x = rendering.drawn.x + (traced.x - margin_pixels) * p;
    const double y_down = rendering.drawn.y + (rendering.coverage.height - traced.y - margin_pixels) * p;
    return {x, -y_down}; // SVG's y grows downwards, a hull's upwards
}

// Whether less than three quarters of what a rendering draws (its alpha summed) is in pixels as
// opaque as the threshold: lines thinner than the pixel (hairlines) stay faint, or reach the
// threshold only where they cross.
bool mostly_faint(const Coverage& coverage, double threshold)
{
    double drawn = 0.0;
    double solid = 0.0;
    for (const float alpha : coverage.values) {
        drawn += alpha;
        if (alpha >= threshold) solid += alpha;
    }
    return drawn > 0.0 && solid < 0.75 * drawn;
}

} // namespace

bool looks_like_svg(std::span<const std::byte> bytes)
{
    std::size_t i = 0;
    if (bytes.size() >= 3 && bytes[0] == std::byte{0xEF} && bytes[1] == std::byte{0xBB} &&
        bytes[2] == std::byte{0xBF})
        i = 3;
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    return i < bytes.size() && bytes[i] == std::byte{'<'};
}

Outlines parse_svg(std::string_view text, const TraceOptions& options, std::string_view source)
{
    const std::string name(source);
    const Handle handle = parsed(text, name);
    const Drawing drawing = drawing_of(handle.get(), name);
    const double tolerance =
        resolved_tolerance(options.tolerance, std::max(drawing.drawn.width, drawing.drawn.height), false);
    Rendering rendering = rendered(handle.get(), drawing, tolerance / pixels_per_tolerance, name);
    if (rendering.unit_per_pixel > 1.01 * finest_pixel(drawing) &&
        mostly_faint(rendering.coverage, options.threshold))
        rendering = rendered(handle.get(), drawing, finest_pixel(drawing), name);
    const bool visible = std::any_of(rendering.coverage.values.begin(), rendering.coverage.values.end(),
                                     [&](float alpha) { return alpha >= options.threshold; });
    if (!visible)
        throw Error(name, "",
                    "draws nothing visible: no pixel is opaque enough (alpha " + number(options.threshold) +
                        ")");
    TraceOptions in_pixels = options;
    in_pixels.tolerance = tolerance / rendering.unit_per_pixel;
    Outlines outlines = trace_coverage(rendering.coverage, in_pixels, source);
    for (Outline& outline : outlines.outer)
        for (Vec2& p : outline) p = in_svg_units(p, rendering);
    const double p = rendering.unit_per_pixel;
    outlines.unit = "SVG unit";
    outlines.width = 0.0;
    outlines.height = 0.0;
    outlines.tolerance = tolerance;
    outlines.grid = {rendering.coverage.width, rendering.coverage.height, p,
                     rendering.drawn.x - margin_pixels * p, rendering.drawn.y - margin_pixels * p};
    outlines.frame = {outlines.grid.columns, outlines.grid.rows, p, {outlines.grid.x, -outlines.grid.y}};
    return outlines;
}

PlacedPicture render_svg_picture(std::string_view text, const Grid& grid, int longer_side,
                                 std::string_view source)
{
    const std::string name(source);
    const Handle handle = parsed(text, name);
    const Drawing drawing = drawing_of(handle.get(), name);
    const double across = grid.pixel * std::max(grid.columns, grid.rows);
    const double p = across / longer_side;
    PlacedPicture placed;
    placed.frame = {std::max(1, static_cast<int>(std::lround(grid.columns * grid.pixel / p))),
                    std::max(1, static_cast<int>(std::lround(grid.rows * grid.pixel / p))),
                    p,
                    {grid.x, -grid.y}};
    std::unique_ptr<cairo_surface_t, SurfaceDestroy> surface(
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, placed.frame.width, placed.frame.height));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
        throw Error(name, "",
                    "out of memory for a " + std::to_string(placed.frame.width) + " x " +
                        std::to_string(placed.frame.height) + " picture");
    std::unique_ptr<cairo_t, ContextDestroy> context(cairo_create(surface.get()));
    cairo_scale(context.get(), 1.0 / p, 1.0 / p);
    cairo_translate(context.get(), -grid.x, -grid.y);
    GError* error = nullptr;
    if (!rsvg_handle_render_document(handle.get(), context.get(), &drawing.viewport, &error))
        throw Error(name, "", "SVG: " + message_of(error));
    placed.picture = straight_rgba(surface.get());
    return placed;
}

} // namespace meko::import
