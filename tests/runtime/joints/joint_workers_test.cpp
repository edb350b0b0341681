// Attachments, pins, drags, tearing and plasticity give the same bits for any worker count.

#include <gtest/gtest.h>

#include <vector>

#include "../test_assets.hpp"
#include "meko/world.hpp"

namespace meko::test {
namespace {

std::vector<double> run(Integrator integrator, int workers)
{
    WorldDef def = world_def({0.0, -9.81}, integrator, 1.0 / 120.0, 4);
    def.workers = workers;
    World world(def);
    const std::vector<Vec2> floor{{-5.0, -1.0}, {5.0, -1.0}};
    world.add_obstacle(floor);
    SpringCoefficients c;
    c.stiffness = 800.0;
    c.damping = 1.0;
    std::vector<BodyId> bodies;
    for (int k = 0; k < 6; ++k) {
        bodies.push_back(world.add_body(grid_square(0.3, 4, 0.05, c), body_with([&](BodyDef& d) {
                                            d.position = {-1.5 + 0.45 * k, 0.5};
                                            d.tear_strain = k == 2 ? 0.2 : 0.0;
                                            if (k == 3) d.plasticity = {0.01, 10.0, 0.3};
                                        })));
    }
    for (int k = 0; k + 1 < 6; ++k) {
        AttachmentDef a;
        a.a = particle_point(bodies[k], 7);
        a.b = triangle_point(bodies[k + 1], 0, {0.3, 0.3, 0.4});
        a.frequency = 3.0;
        a.damping_ratio = 0.2;
        a.kind = k % 2 == 0 ? AttachmentKind::spring : AttachmentKind::rope;
        world.add_attachment(a);
    }
    const PinId pin = world.add_pin(bodies[0], 12);
    const AttachmentId drag = world.add_drag(bodies[5], world.center_of_mass(bodies[5]));
    for (int k = 0; k < 240; ++k) {
        world.move_pin(pin, world.pin_target(pin) + Vec2{0.002, 0.0});
        world.move_drag(drag, Vec2{2.0, 1.5});
        world.step();
    }
    std::vector<double> state(world.positions_x().begin(), world.positions_x().end());
    state.insert(state.end(), world.positions_y().begin(), world.positions_y().end());
    state.insert(state.end(), world.velocities_x().begin(), world.velocities_x().end());
    state.push_back(static_cast<double>(world.spring_count()));
    return state;
}

class JointWorkers : public ::testing::TestWithParam<Integrator> {};

TEST_P(JointWorkers, SameBitsForAnyWorkerCount)
{
    const std::vector<double> one = run(GetParam(), 1);
    EXPECT_EQ(one, run(GetParam(), 2));
    EXPECT_EQ(one, run(GetParam(), 4));
}

INSTANTIATE_TEST_SUITE_P(Integrators, JointWorkers,
                         ::testing::ValuesIn(every_integrator.begin(), every_integrator.end()),
                         [](const auto& param) { return integrator_test_name(param.param); });

} // namespace
} // namespace meko::test
