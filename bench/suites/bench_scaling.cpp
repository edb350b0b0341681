#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "bench_drop_problem.hpp"
#include "bench_meko.hpp"
#include "bench_suites.hpp"

namespace meko::bench {

namespace {

constexpr std::array integrators{Integrator::paper_euler, Integrator::euler, Integrator::symplectic_euler,
                                 Integrator::verlet,      Integrator::rk2,   Integrator::rk4};
constexpr double step_dt = 1.0 / 240.0;
constexpr double body_spacing = 1.5; // m between body centres
constexpr int warm_up_steps = 5;

struct ScalingPlan {
    std::vector<double> particle_targets;
    int repeats = 1;
    int max_steps = 2000; // per timing, for the smallest worlds
};

ScalingPlan plan_for(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return {{10.0, 100.0}, 1, 50};
    case Scale::quick: return {{10.0, 1e2, 1e3, 1e4, 1e5}, 2};
    case Scale::full: return {{10.0, 1e2, 1e3, 1e4, 1e5, 1e6}, 3};
    }
    return {};
}

// Copies of the body on a square grid above one long floor segment.
BodyScene many_bodies(const Asset& body, std::size_t count)
{
    BodyScene scene;
    scene.asset = body;
    const auto columns = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
    for (std::size_t k = 0; k < count; ++k) {
        BodyDef def;
        def.position = {body_spacing *
                            (static_cast<double>(k % columns) - 0.5 * static_cast<double>(columns)),
                        1.0 + body_spacing * static_cast<double>(k / columns)};
        scene.bodies.push_back(def);
    }
    scene.obstacles.push_back(floor_line(body_spacing * static_cast<double>(columns)));
    return scene;
}

} // namespace

SuiteResult run_scaling_suite(const SuiteContext& context)
{
    const ScalingPlan plan = plan_for(context.scale);
    const Asset body =
        scaled_to_size(bake_sample(sample_hull(context.samples, "star"), meshgen::Algorithm::greedy), 1.0);
    const double h = std::min(step_dt, 0.5 * predicted_stable_dt(body));
    nlohmann::json records = nlohmann::json::array();
    for (const double target : plan.particle_targets) {
        const auto count =
            static_cast<std::size_t>(std::ceil(target / static_cast<double>(body.positions.size())));
        BodyScene scene = many_bodies(body, count);
        // Every integrator on one worker, and symplectic Euler (the default) on two as well.
        std::vector<std::pair<Integrator, int>> runs;
        for (const Integrator integrator : integrators) runs.emplace_back(integrator, 1);
        runs.emplace_back(Integrator::symplectic_euler, 2);
        for (const auto& [integrator, workers] : runs) {
            std::cerr << "[bench] scaling: " << count * body.positions.size() << " particles, "
                      << to_string(integrator) << ", " << workers << " workers\n";
            scene.world.integrator = integrator;
            scene.world.workers = workers;
            World world = build_world(scene);
            for (int s = 0; s < warm_up_steps; ++s) world.advance(h);
            // About 2e6 particle steps per timing (tens of ms), at least 3 steps.
            const int steps = std::clamp(static_cast<int>(2e6 / static_cast<double>(world.particle_count())),
                                         3, plan.max_steps);
            double best = std::numeric_limits<double>::infinity();
            for (int r = 0; r < plan.repeats; ++r) {
                const auto start = std::chrono::steady_clock::now();
                for (int s = 0; s < steps; ++s) world.advance(h);
                best = std::min(
                    best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            }
            const double per_step = best / steps;
            records.push_back(
                {{"integrator", to_string(integrator)},
                 {"workers", workers},
                 {"bodies", count},
                 {"particles", world.particle_count()},
                 {"springs", world.spring_count()},
                 {"dt", h},
                 {"step_s", per_step},
                 {"ns_per_particle_step", 1e9 * per_step / static_cast<double>(world.particle_count())},
                 {"blew_up", !world_is_finite(world)}});
        }
    }
    SuiteResult result;
    for (const auto& r : records) {
        if (r["integrator"] == "symplectic-euler") {
            result.summary.push_back(
                {"scaling",
                 "symplectic-euler, " + std::to_string(r["particles"].get<std::size_t>()) + " particles, " +
                     std::to_string(r["workers"].get<int>()) + " workers",
                 format_number(r["step_s"].get<double>() * 1e3) + " ms/step, " +
                     format_number(r["ns_per_particle_step"].get<double>()) + " ns/particle"});
        }
    }
    const nlohmann::json parameters = {{"hull", "star"},
                                       {"algorithm", "greedy"},
                                       {"body_size_m", 1.0},
                                       {"dt", h},
                                       {"warm_up_steps", warm_up_steps},
                                       {"repeats", plan.repeats},
                                       {"obstacles", "one floor segment"}};
    result.document = result_document("scaling", context.scale, parameters, records);
    return result;
}

} // namespace meko::bench
