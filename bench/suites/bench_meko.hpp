#pragma once

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <string_view>
#include <vector>

#include "bench_drop_problem.hpp"
#include "meko/asset.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "meko/scene.hpp"
#include "meko/world.hpp"

namespace meko::bench {

// Runs the drop problem on meko's World with `integrator`, one integrator step per problem step.
DropRun run_meko_drop(const DropProblem& problem, Integrator integrator);

// The same with the problem's step as the world's frame (WorldDef::dt) and meko's own sub-steps
// (auto: the fewest that keep the body stable), one World::step() per problem step, as a game
// steps a fixed frame. The run records the sub-steps chosen.
DropRun run_meko_frames(const DropProblem& problem, Integrator integrator);

// Every particle position of a world, in particle order (m).
std::vector<Vec2> world_positions(const World& world);

// Root-mean-square distance between two equally long position lists (m).
double rms_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

// True when every particle position and velocity of the world is finite.
bool world_is_finite(const World& world);

// Fill triangles of a body folded now (non-positive signed area).
std::size_t inverted_triangles(const World& world, BodyId body);

// The sample hull files (*.hull.json) in a folder, sorted by name.
std::vector<std::filesystem::path> sample_hull_files(const std::filesystem::path& folder);

// The sample hull `<folder>/<name>.hull.json`; throws meko::Error when it is missing.
std::filesystem::path sample_hull(const std::filesystem::path& folder, std::string_view name);

// Reads and bakes a hull file in process with meko::meshgen::bake.
Asset bake_sample(const std::filesystem::path& hull_file, meshgen::Algorithm algorithm);

// A copy of `asset` whose particles start deformed (x stretched by `stretch`, y squeezed to keep
// the area) while its springs keep their rest lengths: a body that oscillates when released.
Asset deformed_start(const Asset& asset, double stretch);

} // namespace meko::bench

namespace meko::bench {

// Body contact measurements, judged from the outside (the world's particle positions and hulls).

// Deepest penetration (m): over every hull particle of every body that lies inside another body's
// current hull polygon (even-odd rule), the largest distance from it to that polygon's nearest edge.
// 0 when no particle is inside another body.
double deepest_penetration(const World& world);

// Total momentum sum(m v) of every particle (kg m/s).
Vec2 total_momentum(const World& world);

// sum(m |v|) over every particle (kg m/s): the scale momentum drift is measured against.
double momentum_scale(const World& world);

} // namespace meko::bench

namespace meko::bench {

// A small scene of one or more copies of a body, from which fresh worlds are built for each run.
struct BodyScene {
    Asset asset;                 // the body's mesh
    std::vector<BodyDef> bodies; // one placement per copy
    // Gravity, integrator, contact; sleeping off, so that timings and errors measure every step's
    // work and the same physics whether or not bodies come to rest.
    WorldDef world = [] {
        WorldDef def;
        def.sleeping = false;
        return def;
    }();
    std::vector<std::vector<Vec2>> obstacles; // static polylines
};

// A fresh world holding the scene.
World build_world(const BodyScene& scene);

// A floor segment from (-half_width, 0) to (half_width, 0).
std::vector<Vec2> floor_line(double half_width);

} // namespace meko::bench

namespace meko::bench {

// meshgen's predicted stable step (Asset::metrics.stable_dt), or the conservative bound when the
// asset carries none (s).
double predicted_stable_dt(const Asset& asset);

// The stem of a sample hull file name: "star" for ".../star.hull.json".
std::string hull_name(const std::filesystem::path& hull_file);

} // namespace meko::bench
