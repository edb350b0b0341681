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
        // A triangle wave: out to `to` in half a period, back in the other half, at constant speed.
        const double phase = std::fmod(t / m.period, 1.0);
        const double along = phase < 0.5 ? 2.0 * phase : 2.0 - 2.0 * phase;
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
