#include "bench_suites.hpp"

namespace meko::bench {

const std::vector<Suite>& all_suites()
{
    static const std::vector<Suite> suites{
        {"peers",
         "meko vs Chipmunk2D, Box2D 2.4 and Box2D v3 (when built): N soft bodies dropped on a terrain, "
         "colliding with each other",
         &run_peers_suite},
        {"work-precision", "error at time T against wall time, per integrator and dt",
         &run_work_precision_suite},
        {"stability", "largest stable dt per integrator against stiffness and mesh algorithm",
         &run_stability_suite},
        {"meshes", "time per step against shape error, per mesh algorithm and sample hull",
         &run_meshes_suite},
        {"models",
         "one body dropped with plain springs, gas pressure, shape matching and both, per hull and mesh "
         "algorithm: area and shape at rest, folded triangles",
         &run_models_suite},
        {"scaling", "time per step from 10 to 10^6 particles", &run_scaling_suite},
        {"realtime",
         "100,000 particles on a 1,000-segment terrain, body contact on, 60 Hz x 4 substeps, 1 and 2 workers",
         &run_realtime_suite},
        {"pile", "100+ bodies poured into a box: time per step, deepest penetration, momentum drift",
         &run_pile_suite},
        {"terrain",
         "bodies dropped on floors of 10 and 2,000 segments of the same shape (meko simulate's path)",
         &run_terrain_suite},
        {"micro", "runtime micro-benchmarks (meko_bench_runtime, Google Benchmark), full runs only",
         &run_micro_suite},
        {"meshgen-micro", "meshgen micro-benchmarks (meko_bench_meshgen, Google Benchmark), full runs only",
         &run_meshgen_micro_suite},
    };
    return suites;
}

} // namespace meko::bench
