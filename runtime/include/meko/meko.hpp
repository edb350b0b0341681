#pragma once

// meko's runtime in one include: load baked soft-body assets (asset.hpp) or scenes (scene.hpp),
// step them among obstacles (world.hpp, obstacle.hpp), hold and join them (joint.hpp), ask what is
// where (query.hpp), hear what happened (event.hpp) and draw them (render_geometry.hpp).
// docs/runtime.md walks through it with an example.

#include "meko/asset.hpp"           // Asset, read_asset / write_asset, the binary and JSON forms
#include "meko/body_id.hpp"         // BodyId: a body's handle
#include "meko/error.hpp"           // meko::Error, thrown on bad input with the source and field
#include "meko/event.hpp"           // ContactEvent, SensorEvent, SleepEvent: what a step reports
#include "meko/joint.hpp"           // AttachmentDef, DragDef, Plasticity: what holds, joins and tears bodies
#include "meko/obstacle.hpp"        // ObstacleDef, Segment, Obstacles: obstacle polylines and their index
#include "meko/query.hpp"           // QueryFilter, PointHit, RayHit: what queries take and give
#include "meko/render_geometry.hpp" // BodyOutline, RenderGeometryBuilder: outlines and triangles to draw
#include "meko/scene.hpp"           // Scene, read_scene, load_world: .scene.json files
#include "meko/vec2.hpp"            // Vec2
#include "meko/world.hpp"           // BodyDef, BodyId, World: particles, springs, contact, stepping
#include "meko/world_def.hpp"       // WorldDef, ContactModel, Integrator: the settings of a world
