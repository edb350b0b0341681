#include <gtest/gtest.h>

#include <vector>

#include "meko/error.hpp"
#include "meko/internal/shape_keeping.hpp"
#include "meko/render_geometry.hpp"
#include "meko/world.hpp"

namespace {

using meko::Vec2;

// A unit square with a centre particle: 4 hull springs, 4 internal springs, 4 fill triangles.
meko::Asset square_asset()
{
    meko::Asset asset;
    asset.positions = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}, {0.0, 0.0}};
    asset.masses.assign(5, 1.0);
    asset.hull = {0, 1, 2, 3};
    for (std::uint32_t k = 0; k < 4; ++k) {
        const std::uint32_t next = (k + 1) % 4;
        asset.springs.push_back({k, next, 1.0, 100.0, 1.0, 0.0, 0.0, meko::SpringKind::hull});
        asset.springs.push_back({k, 4, std::sqrt(0.5), 100.0, 1.0, 0.0, 0.0, meko::SpringKind::internal});
        asset.triangles.push_back({k, next, 4});
    }
    asset.springs.push_back({0, 2, 1.5, 10.0, 1.0, 0.0, 0.0, meko::SpringKind::external});
    return asset;
}

TEST(RenderGeometry, RangesAndAbsoluteIndicesPerBody)
{
    const meko::Asset asset = square_asset();
    meko::RenderGeometryBuilder builder(4);
    EXPECT_EQ(builder.add_body(asset, 1.0, meko::ShapeKeeping::none), 0u);
    EXPECT_EQ(builder.add_body(asset, 2.0, meko::ShapeKeeping::area), 1u);
    const meko::RenderGeometry& g = builder.geometry();
    ASSERT_EQ(g.bodies.size(), 2u);
    EXPECT_EQ(g.particles.size(), 10u);
    EXPECT_EQ(g.fill_indices.size(), 24u);
    EXPECT_EQ(g.spring_indices[0].size(), 16u);
    EXPECT_EQ(g.spring_indices[1].size(), 16u);
    EXPECT_EQ(g.spring_indices[2].size(), 4u);
    const meko::BodyRenderRange& second = g.bodies[1];
    EXPECT_EQ(second.first_particle, 5u);
    EXPECT_EQ(second.first_fill_index, 12u);
    EXPECT_EQ(second.fill_index_count, 12u);
    EXPECT_EQ(g.fill_indices[12], 5u);
    EXPECT_EQ(g.fill_indices[14], 9u);
    EXPECT_EQ(second.first_spring_index[2], 2u);
    EXPECT_EQ(g.spring_indices[2][2], 5u);
    EXPECT_EQ(g.spring_indices[2][3], 7u);
    EXPECT_EQ(g.bodies[0].outline_point_count, 4u); // none: the hull itself
    EXPECT_EQ(second.outline_point_count, 16u);     // area: 4 springs x 4 segments
    EXPECT_EQ(second.first_outline_point, 4u);
    EXPECT_EQ(g.outline.size(), 20u);
    for (const std::uint32_t i : g.fill_indices) EXPECT_LT(i, g.particles.size());
}

TEST(RenderGeometry, UpdateFollowsParticlesWithoutAllocating)
{
    const meko::Asset asset = square_asset();
    meko::RenderGeometryBuilder builder(6);
    builder.add_body(asset, 1.0, meko::ShapeKeeping::perimeter);
    builder.add_body(asset, 1.0, meko::ShapeKeeping::area);
    const meko::RenderGeometry& g = builder.geometry();
    const Vec2* particles = g.particles.data();
    const Vec2* outline = g.outline.data();
    const std::size_t capacity = g.outline.capacity();
    std::vector<Vec2> squashed = asset.positions;
    for (Vec2& p : squashed) p = {p.x * 1.1 + 3.0, p.y * 0.8};
    for (int frame = 0; frame < 3; ++frame) {
        builder.update_body(0, squashed);
        builder.update_body(1, squashed);
    }
    EXPECT_EQ(g.particles.data(), particles);
    EXPECT_EQ(g.outline.data(), outline);
    EXPECT_EQ(g.outline.capacity(), capacity);
    EXPECT_EQ(g.particles[5 + 2], squashed[2]);

    // Perimeter: the left and right (compressed) springs bulge, top and bottom stay straight.
    const meko::BodyOutline& perimeter = builder.outline(0);
    EXPECT_EQ(perimeter.heights()[0], 0.0);
    EXPECT_GT(perimeter.heights()[1], 0.0);
    // Area: the drawn outline of body 1 encloses the rest area (1 m^2).
    const meko::BodyRenderRange& r = g.bodies[1];
    const std::span<const Vec2> drawn(g.outline.data() + r.first_outline_point, r.outline_point_count);
    EXPECT_NEAR(meko::polygon_area(drawn), 1.0, 1e-12);
    EXPECT_LT(meko::polygon_area(std::span<const Vec2>(perimeter.hull_points())), 0.9);
}

TEST(RenderGeometry, ScaleAppliesToTheRestShape)
{
    const meko::Asset asset = square_asset();
    const meko::BodyOutline outline(asset, 3.0, meko::ShapeKeeping::area);
    EXPECT_NEAR(outline.shape().rest_area, 9.0, 1e-12);
    EXPECT_NEAR(outline.shape().rest_lengths[2], 3.0, 1e-12);
}

TEST(RenderGeometry, ClearKeepsNothing)
{
    meko::RenderGeometryBuilder builder;
    builder.add_body(square_asset(), 1.0, meko::ShapeKeeping::none);
    builder.clear();
    EXPECT_EQ(builder.body_count(), 0u);
    EXPECT_TRUE(builder.geometry().particles.empty());
    EXPECT_TRUE(builder.geometry().bodies.empty());
}

// Bodies added by hand before add_world stay as they are when the world's bodies are laid out
// again after a destroy: only the world's part of each buffer is cut and rebuilt.
TEST(RenderGeometry, ARelayoutAfterADestroyKeepsTheBodiesAddedByHand)
{
    const meko::Asset square = square_asset();
    meko::RenderGeometryBuilder builder;
    builder.add_body(square, 2.0, meko::ShapeKeeping::none);
    const std::vector<meko::Vec2> own(square.positions.size(), meko::Vec2{7.0, 7.0});
    builder.update_body(0, own);
    meko::World world;
    world.add_body(square);
    meko::BodyDef def;
    def.position = {3.0, 0.0};
    const meko::BodyId kept = world.add_body(square, def);
    builder.add_world(world);
    const meko::RenderGeometry before = builder.geometry();
    world.destroy_body(world.bodies()[0].id);
    builder.update(world);
    const meko::RenderGeometry& g = builder.geometry();
    ASSERT_EQ(builder.body_count(), 2u);
    EXPECT_EQ(g.bodies[0].first_particle, before.bodies[0].first_particle);
    EXPECT_EQ(g.bodies[0].particle_count, before.bodies[0].particle_count);
    for (std::uint32_t p = 0; p < g.bodies[0].particle_count; ++p) EXPECT_EQ(g.particles[p].x, 7.0);
    // The world's body left now starts where the world's first one did, drawn where it is.
    EXPECT_EQ(g.bodies[1].first_particle, before.bodies[1].first_particle);
    EXPECT_EQ(g.bodies[1].first_outline_point, before.bodies[1].first_outline_point);
    EXPECT_EQ(g.particles.size(), before.particles.size() - square.positions.size());
    EXPECT_NEAR(g.particles[g.bodies[1].first_particle + 4].x,
                world.position(world.body(kept).first_particle + 4).x, 1e-12);
    EXPECT_EQ(g.fill_indices.size(), 2 * 3 * square.triangles.size());
}

// The builder follows one world's bodies: a second add_world and an update without add_world are
// clear errors, not reads past the buffers; bodies added or destroyed since are laid out again.
TEST(RenderGeometry, FollowsOneWorldOrSaysWhy)
{
    meko::World world;
    world.add_body(square_asset());
    meko::RenderGeometryBuilder builder;
    EXPECT_THROW(builder.update(world), meko::Error);
    builder.add_world(world);
    builder.update(world);
    EXPECT_EQ(builder.body_count(), 1u);
    EXPECT_THROW(builder.add_world(world), meko::Error);
    EXPECT_EQ(builder.body_count(), 1u); // nothing duplicated

    meko::BodyDef def;
    def.position = {3.0, 0.0};
    const meko::BodyId second = world.add_body(square_asset(), def);
    builder.update(world); // follows the new body
    ASSERT_EQ(builder.body_count(), 2u);
    EXPECT_NEAR(builder.geometry().particles[builder.geometry().bodies[1].first_particle + 4].x, 3.0, 1e-12);

    // Destroying the first body and adding one of the same size: the same count, other bodies.
    world.destroy_body(world.bodies()[0].id);
    def.position = {-5.0, 0.0};
    world.add_body(square_asset(), def);
    builder.update(world);
    ASSERT_EQ(builder.body_count(), 2u);
    const meko::RenderGeometry& g = builder.geometry();
    EXPECT_NEAR(g.particles[g.bodies[0].first_particle + 4].x, 3.0, 1e-12) << "the second body moved first";
    EXPECT_NEAR(g.particles[g.bodies[1].first_particle + 4].x, -5.0, 1e-12);
    EXPECT_EQ(g.particles.size(), 2 * world.bodies()[0].particle_count);
    EXPECT_EQ(world.bodies()[0].id, second);
    world.destroy_body(second);
    builder.update(world);
    EXPECT_EQ(builder.body_count(), 1u);
    EXPECT_EQ(builder.geometry().particles.size(), world.particle_count());
}

} // namespace
