// Textured triangles: pixel-centre sampling with the top-left rule, bilinear texels, "over" blending.
#include "meko/raster/texture.hpp"

#include <algorithm>
#include <cmath>

#include "meko/error.hpp"
#include "meko/raster/png.hpp"

namespace meko::raster {
namespace {

struct Premultiplied {
    double r = 0.0, g = 0.0, b = 0.0, a = 0.0; // channels in [0, 1], colour times alpha
};

Premultiplied premultiplied(Rgba c)
{
    const double a = c.a / 255.0;
    return {c.r / 255.0 * a, c.g / 255.0 * a, c.b / 255.0 * a, a};
}

std::uint8_t to_byte(double v)
{
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

Premultiplied sample(const Image& texture, Vec2 uv)
{
    const double x = uv.x * texture.width() - 0.5;
    const double y = uv.y * texture.height() - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double tx = x - fx, ty = y - fy;
    const auto clamp_x = [&](double v) {
        return static_cast<int>(std::clamp(v, 0.0, texture.width() - 1.0));
    };
    const auto clamp_y = [&](double v) {
        return static_cast<int>(std::clamp(v, 0.0, texture.height() - 1.0));
    };
    const int x0 = clamp_x(fx), x1 = clamp_x(fx + 1.0), y0 = clamp_y(fy), y1 = clamp_y(fy + 1.0);
    const Premultiplied c00 = premultiplied(texture.at(x0, y0)), c10 = premultiplied(texture.at(x1, y0));
    const Premultiplied c01 = premultiplied(texture.at(x0, y1)), c11 = premultiplied(texture.at(x1, y1));
    const auto mix = [&](double Premultiplied::*channel) {
        const double top = c00.*channel + (c10.*channel - c00.*channel) * tx;
        const double bottom = c01.*channel + (c11.*channel - c01.*channel) * tx;
        return top + (bottom - top) * ty;
    };
    return {mix(&Premultiplied::r), mix(&Premultiplied::g), mix(&Premultiplied::b), mix(&Premultiplied::a)};
}

void blend_over(Rgba& target, const Premultiplied& source)
{
    if (source.a <= 0.0) return;
    const Premultiplied below = premultiplied(target);
    const double keep = 1.0 - source.a;
    const double a = source.a + below.a * keep;
    const auto channel = [&](double s, double d) { return (s + d * keep) / a; };
    target = {to_byte(channel(source.r, below.r)), to_byte(channel(source.g, below.g)),
              to_byte(channel(source.b, below.b)), to_byte(a)};
}

// Twice the signed area of (a, b, p), computed from the edge's ends in one order whichever way it is
// given, so that a shared edge gives its two triangles exactly opposite values (the top-left rule
// then gives each pixel centre on it to exactly one of them).
double edge(Vec2 a, Vec2 b, Vec2 p)
{
    const bool ordered = a.x < b.x || (a.x == b.x && a.y < b.y);
    const Vec2 from = ordered ? a : b, to = ordered ? b : a;
    const double twice = (to.x - from.x) * (p.y - from.y) - (to.y - from.y) * (p.x - from.x);
    return ordered ? twice : -twice;
}

// Whether an edge's pixel centres belong to the triangle on its side (top-left rule: a top edge, or
// a left edge), for a triangle whose edge function is positive inside.
bool owns_edge(Vec2 a, Vec2 b)
{
    const Vec2 d = b - a;
    return d.y > 0.0 || (d.y == 0.0 && d.x < 0.0);
}

void fill_triangle(Image& target, const Vec2 p[3], const Vec2 uv[3], const Image& texture)
{
    const double area = edge(p[0], p[1], p[2]);
    if (area == 0.0 || !std::isfinite(area)) return;
    // Order so that the edge functions are positive inside.
    const int b = area > 0.0 ? 1 : 2, c = area > 0.0 ? 2 : 1;
    const Vec2 v[3] = {p[0], p[b], p[c]};
    const Vec2 t[3] = {uv[0], uv[b], uv[c]};
    const double twice = std::abs(area);
    const double lo_x = std::min({v[0].x, v[1].x, v[2].x}), hi_x = std::max({v[0].x, v[1].x, v[2].x});
    const double lo_y = std::min({v[0].y, v[1].y, v[2].y}), hi_y = std::max({v[0].y, v[1].y, v[2].y});
    const int x0 = std::max(0, static_cast<int>(std::ceil(lo_x - 0.5)));
    const int x1 = std::min(target.width() - 1, static_cast<int>(std::floor(hi_x - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(lo_y - 0.5)));
    const int y1 = std::min(target.height() - 1, static_cast<int>(std::floor(hi_y - 0.5)));
    const bool own[3] = {owns_edge(v[1], v[2]), owns_edge(v[2], v[0]), owns_edge(v[0], v[1])};
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const Vec2 centre{x + 0.5, y + 0.5};
            const double w[3] = {edge(v[1], v[2], centre), edge(v[2], v[0], centre),
                                 edge(v[0], v[1], centre)};
            bool inside = true;
            for (int k = 0; k < 3; ++k) inside = inside && (w[k] > 0.0 || (w[k] == 0.0 && own[k]));
            if (!inside) continue;
            const Vec2 at = (t[0] * w[0] + t[1] * w[1] + t[2] * w[2]) / twice;
            blend_over(target.at(x, y), sample(texture, at));
        }
    }
}

} // namespace

Rgba sample_bilinear(const Image& texture, Vec2 uv)
{
    const Premultiplied c = sample(texture, uv);
    if (c.a <= 0.0) return {0, 0, 0, 0};
    return {to_byte(c.r / c.a), to_byte(c.g / c.a), to_byte(c.b / c.a), to_byte(c.a)};
}

std::vector<std::filesystem::path> texture_folders(const Scene& scene, const World& world,
                                                   const RenderGeometry& geometry)
{
    std::vector<std::filesystem::path> folders(geometry.textures.size());
    const std::size_t bodies = std::min({world.bodies().size(), scene.bodies.size(), geometry.bodies.size()});
    for (std::size_t b = 0; b < bodies; ++b) {
        const std::uint32_t texture = geometry.bodies[b].texture;
        if (texture != no_texture && folders[texture].empty())
            folders[texture] = resolve_asset_path(scene, scene.bodies[b]).parent_path();
    }
    return folders;
}

std::vector<Image> read_textures(std::span<const std::string> references,
                                 std::span<const std::filesystem::path> folders)
{
    std::vector<Image> pictures;
    for (std::size_t k = 0; k < references.size(); ++k) {
        const std::filesystem::path path = folders[k] / std::filesystem::path(references[k]);
        try {
            pictures.push_back(read_png(path));
        } catch (const Error& e) {
            throw Error(path.string(), "texture.image", "cannot read the body's picture: " + e.problem());
        }
    }
    return pictures;
}

void fill_textured_triangles(Image& target, std::span<const Vec2> points, std::span<const Vec2> coords,
                             std::span<const std::uint32_t> indices, const Image& texture)
{
    if (texture.width() == 0 || texture.height() == 0) return;
    for (std::size_t k = 0; k + 2 < indices.size(); k += 3) {
        const Vec2 p[3] = {points[indices[k]], points[indices[k + 1]], points[indices[k + 2]]};
        const Vec2 uv[3] = {coords[indices[k]], coords[indices[k + 1]], coords[indices[k + 2]]};
        fill_triangle(target, p, uv, texture);
    }
}

} // namespace meko::raster
