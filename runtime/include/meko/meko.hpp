#pragma once

// meko's runtime in one include: load baked soft-body assets (asset.hpp) or scenes (scene.hpp),
// step them among static obstacles (world.hpp, obstacle.hpp), hold and join them (joint.hpp) and draw
// them (render_geometry.hpp).
// docs/runtime.md walks through it with an example.

#include "meko/asset.hpp"           // Asset, read_asset / write_asset, the binary and JSON forms
#include "meko/body_id.hpp"         // BodyId: a body's handle
#include "meko/error.hpp"           // meko::Error, thrown on bad input with the source and field
#include "meko/joint.hpp"           // AttachmentDef, DragDef, Plasticity: what holds, joins and tears bodies
#include "meko/obstacle.hpp"        // Segment, Obstacles: static segments and their spatial index
#include "meko/render_geometry.hpp" // BodyOutline, RenderGeometryBuilder: outlines and triangles to draw
#include "meko/scene.hpp"           // Scene, read_scene, load_world: .scene.json files
#include "meko/vec2.hpp"            // Vec2
#include "meko/world.hpp"           // BodyDef, BodyId, World: particles, springs, contact, stepping
#include "meko/world_def.hpp"       // WorldDef, ContactModel, Integrator: the settings of a world
