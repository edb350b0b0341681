#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>

#include "bench_drop_problem.hpp"
#include "bench_meko.hpp"
#include "bench_suites.hpp"

// The real-time budget: about 100,000 particles (copies of the refined blob, ~2.7 springs per
// particle) dropped in rows onto a bumpy terrain of 1,000 segments, body contact on, stepped as a
// game would (60 Hz frames of 4 substeps), with 1 and 2 workers. Reports milliseconds per frame.

namespace meko::bench {

namespace {

constexpr double frame_dt = 1.0 / 60.0;
constexpr int substeps = 4;
constexpr double body_size = 1.0;    // m
constexpr double body_spacing = 1.2; // m between body centres
constexpr int rows = 8;
constexpr int terrain_segments = 1000;

struct RealtimePlan {
    double particles = 1e5;
    double seconds = 3.0;
    std::vector<int> workers{1, 2};
};

RealtimePlan plan_for(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return {2e3, 0.25, {1, 2}};
    case Scale::quick: return {1e5, 1.0, {1, 2}};
    case Scale::full: return {1e5, 3.0, {1, 2}};
    }
    return {};
}

double bumps(double x)
{
    return 0.25 * std::sin(0.9 * x) + 0.15 * std::sin(0.31 * x + 1.0);
}

// The blob's stiffness scale that puts its predicted stable step at twice the substep (a margin
// for damping and contact), so that the scene measures speed, not a blow-up.
double stiffness_scale_for(const Asset& body)
{
    const double h = frame_dt / substeps;
    const double stable = predicted_stable_dt(body);
    return std::min(1.0, std::pow(stable / (2.0 * h), 2.0));
}

BodyScene realtime_scene(const Asset& body, std::size_t count, int workers, bool sleeping)
{
    BodyScene scene;
    scene.asset = body;
    scene.world.dt = frame_dt;
    scene.world.substeps = substeps;
    scene.world.workers = workers;
    scene.world.sleeping = sleeping;
    scene.world.contact.friction = 0.5;
    scene.world.contact.bodies = true;
    const std::size_t columns = (count + rows - 1) / rows;
    const double width = body_spacing * static_cast<double>(columns) + 2.0;
    const double left = -0.5 * width;
    for (std::size_t k = 0; k < count; ++k) {
        BodyDef def;
        def.stiffness_scale = stiffness_scale_for(body);
        def.position = {left + 1.0 + body_spacing * (static_cast<double>(k % columns) + 0.5),
                        1.5 + body_spacing * static_cast<double>(k / columns)};
        scene.bodies.push_back(def);
    }
    std::vector<Vec2> terrain;
    for (int k = 0; k <= terrain_segments; ++k) {
        const double x = left + width * k / terrain_segments;
        terrain.push_back({x, bumps(x)});
    }
    const double top = 1.5 + body_spacing * rows + 5.0;
    scene.obstacles.push_back(terrain);
    scene.obstacles.push_back({terrain.front(), {left, top}});
    scene.obstacles.push_back({terrain.back(), {-left, top}});
    return scene;
}

nlohmann::json measure(const BodyScene& scene, double seconds)
{
    World world = build_world(scene);
    const int frames = std::max(1, static_cast<int>(std::lround(seconds / frame_dt)));
    double total = 0.0;
    double worst = 0.0;
    std::uint64_t body_contacts = 0;
    for (int f = 0; f < frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        world.step();
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        total += t;
        worst = std::max(worst, t);
        body_contacts += world.last_body_contacts();
    }
    return {{"workers", world.workers()},
            {"sleeping", world.def().sleeping},
            {"sleeping_bodies_at_end", world.sleeping_bodies()},
            {"bodies", world.bodies().size()},
            {"particles", world.particle_count()},
            {"springs", world.spring_count()},
            {"obstacle_segments", world.obstacles().size()},
            {"frames", frames},
            {"ms_per_frame", 1e3 * total / frames},
            {"worst_frame_ms", 1e3 * worst},
            {"body_contacts_in_last_substep_mean", static_cast<double>(body_contacts) / frames},
            {"deepest_penetration_m", deepest_penetration(world)},
            {"blew_up", !world_is_finite(world)}};
}

} // namespace

SuiteResult run_realtime_suite(const SuiteContext& context)
{
    const RealtimePlan plan = plan_for(context.scale);
    const Asset body = scaled_to_size(
        bake_sample(sample_hull(context.samples, "blob"), meshgen::Algorithm::refined), body_size);
    const auto count =
        static_cast<std::size_t>(std::ceil(plan.particles / static_cast<double>(body.positions.size())));
    nlohmann::json records = nlohmann::json::array();
    // Every step's work with 1 and 2 workers (sleeping off), then 2 workers with sleeping on.
    std::vector<std::pair<int, bool>> runs;
    for (const int workers : plan.workers) runs.emplace_back(workers, false);
    runs.emplace_back(plan.workers.back(), true);
    for (const auto& [workers, sleeping] : runs) {
        std::cerr << "[bench] realtime: " << count * body.positions.size() << " particles, " << workers
                  << " workers, sleeping " << (sleeping ? "on" : "off") << "\n";
        records.push_back(measure(realtime_scene(body, count, workers, sleeping), plan.seconds));
    }
    SuiteResult result;
    const double one = records.front()["ms_per_frame"].get<double>();
    for (const auto& r : records) {
        const double ms = r["ms_per_frame"].get<double>();
        std::string value =
            format_number(ms) + " ms/frame (worst " + format_number(r["worst_frame_ms"].get<double>()) + ")";
        if (r["workers"].get<unsigned>() > 1) value += ", " + format_number(one / ms) + "x one worker";
        result.summary.push_back({"realtime",
                                  std::to_string(r["particles"].get<std::size_t>()) + " particles, " +
                                      std::to_string(r["workers"].get<unsigned>()) + " workers, sleeping " +
                                      (r["sleeping"].get<bool>() ? "on" : "off"),
                                  value});
    }
    const nlohmann::json parameters = {{"hull", "blob"},
                                       {"algorithm", "refined"},
                                       {"body_particles", body.positions.size()},
                                       {"body_springs", body.springs.size()},
                                       {"body_size_m", body_size},
                                       {"predicted_stable_dt", predicted_stable_dt(body)},
                                       {"stiffness_scale", stiffness_scale_for(body)},
                                       {"frame_dt", frame_dt},
                                       {"substeps", substeps},
                                       {"integrator", "symplectic-euler"},
                                       {"terrain_segments", terrain_segments},
                                       {"rows", rows},
                                       {"seconds", plan.seconds},
                                       {"body_contact", true}};
    result.document = result_document("realtime", context.scale, parameters, records);
    return result;
}

} // namespace meko::bench
