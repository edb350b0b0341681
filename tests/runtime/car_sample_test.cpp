// The car sample (samples/scenes/car.scene.json: a soft plank on two soft wheels joined by
// attachments, driven by torques on the wheels as couples) drives across the sample terrain for
// 10 s without blowing up, and no particle of it ever tunnels through the terrain: every
// integrator step's straight path of every particle is checked against every obstacle segment by
// CGAL's exact predicates (tunneling_oracle.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "meko/scene.hpp"
#include "meko/world.hpp"
#include "tunneling_oracle.hpp"

namespace meko::test {
namespace {

bool boxes_overlap(Vec2 from, Vec2 to, const Segment& s)
{
    return std::max(from.x, to.x) >= std::min(s.a.x, s.b.x) &&
           std::min(from.x, to.x) <= std::max(s.a.x, s.b.x) &&
           std::max(from.y, to.y) >= std::min(s.a.y, s.b.y) &&
           std::min(from.y, to.y) <= std::max(s.a.y, s.b.y);
}

TEST(CarSample, DrivesTenSecondsAcrossTheTerrainWithoutTunneling)
{
    const Scene scene = read_scene(std::string(MEKO_SAMPLES_DIR) + "/scenes/car.scene.json");
    World world = load_world(scene);
    std::vector<BodyId> ids;
    for (const Body& body : world.bodies()) ids.push_back(body.id);
    const double start = world.center_of_mass(ids[0]).x;
    std::vector<Vec2> before(world.particle_count());
    long violations = 0, moves = 0;
    std::string first;
    const int frames = static_cast<int>(std::lround(10.0 / scene.world.dt));
    for (int frame = 0; frame < frames; ++frame) {
        const double h = scene.world.dt / world.substeps();
        for (int sub = 0; sub < world.substeps(); ++sub) {
            for (std::uint32_t p = 0; p < world.particle_count(); ++p) before[p] = world.position(p);
            apply_scene_torques(world, scene, ids);
            world.advance(h);
            for (const Body& body : world.bodies()) {
                const Vec2 reference = world.center_of_mass(body.id); // inside the body, above ground
                for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count;
                     ++p) {
                    const Vec2 to = world.position(p);
                    ASSERT_TRUE(std::isfinite(to.x) && std::isfinite(to.y)) << "blew up at frame " << frame;
                    ++moves;
                    for (const Segment& s : world.obstacles().segments()) {
                        if (!boxes_overlap(before[p], to, s) || !path_violates(before[p], to, s, reference))
                            continue;
                        if (violations++ == 0)
                            first = "frame " + std::to_string(frame) + " particle " + std::to_string(p);
                    }
                }
            }
        }
    }
    EXPECT_EQ(violations, 0) << first << " (of " << moves << " moves)";
    EXPECT_EQ(world.attachment_count(), 4u) << "a wheel came off";
    // It drove: past the bump in the middle of the terrain, and it is still in one piece.
    EXPECT_GT(world.center_of_mass(ids[0]).x - start, 6.0);
    for (const std::size_t wheel : {1u, 2u})
        EXPECT_LT(length(world.center_of_mass(ids[wheel]) - world.center_of_mass(ids[0])), 1.2);
    for (const BodyId id : ids) {
        const Box box = world.bounding_box(id);
        EXPECT_LT(std::max(box.max.x - box.min.x, box.max.y - box.min.y), world.body(id).rest_perimeter);
    }
}

} // namespace
} // namespace meko::test
