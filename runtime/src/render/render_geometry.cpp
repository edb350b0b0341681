#include "meko/render_geometry.hpp"

#include <algorithm>

namespace meko {

RenderGeometryBuilder::RenderGeometryBuilder(int segments_per_spring)
    : mSegments(segments_per_spring < 2 ? 2 : segments_per_spring)
{
}

std::size_t RenderGeometryBuilder::add_body(const Asset& asset, double scale, ShapeKeeping keeping)
{
    RenderGeometry& g = mGeometry;
    const BodyOutline& outline = mOutlines.emplace_back(asset, scale, keeping, mSegments);
    const auto first_particle = static_cast<std::uint32_t>(g.particles.size());
    BodyRenderRange range;
    range.first_particle = first_particle;
    range.particle_count = static_cast<std::uint32_t>(asset.positions.size());
    g.particles.insert(g.particles.end(), asset.positions.begin(), asset.positions.end());

    range.first_fill_index = static_cast<std::uint32_t>(g.fill_indices.size());
    for (const AssetTriangle& t : asset.triangles) {
        g.fill_indices.insert(g.fill_indices.end(),
                              {first_particle + t.a, first_particle + t.b, first_particle + t.c});
    }
    range.fill_index_count = static_cast<std::uint32_t>(g.fill_indices.size()) - range.first_fill_index;

    for (int kind = 0; kind < spring_kind_count; ++kind) {
        range.first_spring_index[kind] = static_cast<std::uint32_t>(g.spring_indices[kind].size());
    }
    for (const AssetSpring& spring : asset.springs) {
        auto& lines = g.spring_indices[static_cast<int>(spring.kind)];
        lines.insert(lines.end(), {first_particle + spring.i, first_particle + spring.j});
    }
    for (int kind = 0; kind < spring_kind_count; ++kind) {
        range.spring_index_count[kind] =
            static_cast<std::uint32_t>(g.spring_indices[kind].size()) - range.first_spring_index[kind];
    }

    range.first_outline_point = static_cast<std::uint32_t>(g.outline.size());
    range.outline_point_count = static_cast<std::uint32_t>(outline.point_count());
    g.outline.resize(g.outline.size() + outline.point_count());
    range.first_sprite_point = static_cast<std::uint32_t>(g.sprite_points.size());
    range.first_sprite_index = static_cast<std::uint32_t>(g.sprite_indices.size());
    if (asset.texture.textured())
        add_sprite(range, asset.texture, asset.triangles, asset.hull, asset.texture.skirt * scale);
    g.bodies.push_back(range);
    if (range.sprite_point_count != 0) update_sprite(mSpriteBodies.size() - 1); // at rest until updated
    return mOutlines.size() - 1;
}

void RenderGeometryBuilder::update_body(std::size_t body, std::span<const Vec2> particles)
{
    const BodyRenderRange& range = mGeometry.bodies[body];
    std::copy_n(particles.begin(), range.particle_count, mGeometry.particles.begin() + range.first_particle);
    mOutlines[body].build(
        particles,
        std::span(mGeometry.outline).subspan(range.first_outline_point, range.outline_point_count));
    if (range.sprite_point_count == 0) return;
    const auto sprite =
        std::find(mSpriteBodies.begin(), mSpriteBodies.end(), static_cast<std::uint32_t>(body));
    update_sprite(static_cast<std::size_t>(sprite - mSpriteBodies.begin()));
}

void RenderGeometryBuilder::clear()
{
    mGeometry.particles.clear();
    mGeometry.fill_indices.clear();
    mGeometry.outline.clear();
    for (auto& lines : mGeometry.spring_indices) lines.clear();
    mGeometry.bodies.clear();
    mGeometry.sprite_points.clear();
    mGeometry.sprite_coords.clear();
    mGeometry.sprite_indices.clear();
    mGeometry.textures.clear();
    mOutlines.clear();
    mSpriteBodies.clear();
    mSkirtHulls.clear();
    mSkirtWidths.clear();
    mFirstWorldBody = 0;
    mWorldIds.clear();
    mFollowsWorld = false;
}

} // namespace meko
