// Kinematic obstacles of a scene: where each motion puts its obstacle at a time, and the velocities
// that keep the world's obstacles on those paths.

#include <cmath>

#include "meko/scene.hpp"

namespace meko {

ObstaclePlacement scene_placement(const SceneKinematicObstacle& obstacle, double t)
{
    const SceneMotion& m = obstacle.motion;
    ObstaclePlacement placement{obstacle.position, obstacle.angle};
    if (m.kind == SceneMotion::Kind::linear) {
        // Out to `to` in half a period and back in the other half, easing in and out (a cosine), so
        // that what rides it is never jerked harder than (L / 2) (2 pi / T)^2.
        constexpr double two_pi = 6.283185307179586;
        const double along = 0.5 * (1.0 - std::cos(two_pi * std::fmod(t / m.period, 1.0)));
        placement.position = obstacle.position + (m.to - obstacle.position) * along;
    } else if (m.kind == SceneMotion::Kind::rotate) {
        placement.angle = obstacle.angle + m.rate * t;
    }
    return placement;
}

void apply_scene_motions(World& world, const Scene& scene)
{
    const std::size_t first = scene.obstacles.size() + scene.sensors.size();
    const double dt = world.def().dt;
    for (std::size_t k = 0; k < scene.kinematic_obstacles.size(); ++k) {
        const ObstacleId id = world.obstacle_id(first + k);
        const ObstaclePlacement now = world.obstacle_placement(id);
        const ObstaclePlacement next = scene_placement(scene.kinematic_obstacles[k], world.time() + dt);
        world.set_obstacle_velocity(id, (next.position - now.position) / dt, (next.angle - now.angle) / dt);
    }
}

} // namespace meko
