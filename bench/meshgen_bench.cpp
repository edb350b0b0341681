// Mesh building time of every algorithm for hulls of 10 to 1,000 vertices, and the cost of the
// quality metrics. Run in Release on a quiet machine:
//   build/mesh-release/bin/meko_bench_meshgen --benchmark_out=bench/results/meshgen.json
//   --benchmark_out_format=json
// The issue-13 targets (--benchmark_filter=circle): build_circle/greedy/1000 against build_circle/cdt/1000
// (greedy paper, greedy finished and CDT on the 1,000-vertex circle), measure_circle/refined/1000
// (measure_quality of the refined 1,000-vertex circle).

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "meko/meshgen/meshgen.hpp"

namespace {

using meko::meshgen::Algorithm;

// A wavy, concave hull with n vertices: r = 1 + 0.3 sin(5 theta), so every algorithm has
// concavities to deal with (external springs for greedy and cdt-hull).
meko::meshgen::HullSource wavy_hull(int n)
{
    meko::meshgen::HullSource source;
    source.name = "wavy" + std::to_string(n);
    for (int k = 0; k < n; ++k) {
        const double t = 2.0 * std::numbers::pi * k / n;
        const double r = 1.0 + 0.3 * std::sin(5.0 * t);
        source.hull.push_back({r * std::cos(t), r * std::sin(t)});
    }
    return source;
}

// The regular n-gon on the unit circle: the convex hull where every pair of particles is a
// greedy candidate.
meko::meshgen::HullSource circle_hull(int n)
{
    meko::meshgen::HullSource source;
    source.name = "circle" + std::to_string(n);
    for (int k = 0; k < n; ++k) {
        const double t = 2.0 * std::numbers::pi * k / n;
        source.hull.push_back({std::cos(t), std::sin(t)});
    }
    return source;
}

void build_circle(benchmark::State& state, Algorithm algorithm, meko::meshgen::GreedyFinish finish)
{
    auto hull = circle_hull(static_cast<int>(state.range(0)));
    hull.options.greedy_finish = finish;
    std::size_t springs = 0;
    for (auto _ : state) {
        const meko::Asset asset = meko::meshgen::build_mesh(hull, algorithm);
        springs = asset.springs.size();
        benchmark::DoNotOptimize(springs);
    }
    state.counters["vertices"] = static_cast<double>(hull.hull.size());
    state.counters["springs"] = static_cast<double>(springs);
}

void measure_circle(benchmark::State& state, Algorithm algorithm)
{
    const auto hull = circle_hull(static_cast<int>(state.range(0)));
    const meko::Asset asset = meko::meshgen::build_mesh(hull, algorithm);
    for (auto _ : state) benchmark::DoNotOptimize(meko::meshgen::measure_quality(asset));
    state.counters["particles"] = static_cast<double>(asset.positions.size());
    state.counters["springs"] = static_cast<double>(asset.springs.size());
}

void build(benchmark::State& state, Algorithm algorithm)
{
    const auto hull = wavy_hull(static_cast<int>(state.range(0)));
    std::size_t springs = 0;
    for (auto _ : state) {
        const meko::Asset asset = meko::meshgen::build_mesh(hull, algorithm);
        springs = asset.springs.size();
        benchmark::DoNotOptimize(springs);
    }
    state.counters["vertices"] = static_cast<double>(hull.hull.size());
    state.counters["springs"] = static_cast<double>(springs);
}

void measure(benchmark::State& state, Algorithm algorithm)
{
    const auto hull = wavy_hull(static_cast<int>(state.range(0)));
    const meko::Asset asset = meko::meshgen::build_mesh(hull, algorithm);
    for (auto _ : state) benchmark::DoNotOptimize(meko::meshgen::measure_quality(asset));
    state.counters["particles"] = static_cast<double>(asset.positions.size());
    state.counters["springs"] = static_cast<double>(asset.springs.size());
}

void sizes(benchmark::internal::Benchmark* b)
{
    for (int n : {10, 30, 100, 300, 1000}) b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

void small_sizes(benchmark::internal::Benchmark* b)
{
    for (int n : {10, 30, 100, 300}) b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(build_circle, greedy, Algorithm::greedy, meko::meshgen::GreedyFinish::cdt)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(build_circle, greedy_paper, Algorithm::greedy, meko::meshgen::GreedyFinish::none)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(build_circle, greedy_finish_greedy, Algorithm::greedy, meko::meshgen::GreedyFinish::greedy)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(build_circle, cdt, Algorithm::cdt, meko::meshgen::GreedyFinish::cdt)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(measure_circle, refined, Algorithm::refined)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(build, greedy, Algorithm::greedy)->Apply(sizes);
BENCHMARK_CAPTURE(build, cdt, Algorithm::cdt)->Apply(sizes);
BENCHMARK_CAPTURE(build, cdt_hull, Algorithm::cdt_hull)->Apply(sizes);
BENCHMARK_CAPTURE(build, refined, Algorithm::refined)->Apply(sizes);
BENCHMARK_CAPTURE(build, all_pairs, Algorithm::all_pairs)->Apply(sizes);
BENCHMARK_CAPTURE(measure, cdt, Algorithm::cdt)->Apply(sizes);
BENCHMARK_CAPTURE(measure, refined, Algorithm::refined)->Apply(sizes);
BENCHMARK_CAPTURE(measure, all_pairs, Algorithm::all_pairs)->Apply(small_sizes);

} // namespace

BENCHMARK_MAIN();
