#include <string>
#include <utility>

#include "meko/error.hpp"
#include "meko/internal/shape_keeping.hpp"
#include "meko/render_geometry.hpp"
#include "meko/world.hpp"

namespace meko {

void RenderGeometryBuilder::add_world(const World& world)
{
    if (mFollowsWorld)
        throw Error("RenderGeometryBuilder", "add_world", "already follows a world: call clear() first");
    RenderGeometry& g = mGeometry;
    mFirstWorldBody = mOutlines.size();
    mWorldIds.clear();
    for (const Body& body : world.bodies()) mWorldIds.push_back(body.id);
    mFollowsWorld = true;
    mTopologyVersion = world.topology_version();
    mRestVersion = world.rest_version();
    const std::span<const std::uint32_t> spring_i = world.spring_i();
    const std::span<const std::uint32_t> spring_j = world.spring_j();
    const std::span<const SpringKind> kinds = world.spring_kinds();
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
        const BodyId id = world.bodies()[b].id;
        const Body& body = world.body(id);
        // World indices are global; the buffers here are indexed from this builder's own offsets.
        const auto first_particle = static_cast<std::uint32_t>(g.particles.size());
        const auto local = [&body](std::uint32_t world_index) { return world_index - body.first_particle; };
        BodyRenderRange range;
        range.first_particle = first_particle;
        range.particle_count = body.particle_count;
        g.particles.resize(g.particles.size() + body.particle_count);

        range.first_fill_index = static_cast<std::uint32_t>(g.fill_indices.size());
        for (const AssetTriangle& t : world.triangles(id)) {
            g.fill_indices.insert(
                g.fill_indices.end(),
                {first_particle + local(t.a), first_particle + local(t.b), first_particle + local(t.c)});
        }
        range.fill_index_count = static_cast<std::uint32_t>(g.fill_indices.size()) - range.first_fill_index;

        for (int kind = 0; kind < spring_kind_count; ++kind)
            range.first_spring_index[kind] = static_cast<std::uint32_t>(g.spring_indices[kind].size());
        for (std::uint32_t s = body.first_spring; s < body.first_spring + body.spring_count; ++s) {
            auto& lines = g.spring_indices[static_cast<int>(kinds[s])];
            lines.insert(lines.end(),
                         {first_particle + local(spring_i[s]), first_particle + local(spring_j[s])});
        }
        for (int kind = 0; kind < spring_kind_count; ++kind) {
            range.spring_index_count[kind] =
                static_cast<std::uint32_t>(g.spring_indices[kind].size()) - range.first_spring_index[kind];
        }

        std::vector<std::uint32_t> hull;
        for (const std::uint32_t p : world.hull(id)) hull.push_back(local(p));
        HullShape shape;
        if (body.shape_keeping != ShapeKeeping::none) {
            const std::span<const double> rest = world.hull_rest_lengths(id);
            shape.rest_lengths.assign(rest.begin(), rest.end());
            shape.rest_area = body.rest_area;
        }
        const BodyOutline& outline =
            mOutlines.emplace_back(std::move(hull), std::move(shape), body.shape_keeping, mSegments);
        range.first_outline_point = static_cast<std::uint32_t>(g.outline.size());
        range.outline_point_count = static_cast<std::uint32_t>(outline.point_count());
        g.outline.resize(g.outline.size() + outline.point_count());
        range.first_sprite_point = static_cast<std::uint32_t>(g.sprite_points.size());
        range.first_sprite_index = static_cast<std::uint32_t>(g.sprite_indices.size());
        if (const AssetTexture* texture = world.texture(id)) add_world_sprite(world, id, range, *texture);
        g.bodies.push_back(range);
    }
    update(world);
}

void RenderGeometryBuilder::update(const World& world)
{
    if (!mFollowsWorld) throw Error("RenderGeometryBuilder", "update", "add_world was not called");
    if (!follows_bodies_of(world) || world.topology_version() != mTopologyVersion) {
        remove_bodies_from(mFirstWorldBody);
        mFollowsWorld = false;
        add_world(world); // lays the world's bodies out again, then comes back here
        return;
    }
    if (world.rest_version() != mRestVersion) follow_rest_shapes(world);
    const std::span<const double> x = world.positions_x();
    const std::span<const double> y = world.positions_y();
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
        const Body& body = world.bodies()[b];
        const std::size_t index = mFirstWorldBody + b;
        const BodyRenderRange& range = mGeometry.bodies[index];
        Vec2* out = mGeometry.particles.data() + range.first_particle;
        for (std::uint32_t p = 0; p < body.particle_count; ++p)
            out[p] = {x[body.first_particle + p], y[body.first_particle + p]};
        mOutlines[index].build(
            std::span<const Vec2>(out, range.particle_count),
            std::span(mGeometry.outline).subspan(range.first_outline_point, range.outline_point_count));
    }
    for (std::size_t sprite = 0; sprite < mSpriteBodies.size(); ++sprite)
        if (mSpriteBodies[sprite] >= mFirstWorldBody) update_sprite(sprite);
}

// The kept outlines' rest lengths and areas, copied again from the world.
void RenderGeometryBuilder::follow_rest_shapes(const World& world)
{
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
        const Body& body = world.bodies()[b];
        BodyOutline& outline = mOutlines[mFirstWorldBody + b];
        if (outline.keeping() != ShapeKeeping::none)
            outline.set_rest_shape(world.hull_rest_lengths(body.id), body.rest_area);
    }
    mRestVersion = world.rest_version();
}

void RenderGeometryBuilder::add_world_sprite(const World& world, BodyId id, BodyRenderRange& range,
                                             const AssetTexture& texture)
{
    const Body& body = world.body(id);
    std::vector<AssetTriangle> triangles;
    for (const AssetTriangle& t : world.triangles(id))
        triangles.push_back(
            {t.a - body.first_particle, t.b - body.first_particle, t.c - body.first_particle});
    std::vector<std::uint32_t> hull;
    for (const std::uint32_t p : world.hull(id)) hull.push_back(p - body.first_particle);
    add_sprite(range, texture, triangles, std::move(hull), texture.skirt);
}

bool RenderGeometryBuilder::follows_bodies_of(const World& world) const
{
    const std::span<const Body> bodies = world.bodies();
    if (bodies.size() != mWorldIds.size()) return false;
    for (std::size_t b = 0; b < bodies.size(); ++b)
        if (bodies[b].id != mWorldIds[b]) return false;
    return true;
}

// Drops bodies first.. from the buffers: each buffer ends where body `first`'s range began.
void RenderGeometryBuilder::remove_bodies_from(std::size_t first)
{
    RenderGeometry& g = mGeometry;
    if (first >= g.bodies.size()) return;
    const BodyRenderRange& range = g.bodies[first];
    g.particles.resize(range.first_particle);
    g.fill_indices.resize(range.first_fill_index);
    g.outline.resize(range.first_outline_point);
    for (int kind = 0; kind < spring_kind_count; ++kind)
        g.spring_indices[kind].resize(range.first_spring_index[kind]);
    g.sprite_points.resize(range.first_sprite_point);
    g.sprite_coords.resize(range.first_sprite_point);
    g.sprite_indices.resize(range.first_sprite_index);
    g.bodies.resize(first);
    mOutlines.erase(mOutlines.begin() + static_cast<std::ptrdiff_t>(first), mOutlines.end());
    // Sprites are added in body order: the ones of bodies first.. are the last ones.
    std::size_t kept = 0;
    while (kept < mSpriteBodies.size() && mSpriteBodies[kept] < first) ++kept;
    mSpriteBodies.resize(kept);
    mSkirtHulls.resize(kept);
    mSkirtWidths.resize(kept);
}

} // namespace meko
