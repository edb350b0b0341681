// Micro-benchmarks of meko::runtime (Google Benchmark): the spring force pass, integration,
// collision of one particle against a growing number of segments, and asset loading in MB/s.
// Bodies are synthetic grids built here, so this binary needs no meshgen.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "meko/asset.hpp"
#include "meko/asset_io.hpp"
#include "meko/collision.hpp"
#include "meko/obstacle.hpp"
#include "meko/world.hpp"

namespace {

// An n x n grid body of unit-mass particles 0.1 m apart: structural springs (hull kind on the
// border), one diagonal per cell, two fill triangles per cell, the border as the hull loop.
meko::Asset grid_asset(std::uint32_t n, bool with_springs)
{
    meko::Asset asset;
    asset.name = "grid";
    asset.generator = "bench-grid";
    const double spacing = 0.1;
    const double centre = 0.5 * spacing * (n - 1);
    const auto id = [n](std::uint32_t x, std::uint32_t y) { return y * n + x; };
    for (std::uint32_t y = 0; y < n; ++y) {
        for (std::uint32_t x = 0; x < n; ++x) {
            asset.positions.push_back({spacing * x - centre, spacing * y - centre});
            asset.masses.push_back(1.0);
        }
    }
    const auto spring = [&](std::uint32_t i, std::uint32_t j, meko::SpringKind kind) {
        const double rest = meko::length(asset.positions[i] - asset.positions[j]);
        asset.springs.push_back({i, j, rest, 2000.0, 10.0, 20000.0, 100.0, kind});
    };
    for (std::uint32_t y = 0; y < n; ++y) {
        for (std::uint32_t x = 0; x < n; ++x) {
            const bool border_row = y == 0 || y == n - 1;
            const bool border_column = x == 0 || x == n - 1;
            if (with_springs && x + 1 < n) {
                spring(id(x, y), id(x + 1, y),
                       border_row ? meko::SpringKind::hull : meko::SpringKind::internal);
            }
            if (with_springs && y + 1 < n) {
                spring(id(x, y), id(x, y + 1),
                       border_column ? meko::SpringKind::hull : meko::SpringKind::internal);
            }
            if (x + 1 < n && y + 1 < n) {
                if (with_springs) spring(id(x, y), id(x + 1, y + 1), meko::SpringKind::internal);
                asset.triangles.push_back({id(x, y), id(x + 1, y), id(x + 1, y + 1)});
                asset.triangles.push_back({id(x, y), id(x + 1, y + 1), id(x, y + 1)});
            }
        }
    }
    for (std::uint32_t x = 0; x + 1 < n; ++x) asset.hull.push_back(id(x, 0));
    for (std::uint32_t y = 0; y + 1 < n; ++y) asset.hull.push_back(id(n - 1, y));
    for (std::uint32_t x = n - 1; x > 0; --x) asset.hull.push_back(id(x, n - 1));
    for (std::uint32_t y = n - 1; y > 0; --y) asset.hull.push_back(id(0, y));
    asset.metrics.hull_particles = static_cast<std::uint32_t>(asset.hull.size());
    asset.metrics.added_particles = n * n - asset.metrics.hull_particles;
    return asset;
}

// A weightless world of `bodies` 8 x 8 grids, far apart, no obstacles.
meko::World grid_world(int bodies, bool with_springs, meko::Integrator integrator)
{
    meko::WorldDef def;
    def.gravity = {0.0, 0.0};
    def.integrator = integrator;
    def.dt = 1.0 / 240.0;
    meko::World world(def);
    const meko::Asset asset = grid_asset(8, with_springs);
    for (int b = 0; b < bodies; ++b) {
        meko::BodyDef body;
        body.position = {2.0 * b, 0.0};
        body.rotation = 0.01 * b; // slightly different bodies, so nothing is trivially repeated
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

// Contact resolution of one moving particle against `segments` random short obstacle segments.
void BM_CollisionPerParticle(benchmark::State& state)
{
    const auto segments = static_cast<int>(state.range(0));
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-50.0, 50.0);
    std::uniform_real_distribution<double> offset(-1.0, 1.0);
    meko::Obstacles obstacles;
    for (int s = 0; s < segments; ++s) {
        const meko::Vec2 a{coordinate(random), coordinate(random)};
        const std::vector<meko::Vec2> line{a, a + meko::Vec2{offset(random), offset(random)}};
        obstacles.add_polyline(line);
    }
    std::vector<meko::Vec2> from(1024);
    std::vector<meko::Vec2> velocity(1024);
    for (std::size_t k = 0; k < from.size(); ++k) {
        from[k] = {coordinate(random), coordinate(random)};
        velocity[k] = {20.0 * offset(random), 20.0 * offset(random)};
    }
    const meko::ContactModel model;
    const double h = 1.0 / 60.0;
    std::size_t k = 0;
    for (auto _ : state) {
        const meko::ParticleMove move =
            meko::resolve_particle_move(obstacles, model, from[k], from[k] + h * velocity[k], velocity[k]);
        benchmark::DoNotOptimize(move);
        k = (k + 1) % from.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["segments"] = segments;
}
BENCHMARK(BM_CollisionPerParticle)->RangeMultiplier(4)->Range(1, 4096);

// Decoding a binary .meko image of an n x n grid body (validation included), in MB/s.
void BM_AssetLoadBinary(benchmark::State& state)
{
    const auto bytes =
        meko::encode_asset_binary(grid_asset(static_cast<std::uint32_t>(state.range(0)), true));
    for (auto _ : state) benchmark::DoNotOptimize(meko::decode_asset_binary(bytes, "bench"));
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
    state.counters["file_bytes"] = static_cast<double>(bytes.size());
}
BENCHMARK(BM_AssetLoadBinary)->Arg(8)->Arg(64)->Arg(256);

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
