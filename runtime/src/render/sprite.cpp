// Sprites: a textured body's fill triangles plus a skirt along its hull (docs/rendering.md,
// "Sprites"). The skirt's coordinates are extrapolated once from the rest picture; its points are
// extruded from the current hull every frame.
#include <algorithm>
#include <cmath>

#include "meko/render_geometry.hpp"

namespace meko {
namespace {

// The outward unit normal of edge a -> b of a loop that runs counter-clockwise (`ccw`) or clockwise;
// zero for an edge of no length.
Vec2 outward_normal(Vec2 a, Vec2 b, bool ccw)
{
    const Vec2 e = b - a;
    const double n = length(e);
    if (!(n > 0.0)) return {};
    return ccw ? Vec2{e.y / n, -e.x / n} : Vec2{-e.y / n, e.x / n};
}

// The miter offset of vertex `at` between edges from `before` and to `after`: `width` from both
// edges, the miter at most twice the width at sharp corners.
Vec2 skirt_offset(Vec2 before, Vec2 at, Vec2 after, double width, bool ccw)
{
    const Vec2 in = outward_normal(before, at, ccw);
    const Vec2 out = outward_normal(at, after, ccw);
    Vec2 miter = in + out;
    const double n = length(miter);
    if (!(n > 1e-9)) return (length(out) > 0.0 ? out : in) * width; // a spike folding back on itself
    miter = miter / n;
    const double cosine = std::max(dot(miter, length(out) > 0.0 ? out : in), 0.5);
    return miter * (width / cosine);
}

// Writes the skirt point of each hull point of `points` (indexed by `hull`) into `out`.
void extrude(std::span<const Vec2> points, std::span<const std::uint32_t> hull, double width, bool ccw,
             Vec2* out)
{
    const std::size_t n = hull.size();
    for (std::size_t k = 0; k < n; ++k) {
        const Vec2 before = points[hull[(k + n - 1) % n]];
        const Vec2 at = points[hull[k]];
        const Vec2 after = points[hull[(k + 1) % n]];
        out[k] = at + skirt_offset(before, at, after, width, ccw);
    }
}

// The index of `image` in the geometry's list of pictures, added when new.
std::uint32_t texture_index(std::vector<std::string>& textures, const std::string& image)
{
    const auto found = std::find(textures.begin(), textures.end(), image);
    if (found != textures.end()) return static_cast<std::uint32_t>(found - textures.begin());
    textures.push_back(image);
    return static_cast<std::uint32_t>(textures.size() - 1);
}

} // namespace

void RenderGeometryBuilder::add_sprite(BodyRenderRange& range, const AssetTexture& texture,
                                       std::span<const AssetTriangle> triangles,
                                       std::vector<std::uint32_t> hull, double skirt_width)
{
    RenderGeometry& g = mGeometry;
    const auto first = static_cast<std::uint32_t>(g.sprite_points.size());
    const auto particles = static_cast<std::uint32_t>(texture.coords.size());
    const auto hull_count = static_cast<std::uint32_t>(hull.size());
    range.first_sprite_point = first;
    range.sprite_point_count = particles + hull_count;
    range.texture = texture_index(g.textures, texture.image);
    g.sprite_points.resize(first + range.sprite_point_count);
    // Coordinates: the particles' own, then the skirt's, extruded on the picture in pixels (y down:
    // the counter-clockwise hull runs clockwise there) and turned back into (u, v).
    g.sprite_coords.insert(g.sprite_coords.end(), texture.coords.begin(), texture.coords.end());
    std::vector<Vec2> pixels(texture.coords.size());
    for (std::size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = {texture.coords[i].x * texture.width, texture.coords[i].y * texture.height};
    std::vector<Vec2> rim(hull_count);
    extrude(pixels, hull, texture.skirt / texture.metres_per_pixel, false, rim.data());
    for (Vec2 p : rim) g.sprite_coords.push_back({p.x / texture.width, p.y / texture.height});

    range.first_sprite_index = static_cast<std::uint32_t>(g.sprite_indices.size());
    for (const AssetTriangle& t : triangles)
        g.sprite_indices.insert(g.sprite_indices.end(), {first + t.a, first + t.b, first + t.c});
    for (std::uint32_t k = 0; k < hull_count; ++k) {
        const std::uint32_t next = (k + 1) % hull_count;
        const std::uint32_t a = first + hull[k], b = first + hull[next];
        const std::uint32_t outer_a = first + particles + k, outer_b = first + particles + next;
        g.sprite_indices.insert(g.sprite_indices.end(), {a, outer_a, outer_b, a, outer_b, b});
    }
    range.sprite_index_count = static_cast<std::uint32_t>(g.sprite_indices.size()) - range.first_sprite_index;
    mSpriteBodies.push_back(static_cast<std::uint32_t>(g.bodies.size())); // the body being added
    mSkirtHulls.push_back(std::move(hull));
    mSkirtWidths.push_back(skirt_width);
}

void RenderGeometryBuilder::update_sprite(std::size_t sprite)
{
    const BodyRenderRange& range = mGeometry.bodies[mSpriteBodies[sprite]];
    const std::span<const Vec2> particles(mGeometry.particles.data() + range.first_particle,
                                          range.particle_count);
    Vec2* out = mGeometry.sprite_points.data() + range.first_sprite_point;
    std::copy(particles.begin(), particles.end(), out);
    extrude(particles, mSkirtHulls[sprite], mSkirtWidths[sprite], true, out + range.particle_count);
}

} // namespace meko
