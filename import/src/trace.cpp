// Tracing a thresholded raster with potrace (Debian's libpotrace).

#include <potracelib.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "bezier.hpp"
#include "meko/error.hpp"
#include "meko/import/outlines.hpp"
#include "number_text.hpp"
#include "outline_geometry.hpp"
#include "simplify.hpp"

namespace meko::import {
namespace {

constexpr int word_bits = static_cast<int>(8 * sizeof(potrace_word));

// A potrace bitmap of the pixels whose coverage reaches the threshold. potrace's scanline 0 is the
// bottom row (y up), so image row r (rows grow downwards) goes to scanline height - 1 - r.
struct Bitmap {
    std::vector<potrace_word> words;
    potrace_bitmap_t bitmap{};
    std::size_t inside = 0; // pixels set
};

std::unique_ptr<Bitmap> threshold_bitmap(const Coverage& coverage, double threshold)
{
    auto bits = std::make_unique<Bitmap>();
    const int dy = (coverage.width + word_bits - 1) / word_bits;
    bits->words.assign(static_cast<std::size_t>(dy) * coverage.height, 0);
    for (int row = 0; row < coverage.height; ++row) {
        potrace_word* line = bits->words.data() + static_cast<std::size_t>(coverage.height - 1 - row) * dy;
        for (int x = 0; x < coverage.width; ++x) {
            if (coverage.at(x, row) < threshold) continue;
            line[x / word_bits] |= potrace_word{1} << (word_bits - 1 - x % word_bits);
            ++bits->inside;
        }
    }
    bits->bitmap = {coverage.width, coverage.height, dy, bits->words.data()};
    return bits;
}

struct ParamFree {
    void operator()(potrace_param_t* p) const { potrace_param_free(p); }
};
struct StateFree {
    void operator()(potrace_state_t* s) const { potrace_state_free(s); }
};

Vec2 point(const potrace_dpoint_t& p)
{
    return {p.x, p.y};
}

// One potrace path as a polyline: corners as they are, curves flattened to `tolerance`.
Outline flattened(const potrace_curve_t& curve, double tolerance)
{
    Outline out;
    if (curve.n == 0) return out;
    Vec2 current = point(curve.c[curve.n - 1][2]);
    for (int i = 0; i < curve.n; ++i) {
        const potrace_dpoint_t* c = curve.c[i];
        if (curve.tag[i] == POTRACE_CORNER) {
            out.push_back(point(c[1]));
            out.push_back(point(c[2]));
        } else {
            flatten_cubic(current, point(c[0]), point(c[1]), point(c[2]), tolerance, out);
        }
        current = point(c[2]);
    }
    return out;
}

// Share of the pixels beyond which an opaque picture gives no clear shape from its darkness:
// mid-grey ones (coverage in [0.25, 0.75], neither ink nor paper), or dark ones (the "shape" is the
// whole picture, as with a dark background).
constexpr double unclear_grey_share = 0.1;
constexpr double unclear_dark_share = 0.9;

// A warning line when coverage from luminance does not separate a shape from its background.
std::string unclear_shape(const Coverage& coverage, std::size_t inside)
{
    if (coverage.from_alpha) return {};
    const auto count = static_cast<double>(coverage.values.size());
    const auto grey = static_cast<double>(std::count_if(coverage.values.begin(), coverage.values.end(),
                                                        [](float c) { return c >= 0.25f && c <= 0.75f; }));
    const auto percent = [&](double n) { return number(std::round(1000.0 * n / count) / 10.0) + "%"; };
    const std::string opaque = "opaque picture (no transparency) traced by its darkness, but ";
    const std::string advice = "; give it an alpha channel, or try --threshold";
    if (grey > unclear_grey_share * count)
        return opaque + percent(grey) + " of its pixels are mid-grey: no clear shape" + advice;
    if (static_cast<double>(inside) > unclear_dark_share * count)
        return opaque + percent(static_cast<double>(inside)) +
               " of its pixels are dark: the shape is the whole picture" + advice;
    return {};
}

} // namespace

double resolved_tolerance(double given, double longer_side, bool raster)
{
    if (given > 0.0) return given;
    const double relative = relative_tolerance * longer_side;
    return raster ? std::min(1.0, relative) : relative;
}

Outlines trace_coverage(const Coverage& coverage, const TraceOptions& options, std::string_view source)
{
    const std::string name(source);
    const auto bits = threshold_bitmap(coverage, options.threshold);
    if (bits->inside == 0)
        throw Error(name, "",
                    std::string(coverage.from_alpha ? "fully transparent" : "blank (no dark pixel)") +
                        ": no pixel reaches the threshold " + number(options.threshold));
    std::unique_ptr<potrace_param_t, ParamFree> param(potrace_param_default());
    if (!param) throw Error(name, "", "out of memory for the tracer");
    param->alphamax = options.smoothness;
    // Pixels touching only at a corner are separate shapes (4-connected regions), as a flood fill
    // finds them: potrace joins them by default when the white around them is the minority.
    param->turnpolicy = POTRACE_TURNPOLICY_WHITE;
    std::unique_ptr<potrace_state_t, StateFree> state(potrace_trace(param.get(), &bits->bitmap));
    if (!state || state->status != POTRACE_STATUS_OK)
        throw Error(name, "", "the tracer failed (out of memory?)");

    Outlines outlines;
    outlines.width = coverage.width;
    outlines.height = coverage.height;
    outlines.tolerance =
        resolved_tolerance(options.tolerance, std::max(coverage.width, coverage.height), true);
    outlines.grid = {coverage.width, coverage.height, 1.0, 0.0, 0.0};
    // Outlines have y up from the image's bottom-left corner, so its top-left corner is at y = height.
    outlines.frame = {coverage.width, coverage.height, 1.0, {0.0, static_cast<double>(coverage.height)}};
    if (std::string warning = unclear_shape(coverage, bits->inside); !warning.empty())
        outlines.warnings.push_back(std::move(warning));
    // Curves are flattened to a tenth of the tolerance, leaving the rest to the simplification.
    for (const potrace_path_t* path = state->plist; path; path = path->next) {
        if (path->sign == '-') {
            ++outlines.holes;
            continue;
        }
        Outline outline = without_repeats(flattened(path->curve, 0.1 * outlines.tolerance), 1e-9);
        outline = simplified(outline, 0.9 * outlines.tolerance);
        if (outline.size() >= 3) outlines.outer.push_back(std::move(outline));
    }
    if (outlines.outer.empty())
        throw Error(name, "", "no shape left after tracing (every region is smaller than 3 pixels)");
    sort_chosen_first(outlines.outer, 1.0);
    return outlines;
}

} // namespace meko::import
