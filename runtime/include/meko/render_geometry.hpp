#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "meko/asset.hpp"
#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko {

// Straight pieces each bent hull spring is drawn with when a body keeps its perimeter or area.
inline constexpr int default_segments_per_spring = 8;

// The rest shape of a body's hull loop, fixed at load: what perimeter and area keeping compare the
// current hull against. Hull spring k joins hull points k and k + 1 (mod the loop size).
struct HullShape {
    std::vector<double> rest_lengths; // rest length d of hull spring k (m)
    double rest_area = 0.0;           // shoelace area P0 of the rest hull polygon (m^2), > 0 when CCW
};

// One body's drawn outline, rebuilt each frame from its particles with no allocation after
// construction. With ShapeKeeping::none the outline is the hull polygon, copied.
class BodyOutline {
public:
    BodyOutline() = default;
    // `scale` is the body's placement scale (> 0); segments_per_spring >= 2.
    BodyOutline(const Asset& asset, double scale, ShapeKeeping keeping,
                int segments_per_spring = default_segments_per_spring);
    // From a hull loop of particle indices and its rest shape (ignored when keeping is none).
    BodyOutline(std::vector<std::uint32_t> hull, HullShape shape, ShapeKeeping keeping,
                int segments_per_spring = default_segments_per_spring);

    // Points the outline has: the hull size, times segments_per_spring when keeping is on.
    std::size_t point_count() const
    {
        return mKeeping == ShapeKeeping::none ? mHull.size() : mHull.size() * mSegments;
    }
    // Writes the outline for the current particle positions `particles` (indexed like the hull
    // loop's indices) into `out` (point_count() points).
    void build(std::span<const Vec2> particles, std::span<Vec2> out);

    ShapeKeeping keeping() const { return mKeeping; }
    int segments_per_spring() const { return mSegments; }
    // The hull's rest shape (empty when keeping is none: nothing is computed then).
    const HullShape& shape() const { return mShape; }
    // A new rest shape of the same hull (plasticity moved it): copied into place, no allocation.
    void set_rest_shape(std::span<const double> rest_lengths, double rest_area);
    // Signed parabola height of each hull spring from the last build (m; empty when none).
    std::span<const double> heights() const { return mHeights; }
    // Current hull point positions from the last build.
    std::span<const Vec2> hull_points() const { return mHullPoints; }

private:
    [[gnu::noinline]] void build_kept(std::span<const Vec2> particles, std::span<Vec2> out);
    std::vector<std::uint32_t> mHull;
    ShapeKeeping mKeeping = ShapeKeeping::none;
    int mSegments = default_segments_per_spring;
    HullShape mShape;
    std::vector<Vec2> mHullPoints;
    std::vector<double> mHeights;
    std::vector<double> mBoxes;        // scratch of keep_outline_simple: 4 per hull spring
    std::vector<std::uint32_t> mOrder; // its sweep order, kept between frames
};

// BodyRenderRange::texture of an untextured body.
inline constexpr std::uint32_t no_texture = 0xffffffffu;

// Where one body's data lies inside RenderGeometry's shared buffers (element offsets and counts).
struct BodyRenderRange {
    std::uint32_t first_particle = 0; // into RenderGeometry::particles
    std::uint32_t particle_count = 0;
    std::uint32_t first_fill_index = 0;    // into RenderGeometry::fill_indices
    std::uint32_t fill_index_count = 0;    // 3 per triangle
    std::uint32_t first_outline_point = 0; // into RenderGeometry::outline
    std::uint32_t outline_point_count = 0; // a closed loop: the last point joins the first
    std::array<std::uint32_t, spring_kind_count> first_spring_index{}; // into spring_indices[kind]
    std::array<std::uint32_t, spring_kind_count> spring_index_count{}; // 2 per spring
    // Textured bodies only (counts 0 otherwise): the sprite mesh, its particles then one skirt point
    // per hull particle, and its triangles, the fill triangles then two per hull edge for the skirt.
    std::uint32_t first_sprite_point = 0; // into RenderGeometry::sprite_points and sprite_coords
    std::uint32_t sprite_point_count = 0;
    std::uint32_t first_sprite_index = 0; // into RenderGeometry::sprite_indices
    std::uint32_t sprite_index_count = 0; // 3 per triangle
    std::uint32_t texture = no_texture;   // into RenderGeometry::textures
};

// Renderer-neutral geometry of all bodies: positions (scene units, m) plus indices. Indices are
// absolute into `particles`, so each buffer can be drawn for all bodies with one call.
struct RenderGeometry {
    std::vector<Vec2> particles;             // current particle positions, body after body
    std::vector<std::uint32_t> fill_indices; // fill triangles (3 indices each), following the particles
    std::vector<Vec2> outline;               // drawn outlines (closed loops), body after body
    std::array<std::vector<std::uint32_t>, spring_kind_count> spring_indices; // line pairs, by SpringKind
    std::vector<BodyRenderRange> bodies; // per body ranges, in the order bodies were added
    // Textured bodies, drawn as sprites (docs/rendering.md, "Sprites"): each body's particles and a
    // skirt along its hull, as wide as the picture's rim reaches outside the hull, extruded outward.
    std::vector<Vec2> sprite_points;           // current positions, body after body (m)
    std::vector<Vec2> sprite_coords;           // (u, v) of each sprite point, filled once per body
    std::vector<std::uint32_t> sprite_indices; // triangles (3 indices each), absolute into sprite_points
    std::vector<std::string>
        textures; // the pictures of the bodies added since clear(), each once, as their assets name them
};

// Fills RenderGeometry frame after frame: topology once per body, positions and outlines per frame
// into the same buffers (no allocation after add_body).
class RenderGeometryBuilder {
public:
    explicit RenderGeometryBuilder(int segments_per_spring = default_segments_per_spring);

    // Adds a body's triangles, springs and outline layout; returns its index.
    std::size_t add_body(const Asset& asset, double scale, ShapeKeeping keeping);
    // Copies body `body`'s current particle positions (asset order) and rebuilds its outline.
    void update_body(std::size_t body, std::span<const Vec2> particles);
    // Adds every body of `world`, in creation order, with its shape_keeping setting. Once per
    // builder: a second call throws meko::Error (clear() first).
    void add_world(const World& world);
    // Copies the positions of the world's bodies and rebuilds their outlines; call once per drawn
    // frame (shape keeping is cosmetic, so it is computed here, not inside World::step). Bodies
    // added to or destroyed in the world since the last call are followed: the world's part of the
    // buffers is laid out again (that frame allocates; body indices after add_world's first one follow
    // World::bodies()), as are torn springs (World::topology_version) and rest lengths moved by
    // plasticity (World::rest_version). Throws meko::Error when add_world was not called.
    void update(const World& world);
    // Removes every body (keeps the buffers' capacity); add_world may follow again.
    void clear();

    const RenderGeometry& geometry() const { return mGeometry; }
    std::size_t body_count() const { return mOutlines.size(); }
    // The outline builder of body `body` (rest shape, last bend heights).
    const BodyOutline& outline(std::size_t body) const { return mOutlines[body]; }

private:
    bool follows_bodies_of(const World& world) const;
    void remove_bodies_from(std::size_t first);
    void add_sprite(BodyRenderRange& range, const AssetTexture& texture,
                    std::span<const AssetTriangle> triangles, std::vector<std::uint32_t> hull,
                    double skirt_width);
    void add_world_sprite(const World& world, BodyId id, BodyRenderRange& range, const AssetTexture& texture);
    void update_sprite(std::size_t sprite);
    int mSegments;
    std::size_t mFirstWorldBody = 0;    // builder body index of the world's first body
    std::vector<BodyId> mWorldIds;      // the world's bodies as laid out, in World::bodies() order
    bool mFollowsWorld = false;         // add_world was called since construction or clear()
    std::uint64_t mTopologyVersion = 0; // the world's springs and triangles as laid out (tearing)
    std::uint64_t mRestVersion = 0;     // the world's rest lengths as copied (plasticity)
    void follow_rest_shapes(const World& world);
    RenderGeometry mGeometry;
    std::vector<BodyOutline> mOutlines;
    // The textured bodies only (an untextured body costs nothing here): each one's builder body index,
    // and what its skirt is extruded from each frame, its hull loop (body-local particle indices) and
    // width (m, scaled to the body).
    std::vector<std::uint32_t> mSpriteBodies;
    std::vector<std::vector<std::uint32_t>> mSkirtHulls;
    std::vector<double> mSkirtWidths;
};

} // namespace meko
