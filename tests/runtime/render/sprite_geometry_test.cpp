// Sprite geometry: a textured body's points (its particles, then a skirt point per hull particle),
// coordinates and triangles; untextured bodies have none; destroying a body lays the rest out again.
#include <gtest/gtest.h>

#include <cmath>

#include "meko/render_geometry.hpp"
#include "meko/world.hpp"

namespace {

using meko::Vec2;

// A 2 m square with a centre particle, on a 40 x 40 picture at 0.05 m per pixel, skirt 0.1 m.
meko::Asset textured_square()
{
    meko::Asset asset;
    asset.positions = {{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}, {0.0, 0.0}};
    asset.masses.assign(5, 1.0);
    asset.hull = {0, 1, 2, 3};
    for (std::uint32_t k = 0; k < 4; ++k) {
        asset.springs.push_back({k, (k + 1) % 4, 2.0, 100.0, 1.0, 0.0, 0.0, meko::SpringKind::hull});
        asset.springs.push_back({k, 4, std::sqrt(2.0), 100.0, 1.0, 0.0, 0.0, meko::SpringKind::internal});
        asset.triangles.push_back({k, (k + 1) % 4, 4});
    }
    asset.texture.image = "square.png";
    asset.texture.width = asset.texture.height = 40;
    asset.texture.metres_per_pixel = 0.05;
    asset.texture.skirt = 0.1;
    for (const Vec2 p : asset.positions)
        asset.texture.coords.push_back({(p.x + 1.0) / 2.0, (1.0 - p.y) / 2.0});
    return asset;
}

TEST(SpriteGeometry, ATexturedBodyGetsItsParticlesASkirtAndExtrapolatedCoordinates)
{
    meko::RenderGeometryBuilder builder;
    meko::Asset plain = textured_square();
    plain.texture = {};
    builder.add_body(plain, 1.0, meko::ShapeKeeping::none);
    builder.add_body(textured_square(), 1.0, meko::ShapeKeeping::none);
    const meko::RenderGeometry& g = builder.geometry();
    EXPECT_EQ(g.bodies[0].texture, meko::no_texture);
    EXPECT_EQ(g.bodies[0].sprite_point_count, 0u);
    const meko::BodyRenderRange& b = g.bodies[1];
    ASSERT_EQ(b.texture, 0u);
    EXPECT_EQ(g.textures, std::vector<std::string>{"square.png"});
    EXPECT_EQ(b.sprite_point_count, 5u + 4u);
    EXPECT_EQ(b.sprite_index_count, 3u * (4u + 2u * 4u)); // fill triangles, then two per hull edge
    // Skirt point k: hull corner k pushed out along the corner's diagonal, 0.1 m from both edges.
    const double miter = 0.1 * std::sqrt(2.0);
    for (std::uint32_t k = 0; k < 4; ++k) {
        const Vec2 corner = g.sprite_points[b.first_sprite_point + k];
        const Vec2 rim = g.sprite_points[b.first_sprite_point + 5 + k];
        EXPECT_NEAR(meko::length(rim - corner), miter, 1e-12) << k;
        EXPECT_NEAR(meko::length(rim), std::sqrt(2.0) + miter, 1e-12) << k;
        // Its coordinate is the picture's at that point: the same map as the particles'.
        const Vec2 uv = g.sprite_coords[b.first_sprite_point + 5 + k];
        EXPECT_NEAR(uv.x, (rim.x + 1.0) / 2.0, 1e-12) << k;
        EXPECT_NEAR(uv.y, (1.0 - rim.y) / 2.0, 1e-12) << k;
    }
}

TEST(SpriteGeometry, FollowsTheWorldWhenABodyIsDestroyed)
{
    meko::WorldDef def;
    def.gravity = {0.0, 0.0};
    meko::World world(def);
    meko::BodyDef at;
    const meko::BodyId first = world.add_body(textured_square(), at);
    at.position = {5.0, 0.0};
    at.scale = 2.0;
    world.add_body(textured_square(), at);
    meko::RenderGeometryBuilder builder;
    builder.add_world(world);
    EXPECT_EQ(builder.geometry().sprite_points.size(), 18u);
    world.destroy_body(first);
    builder.update(world);
    const meko::RenderGeometry& g = builder.geometry();
    ASSERT_EQ(g.bodies.size(), 1u);
    EXPECT_EQ(g.sprite_points.size(), 9u);
    // The scaled body's skirt is scaled too: 0.2 m from its edges.
    const Vec2 corner = g.sprite_points[0], rim = g.sprite_points[5];
    EXPECT_NEAR(meko::length(rim - corner), 0.2 * std::sqrt(2.0), 1e-9);
    EXPECT_EQ(world.texture(world.bodies()[0].id)->metres_per_pixel, 0.1);
}

} // namespace
