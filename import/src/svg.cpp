// SVG through svgpp (Debian's libsvgpp) over its bundled rapidxml_ns parser: every path command
// (relative, shorthand, quadratic and arcs reach us as absolute lines and cubics), the basic shapes
// (as paths) and the transform attribute of every element on the way.

#include <rapidxml_ns/rapidxml_ns.hpp>
#include <svgpp/policy/xml/rapidxml_ns.hpp>
#include <svgpp/svgpp.hpp>

#include <array>
#include <cctype>
#include <cmath>

#include "bezier.hpp"
#include "meko/error.hpp"
#include "meko/import/outlines.hpp"
#include "outline_geometry.hpp"
#include "simplify.hpp"

namespace meko::import {
namespace {

// An affine map x' = a x + c y + e, y' = b x + d y + f, as SVG writes matrices.
using Affine = std::array<double, 6>;

Affine compose(const Affine& outer, const Affine& inner)
{
    const auto [a, b, c, d, e, f] = outer;
    const auto [A, B, C, D, E, F] = inner;
    return {a * A + c * B, b * A + d * B, a * C + c * D, b * C + d * D, a * E + c * F + e, b * E + d * F + f};
}

// What the traversal collects: closed subpaths in user units, y still down.
struct Collected {
    std::vector<Outline> subpaths;
    double flatten_tolerance = 0.1;
};

// The context of one element: its transform to user space and the subpath being drawn.
class Context {
public:
    explicit Context(Collected& collected) : mCollected(&collected) {}
    Context(const Context& parent) : mCollected(parent.mCollected), mTransform(parent.mTransform) {}
    Context& operator=(const Context&) = delete;

    void on_exit_element() { close(); }
    void transform_matrix(const boost::array<double, 6>& m)
    {
        mTransform = compose(mTransform, {m[0], m[1], m[2], m[3], m[4], m[5]});
    }

    void path_move_to(double x, double y, svgpp::tag::coordinate::absolute)
    {
        close();
        mStart = mCurrent = mapped(x, y);
        mSubpath.push_back(mCurrent);
    }
    void path_line_to(double x, double y, svgpp::tag::coordinate::absolute)
    {
        begin();
        mCurrent = mapped(x, y);
        mSubpath.push_back(mCurrent);
    }
    void path_cubic_bezier_to(double x1, double y1, double x2, double y2, double x, double y,
                              svgpp::tag::coordinate::absolute)
    {
        begin();
        const Vec2 end = mapped(x, y);
        flatten_cubic(mCurrent, mapped(x1, y1), mapped(x2, y2), end, mCollected->flatten_tolerance, mSubpath);
        mCurrent = end;
    }
    void path_close_subpath() { close(); }
    void path_exit() { close(); }

private:
    Vec2 mapped(double x, double y) const
    {
        const auto [a, b, c, d, e, f] = mTransform;
        return {a * x + c * y + e, b * x + d * y + f};
    }
    // A drawing command after a close starts a new subpath at the closed one's start.
    void begin()
    {
        if (mSubpath.empty()) mSubpath.push_back(mCurrent);
    }
    // Ends the current subpath; an open one is closed as SVG fills it.
    void close()
    {
        if (mSubpath.size() >= 3) mCollected->subpaths.push_back(std::move(mSubpath));
        mSubpath.clear();
        mCurrent = mStart;
    }

    Collected* mCollected;
    Affine mTransform{1, 0, 0, 1, 0, 0};
    Outline mSubpath;
    Vec2 mStart;
    Vec2 mCurrent;
};

// Every element gets a context of its own on the stack, copied from its parent's.
struct ChildContexts {
    template <class ParentContext, class ElementTag>
    struct apply {
        using type = svgpp::factory::context::on_stack<Context>;
    };
};

using ProcessedElements =
    boost::mpl::fold<svgpp::traits::shape_elements,
                     boost::mpl::set<svgpp::tag::element::svg, svgpp::tag::element::g>::type,
                     boost::mpl::insert<boost::mpl::_1, boost::mpl::_2>>::type;
using ProcessedAttributes =
    boost::mpl::insert<svgpp::traits::shapes_attributes_by_element, svgpp::tag::attribute::transform>::type;

using Traversal = svgpp::document_traversal<
    svgpp::processed_elements<ProcessedElements>, svgpp::processed_attributes<ProcessedAttributes>,
    svgpp::path_policy<svgpp::policy::path::minimal>, svgpp::context_factories<ChildContexts>>;

// Subpaths inside an odd number of others are holes; the rest are outer contours.
Outlines classified(std::vector<Outline> subpaths)
{
    std::vector<int> depth(subpaths.size(), 0);
    for (std::size_t i = 0; i < subpaths.size(); ++i)
        for (std::size_t j = 0; j < subpaths.size(); ++j)
            if (j != i && std::abs(signed_area(subpaths[j])) > std::abs(signed_area(subpaths[i])) &&
                contains(subpaths[j], subpaths[i].front()))
                ++depth[i];
    Outlines outlines;
    outlines.unit = "SVG unit";
    for (std::size_t i = 0; i < subpaths.size(); ++i) {
        if (depth[i] % 2 == 0)
            outlines.outer.push_back(std::move(subpaths[i]));
        else
            ++outlines.holes;
    }
    return outlines;
}

std::vector<Outline> collect_subpaths(std::string_view text, double flatten_tolerance,
                                      const std::string& name)
{
    std::vector<char> buffer(text.begin(), text.end());
    buffer.push_back('\0');
    rapidxml_ns::xml_document<> document;
    try {
        document.parse<0>(buffer.data());
    } catch (const std::exception& e) {
        throw Error(name, "", std::string("not an SVG file: XML: ") + e.what());
    }
    const rapidxml_ns::xml_node<>* root = document.first_node("svg");
    if (!root) throw Error(name, "", "not an SVG file: no <svg> root element");
    Collected collected;
    collected.flatten_tolerance = flatten_tolerance;
    Context context(collected);
    try {
        Traversal::load_document(root, context);
    } catch (const std::exception& e) {
        throw Error(name, "", std::string("SVG: ") + e.what());
    }
    return collected.subpaths;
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
    std::vector<Outline> subpaths = collect_subpaths(text, 0.1 * options.tolerance, name);
    for (Outline& subpath : subpaths) {
        for (Vec2& p : subpath) p.y = -p.y; // SVG's y grows downwards, a hull's upwards
        subpath = without_repeats(std::move(subpath), 1e-9);
    }
    std::erase_if(subpaths,
                  [](const Outline& s) { return s.size() < 3 || std::abs(signed_area(s)) < 1e-12; });
    if (subpaths.empty())
        throw Error(name, "", "holds no shape with an area (path, rect, circle, ellipse, polygon)");
    Outlines outlines = classified(std::move(subpaths));
    for (Outline& outline : outlines.outer) outline = simplified(outline, 0.9 * options.tolerance);
    sort_largest_first(outlines.outer);
    return outlines;
}

} // namespace meko::import
