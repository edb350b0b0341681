#include <gtest/gtest.h>

#include "test_assets.hpp"

// The walkthrough example of docs/runtime.md, compiled and run here so the document stays true.
// [example]
#include "meko/asset.hpp"
#include "meko/world.hpp"

double drop_on_floor(const meko::Asset& asset)
{
    meko::WorldDef def = meko::default_world_def(); // gravity -9.81, symplectic Euler, 1/120 s
    meko::World world(def);                         // substeps auto: as many as keep every body stable

    const meko::Vec2 floor[] = {{-10.0, 0.0}, {10.0, 0.0}};
    world.add_obstacle(floor);

    meko::BodyDef body = meko::default_body_def();
    body.position = {0.0, 2.0}; // where the centre of mass goes
    const meko::BodyId id = world.add_body(asset, body);

    for (int frame = 0; frame < 240; ++frame) world.update(1.0 / 60.0); // 4 s of 60 Hz frames

    // Per-body queries; world.positions_x() / positions_y() hold every particle.
    const meko::Box box = world.bounding_box(id);
    return box.min.y;
}
// [example]

namespace meko {
namespace {

TEST(RuntimeExample, DroppedBodyRestsOnTheFloor)
{
    const Asset square = test::grid_square(1.0, 4, 0.1, {2000.0, 4.0, 0.0, 0.0});
    const double lowest = drop_on_floor(square);
    EXPECT_GT(lowest, 0.0);
    EXPECT_LT(lowest, 1e-5);
}

} // namespace
} // namespace meko
