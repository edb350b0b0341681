// Micro-benchmarks of meko::runtime (Google Benchmark): the spring force pass, integration,
// collision of one particle against a growing number of segments, and asset loading in MB/s.
// Bodies are synthetic grids built here, so this binary needs no meshgen.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "meko/asset.hpp"
#include "meko/fixtures/grid_body.hpp"
#include "meko/internal/collision.hpp"
#include "meko/obstacle.hpp"
#include "meko/world.hpp"

namespace {

// The benchmarks' grid body (fixtures/grid_body.hpp): n x n particles 0.1 m apart.
meko::Asset grid_asset(std::uint32_t n, bool with_springs)
{
    return meko::fixtures::grid_body(meko::fixtures::benchmark_grid(n, with_springs));
}

// A weightless world of `bodies` 8 x 8 grids, far apart, no obstacles; `configure(b, def)` may
// change body b's definition before it is added.
meko::World grid_world(int bodies, bool with_springs, meko::Integrator integrator, bool body_contact = true,
                       int workers = 1, const std::function<void(int, meko::BodyDef&)>& configure = {})
{
    meko::WorldDef def;
    def.sleeping = false; // measure the work of every step, also once bodies are at rest
    def.gravity = {0.0, 0.0};
    def.integrator = integrator;
    def.dt = 1.0 / 240.0;
    def.contact.bodies = body_contact;
    def.workers = workers;
    meko::World world(def);
    const meko::Asset asset = grid_asset(8, with_springs);
    for (int b = 0; b < bodies; ++b) {
        meko::BodyDef body;
        body.position = {2.0 * b, 0.0};
        body.rotation = 0.01 * b; // slightly different bodies, so nothing is trivially repeated
        if (configure) configure(b, body);
        world.add_body(asset, body);
    }
    return world;
}

// One symplectic-Euler step of a sprung world: the spring force pass plus integration.
void BM_SpringsAndIntegration(benchmark::State& state)
{
    meko::World world =
        grid_world(static_cast<int>(state.range(0)), true, meko::Integrator::symplectic_euler);
    for (auto _ : state) world.advance(1.0 / 240.0);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(world.spring_count()));
    state.counters["springs"] = static_cast<double>(world.spring_count());
    state.counters["particles"] = static_cast<double>(world.particle_count());
}
BENCHMARK(BM_SpringsAndIntegration)->RangeMultiplier(8)->Range(1, 512);

// The spring pass alone at 10^5 particles (1,563 grids of 8 x 8, 262,000 springs), in ns per
// spring: a step with springs minus the same step without (integration only), body contact off,
// with 1 and 2 workers. The step's own time is reported too.
void BM_SpringPass(benchmark::State& state)
{
    constexpr int bodies = 1563;
    const int workers = static_cast<int>(state.range(0));
    meko::World sprung = grid_world(bodies, true, meko::Integrator::symplectic_euler, false, workers);
    meko::World bare = grid_world(bodies, false, meko::Integrator::symplectic_euler, false, workers);
    double with_springs = 0.0;
    double without = 0.0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        sprung.advance(1.0 / 240.0);
        const auto t1 = std::chrono::steady_clock::now();
        bare.advance(1.0 / 240.0);
        const auto t2 = std::chrono::steady_clock::now();
        with_springs += std::chrono::duration<double>(t1 - t0).count();
        without += std::chrono::duration<double>(t2 - t1).count();
    }
    const double steps = static_cast<double>(state.iterations());
    const double springs = static_cast<double>(sprung.spring_count());
    state.counters["ns_per_spring"] = 1e9 * (with_springs - without) / steps / springs;
    state.counters["step_ms"] = 1e3 * with_springs / steps;
    state.counters["particles"] = static_cast<double>(sprung.particle_count());
    state.counters["springs"] = springs;
}
BENCHMARK(BM_SpringPass)->Arg(1)->Arg(2)->UseRealTime();

// What an unused feature costs a step: 64 grids of 8 x 8 (4,096 particles, 10,304 springs), far
// apart, weightless, symplectic Euler. Arg 0: nothing but springs (the baseline); 1: one obstacle
// segment 1 km below, which no body ever nears; 2: body contact on, bodies never near each other;
// 3: both. The overhead of an unused feature is its time over the baseline's.
void BM_UnusedFeature(benchmark::State& state)
{
    const int variant = static_cast<int>(state.range(0));
    const bool contact = variant == 2 || variant == 3;
    meko::World world = grid_world(64, true, meko::Integrator::symplectic_euler, contact);
    if (variant == 1 || variant == 3) {
        const std::vector<meko::Vec2> far_floor{{-10.0, -1000.0}, {200.0, -1000.0}};
        world.add_obstacle(far_floor);
    }
    for (auto _ : state) world.advance(1.0 / 240.0);
    const char* labels[] = {"baseline", "obstacles unused", "body contact unused", "both unused"};
    state.SetLabel(labels[variant]);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(world.particle_count()));
}
BENCHMARK(BM_UnusedFeature)->DenseRange(0, 3)->Repetitions(5)->ReportAggregatesOnly(true);

// Pay only for what is used: one body of 64 (BM_UnusedFeature's baseline world, 4,096 particles)
// uses a feature, the other 63 do not. Arg 0: no body does (the baseline); 1: the stretch limit; 2:
// an external force on one of its particles every step; 3: shape matching; 4: gas pressure. The
// time over the baseline is what that one body's feature costs the whole step: its own work
// (about a 64th of the feature's cost on every body, BM_BodyModel) plus whatever the 63 others pay.
void BM_FeatureOnOneBody(benchmark::State& state)
{
    const int variant = static_cast<int>(state.range(0));
    meko::World world = grid_world(64, true, meko::Integrator::symplectic_euler, false, 1,
                                   [variant](int b, meko::BodyDef& body) {
                                       if (b != 0) return;
                                       if (variant == 1) body.stretch_limit = true;
                                       if (variant == 3) body.shape_stiffness = 0.5;
                                       if (variant == 4) body.pressure = 500.0;
                                   });
    for (auto _ : state) {
        if (variant == 2) world.apply_force(0, {0.0, 1e-3});
        world.advance(1.0 / 240.0);
    }
    const char* labels[] = {"no body", "stretch limit", "external force", "shape matching", "gas pressure"};
    state.SetLabel(labels[variant]);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(world.particle_count()));
}
BENCHMARK(BM_FeatureOnOneBody)->DenseRange(0, 4)->Repetitions(5)->ReportAggregatesOnly(true);

// What a body model costs a step, per particle: 64 grids of 8 x 8 (4,096 particles), weightless,
// symplectic Euler. Arg 0: plain springs (the baseline, what a scene without models runs); 1: gas
// pressure on every body; 2: shape matching on every body; 3: both. A model's cost is its time
// over the baseline's; a scene that uses neither runs exactly the baseline (the world keeps no
// list of pressurised or shape-matched bodies, and the step tests only that the list is empty).
void BM_BodyModel(benchmark::State& state)
{
    const int variant = static_cast<int>(state.range(0));
    meko::World world = grid_world(64, true, meko::Integrator::symplectic_euler, true, 1,
                                   [variant](int, meko::BodyDef& body) {
                                       if (variant == 1 || variant == 3) body.pressure = 500.0;
                                       if (variant == 2 || variant == 3) body.shape_stiffness = 0.5;
                                   });
    for (auto _ : state) world.advance(1.0 / 240.0);
    const char* labels[] = {"springs only", "pressure", "shape matching", "pressure + shape matching"};
    state.SetLabel(labels[variant]);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(world.particle_count()));
}
BENCHMARK(BM_BodyModel)->DenseRange(0, 3)->Repetitions(5)->ReportAggregatesOnly(true);

// The same step without springs: integration alone (the difference to the above is the spring pass).
void BM_Integration(benchmark::State& state)
{
    const auto integrator = static_cast<meko::Integrator>(state.range(1));
    meko::World world = [&] {
        try {
            return grid_world(static_cast<int>(state.range(0)), false, integrator);
        } catch (const std::exception& e) {
            state.SkipWithError(e.what());
            return meko::World();
        }
    }();
    for (auto _ : state) world.advance(1.0 / 240.0);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(world.particle_count()));
    state.SetLabel(meko::to_string(integrator));
}
BENCHMARK(BM_Integration)
    ->ArgsProduct(
        {{512},
         {static_cast<int>(meko::Integrator::paper_euler), static_cast<int>(meko::Integrator::euler),
          static_cast<int>(meko::Integrator::symplectic_euler), static_cast<int>(meko::Integrator::verlet),
          static_cast<int>(meko::Integrator::rk2), static_cast<int>(meko::Integrator::rk4)}});

// Spring force pass with each integrator's number of evaluations per step.
void BM_StepPerIntegrator(benchmark::State& state)
{
    const auto integrator = static_cast<meko::Integrator>(state.range(0));
    meko::World world = grid_world(64, true, integrator);
    for (auto _ : state) world.advance(1.0 / 240.0);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(world.particle_count()));
    state.SetLabel(meko::to_string(integrator));
}
BENCHMARK(BM_StepPerIntegrator)->DenseRange(0, 5);

// A terrain polyline of `segments` equal-width pieces over x in [-50, 50] (m), heights from a
// few sine waves: the same extent and shape at every segment count.
std::vector<meko::Vec2> collision_terrain(int segments)
{
    std::vector<meko::Vec2> points;
    for (int k = 0; k <= segments; ++k) {
        const double x = -50.0 + 100.0 * k / segments;
        points.push_back({x, 2.0 * std::sin(x / 7.0) + 0.5 * std::sin(x / 1.3) + 0.1 * std::sin(x * 3.1)});
    }
    return points;
}

// Height of a polyline over x (linear between its points).
double terrain_height(const std::vector<meko::Vec2>& points, double x)
{
    std::size_t k = 1;
    while (k + 1 < points.size() && points[k].x < x) ++k;
    const meko::Vec2 a = points[k - 1], b = points[k];
    return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
}

// Contact resolution of one particle falling onto a terrain of `segments` segments (range(0)):
// 1,024 particles spread over the whole terrain, 0 to 10 cm above it, falling at up to 6 m/s, so
// about half of the moves hit it. With the broad phase the cost hardly depends on the
// number of segments.
void BM_CollisionPerParticle(benchmark::State& state)
{
    const auto segments = static_cast<int>(state.range(0));
    const std::vector<meko::Vec2> terrain = collision_terrain(segments);
    meko::Obstacles obstacles;
    obstacles.add_polyline(terrain);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> along(-49.9, 49.9);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<meko::Vec2> from(1024);
    std::vector<meko::Vec2> velocity(1024);
    for (std::size_t k = 0; k < from.size(); ++k) {
        const double x = along(random);
        from[k] = {x, terrain_height(terrain, x) + 0.1 * unit(random)};
        velocity[k] = {4.0 * unit(random) - 2.0, -6.0 * unit(random)};
    }
    const meko::ContactModel model;
    const double h = 1.0 / 60.0;
    std::size_t k = 0;
    long hits = 0;
    for (auto _ : state) {
        const meko::ParticleMove move =
            meko::resolve_particle_move(obstacles, model, from[k], from[k] + h * velocity[k], velocity[k],
                                        from[k] + meko::Vec2{0.0, 0.5});
        hits += move.bounces > 0;
        benchmark::DoNotOptimize(move);
        k = (k + 1) % from.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["segments"] = segments;
    state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CollisionPerParticle)->Arg(1)->Arg(10)->Arg(2000)->Arg(4096);

// A world step with 16 bodies (6 x 6 grids) resting on a flat 20 m floor cut into `segments`
// (range(0)) collinear pieces: the whole-step cost of detailed terrain, which should barely grow
// from 10 to 2,000 segments.
void BM_CollisionFloorStep(benchmark::State& state)
{
    const auto segments = static_cast<int>(state.range(0));
    meko::WorldDef def;
    def.sleeping = false; // measure the work of every step, also once bodies are at rest
    def.dt = 1.0 / 120.0;
    def.substeps = 1; // one integrator step per iteration, whatever auto would pick
    meko::World world(def);
    std::vector<meko::Vec2> floor;
    for (int k = 0; k <= segments; ++k) floor.push_back({-10.0 + 20.0 * k / segments, 0.0});
    world.add_obstacle(floor);
    const meko::Asset asset = grid_asset(6, true);
    for (int b = 0; b < 16; ++b) {
        meko::BodyDef body;
        body.position = {-9.0 + 1.2 * b, 0.25};
        world.add_body(asset, body);
    }
    for (int s = 0; s < 240; ++s) world.step(); // settle on the floor
    for (auto _ : state) world.step();
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(world.particle_count()));
    state.counters["segments"] = segments;
}
BENCHMARK(BM_CollisionFloorStep)->Arg(10)->Arg(2000);

// Decoding a binary .meko image of an n x n grid body, CRC and validation included, in bytes per
// second (file bytes). Target: 1 GB/s or more for the 64 x 64 and 256 x 256 grids.
void BM_AssetLoadBinary(benchmark::State& state)
{
    const auto bytes =
        meko::encode_asset_binary(grid_asset(static_cast<std::uint32_t>(state.range(0)), true));
    for (auto _ : state) benchmark::DoNotOptimize(meko::decode_asset_binary(bytes, "bench"));
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
    state.counters["file_bytes"] = static_cast<double>(bytes.size());
}
BENCHMARK(BM_AssetLoadBinary)->Arg(8)->Arg(64)->Arg(256);

// The same with a picture: a texture coordinate per particle (TXTR and TXUV). Target: 1 GB/s too.
void BM_AssetLoadBinaryTextured(benchmark::State& state)
{
    meko::Asset asset = grid_asset(static_cast<std::uint32_t>(state.range(0)), true);
    asset.texture.image = "grid.png";
    asset.texture.width = asset.texture.height = 512;
    asset.texture.metres_per_pixel = 0.01;
    asset.texture.skirt = 0.02;
    for (const meko::Vec2 p : asset.positions)
        asset.texture.coords.push_back({0.5 + p.x / 5.12, 0.5 - p.y / 5.12});
    const auto bytes = meko::encode_asset_binary(asset);
    for (auto _ : state) benchmark::DoNotOptimize(meko::decode_asset_binary(bytes, "bench"));
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
    state.counters["file_bytes"] = static_cast<double>(bytes.size());
}
BENCHMARK(BM_AssetLoadBinaryTextured)->Arg(8)->Arg(64)->Arg(256);

// Decoding the same body as .meko.json text, in MB/s.
void BM_AssetLoadJson(benchmark::State& state)
{
    const std::string text =
        meko::encode_asset_json(grid_asset(static_cast<std::uint32_t>(state.range(0)), true));
    for (auto _ : state) benchmark::DoNotOptimize(meko::decode_asset_json(text, "bench"));
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
    state.counters["file_bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_AssetLoadJson)->Arg(8)->Arg(64);

} // namespace

BENCHMARK_MAIN();
