#pragma once

#include "meko/scene.hpp"
#include "meko/world.hpp"

namespace meko {

// The world settings a scene asks for (gravity, integrator, stepping, dt, substeps, contact).
WorldDef world_def_from_scene(const Scene& scene);

// Builds a world from a scene: reads each body's asset (meko::read_asset on resolve_asset_path),
// places it (position of the centre of mass, velocity, rotation, scale, overrides) and adds the
// obstacles. Bodies get ids in scene order. Throws meko::Error naming the asset file or field.
World load_world(const Scene& scene);

// Converts a scene body's placement to a body definition.
BodyDef body_def_from_scene(const SceneBody& body);

} // namespace meko
