// Render geometry follows what joints change: torn springs and their triangles leave the buffers,
// and a plastic body's kept outline compares against its moved rest lengths.

#include <gtest/gtest.h>

#include <vector>

#include "../test_assets.hpp"
#include "meko/render_geometry.hpp"
#include "meko/world.hpp"

namespace meko::test {
namespace {

std::size_t spring_lines(const RenderGeometry& g)
{
    std::size_t n = 0;
    for (const auto& lines : g.spring_indices) n += lines.size() / 2;
    return n;
}

TEST(JointRender, TornSpringsAndTrianglesLeaveTheBuffers)
{
    WorldDef def = world_def({}, Integrator::symplectic_euler, 1.0 / 600.0, 1);
    def.sleeping = false;
    World world(def);
    SpringCoefficients c;
    c.stiffness = 400.0;
    const BodyId body =
        world.add_body(grid_square(0.5, 5, 0.05, c), body_with([](BodyDef& d) { d.tear_strain = 0.2; }));
    const PinId left = world.add_pin(body, 10), right = world.add_pin(body, 14); // middle row ends
    RenderGeometryBuilder builder;
    builder.add_world(world);
    const std::size_t fill = builder.geometry().fill_indices.size();
    for (int k = 1; k <= 600 && world.spring_count() > 60; ++k) {
        world.move_pin(left, world.pin_target(left) + Vec2{-0.002, 0.0});
        world.move_pin(right, world.pin_target(right) + Vec2{0.002, 0.0});
        world.step();
        builder.update(world);
        ASSERT_EQ(spring_lines(builder.geometry()), world.spring_count());
        ASSERT_EQ(builder.geometry().fill_indices.size(), 3 * world.triangles(body).size());
    }
    EXPECT_LT(builder.geometry().fill_indices.size(), fill) << "nothing tore";
}

TEST(JointRender, KeptOutlineFollowsPlasticRestLengths)
{
    WorldDef def = world_def({0.0, -9.81}, Integrator::symplectic_euler, 1.0 / 120.0, auto_substeps);
    World world(def);
    const std::vector<Vec2> wedge{{-0.6, -0.4}, {0.0, 0.0}, {0.6, -0.4}};
    world.add_obstacle(wedge);
    SpringCoefficients c;
    c.stiffness = 3000.0;
    const BodyId body = world.add_body(grid_square(0.5, 6, 0.05, c), body_with([](BodyDef& d) {
                                           d.position = {0.02, 0.6};
                                           d.plasticity = {0.01, 20.0, 0.4};
                                           d.shape_keeping = ShapeKeeping::area;
                                       }));
    RenderGeometryBuilder builder;
    builder.add_world(world);
    const std::vector<double> before = builder.outline(0).shape().rest_lengths;
    while (world.time() < 2.0) {
        world.step();
        builder.update(world);
    }
    const std::span<const double> rest = world.hull_rest_lengths(body);
    EXPECT_EQ(builder.outline(0).shape().rest_lengths, std::vector<double>(rest.begin(), rest.end()));
    EXPECT_NE(builder.outline(0).shape().rest_lengths, before) << "the hull did not yield";
}

} // namespace
} // namespace meko::test
