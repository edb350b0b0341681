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

constexpr std::array integrators{Integrator::paper_euler,    Integrator::euler, Integrator::symplectic_euler,
                                 Integrator::verlet,         Integrator::rk2,   Integrator::rk4,
                                 Integrator::implicit_euler, Integrator::xpbd};
constexpr std::array stiff_scales{1.0, 10.0, 100.0, 1000.0}; // stiff-30hz-xN: N times the body's stiffness
constexpr double frame_dt = 1.0 / 30.0;                      // the paper's hard case: a 30 fps game frame
constexpr double end_time = 1.0;                             // s, time T at which errors are measured
constexpr double blow_up_error = 100.0; // m: an RMS error this large means the run exploded
constexpr double error_target = 1e-3;   // m: the equal-error level of the headline ratio

struct WorkPrecisionScene {
    std::string name;
    std::string description;
    BodyScene scene;
    bool sweep_substeps = false; // sweep substeps of the 30 Hz frame instead of dt itself
};

struct Sweep {
    int levels = 0;  // dt = frame_dt / 2^k for k < levels
    int repeats = 1; // timed runs (after a warm-up) per point
};

Sweep sweep_for(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return {3, 1};
    case Scale::quick: return {7, 1};
    case Scale::full: return {10, 5};
    }
    return {};
}

std::vector<WorkPrecisionScene> scenes(const SuiteContext& context)
{
    const Asset body =
        scaled_to_size(bake_sample(sample_hull(context.samples, "star"), meshgen::Algorithm::greedy), 1.0);
    std::vector<WorkPrecisionScene> list;

    BodyScene free;
    free.asset = deformed_start(body, 1.15);
    free.world.gravity = {0.0, 0.0};
    free.bodies.push_back(BodyDef{});
    list.push_back({"free-oscillation", "deformed body released, no gravity, no contact", free});

    BodyScene drop;
    drop.asset = body;
    drop.obstacles.push_back(floor_line(5.0));
    BodyDef dropped;
    dropped.position = {0.0, 1.0};
    dropped.rotation = 0.3;
    drop.bodies.push_back(dropped);
    list.push_back({"drop", "body dropped 0.5 m onto a floor", drop});

    // The body N times stiffer (damping sqrt(N) times, so the damping ratio stays), released deformed;
    // the 30 Hz frame split into substeps.
    for (const double n : stiff_scales) {
        BodyScene stiff = free;
        stiff.bodies[0].stiffness_scale = n;
        stiff.bodies[0].damping_scale = std::sqrt(n);
        const std::string x = "x" + std::to_string(static_cast<int>(n));
        list.push_back(
            {"stiff-30hz-" + x, "stiffness " + x + ", frame 1/30 s split into substeps", stiff, true});
    }
    return list;
}

struct Point {
    double error = 0.0;
    double wall = 0.0;
    bool blew_up = false;
    double energy_loss = 0.0; // (E(0) - E(T)) / T, J/s: physical damping plus the integrator's own
    std::vector<Vec2> positions;
};

Point simulate(const BodyScene& scene, Integrator integrator, double h, int repeats)
{
    BodyScene own = scene;
    own.world.integrator = integrator;
    own.world.dt = h;
    const int steps = static_cast<int>(std::lround(end_time / h));
    Point point;
    point.wall = std::numeric_limits<double>::infinity();
    for (int run = 0; run <= repeats; ++run) { // run 0 is the warm-up
        World world = build_world(own);
        const double energy = world.kinetic_energy() + world.potential_energy();
        const auto start = std::chrono::steady_clock::now();
        for (int s = 0; s < steps; ++s) world.advance(h);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (run > 0) point.wall = std::min(point.wall, wall);
        if (run == repeats) {
            point.positions = world_positions(world);
            point.blew_up = !world_is_finite(world);
            point.energy_loss = (energy - world.kinetic_energy() - world.potential_energy()) / world.time();
        }
    }
    return point;
}

double smallest_wall_at(const nlohmann::json& records, const std::string& scene,
                        const std::string& integrator, double target)
{
    double best = std::numeric_limits<double>::infinity();
    for (const auto& r : records) {
        if (r["scene"] == scene && r["integrator"] == integrator && !r["blew_up"].get<bool>() &&
            r["error_m"].get<double>() <= target) {
            best = std::min(best, r["wall_s"].get<double>());
        }
    }
    return best;
}

double rk4_stable_step(const BodyScene& scene)
{
    BodyScene own = scene;
    own.world.integrator = Integrator::rk4;
    const World world = build_world(own);
    return world.stable_step(world.bodies()[0].id);
}

struct Cheapest {
    std::string name = "none";
    double wall = std::numeric_limits<double>::infinity();
};

Cheapest cheapest_at(const nlohmann::json& records, const std::string& scene, bool explicit_only)
{
    Cheapest best;
    for (const Integrator integrator : integrators) {
        if (explicit_only && is_unconditionally_stable(integrator)) continue;
        const double w = smallest_wall_at(records, scene, to_string(integrator), error_target);
        if (w < best.wall) best = {to_string(integrator), w};
    }
    return best;
}

// The cheapest integrator reaching the target error, against paper-euler and the cheapest explicit one.
std::string headline(const nlohmann::json& records, const std::string& scene)
{
    const double paper = smallest_wall_at(records, scene, "paper-euler", error_target);
    const Cheapest best = cheapest_at(records, scene, false);
    const Cheapest best_explicit = cheapest_at(records, scene, true);
    if (!std::isfinite(best.wall)) return "no integrator reaches it in this sweep";
    std::string value = best.name + " in " + format_number(best.wall * 1e3) + " ms";
    value += std::isfinite(paper) ? ", paper-euler " + format_number(paper / best.wall) + "x slower"
                                  : ", paper-euler never reaches it";
    if (best_explicit.name != best.name)
        value += std::isfinite(best_explicit.wall)
                     ? ", cheapest explicit (" + best_explicit.name + ") " +
                           format_number(best_explicit.wall / best.wall) + "x slower"
                     : ", no explicit integrator reaches it";
    return value;
}

} // namespace

SuiteResult run_work_precision_suite(const SuiteContext& context)
{
    const Sweep sweep = sweep_for(context.scale);
    nlohmann::json records = nlohmann::json::array();
    nlohmann::json references = nlohmann::json::array();
    SuiteResult result;
    for (const WorkPrecisionScene& wp : scenes(context)) {
        // Reference: RK4 at a step 16 times below the finest swept one; its change when the step
        // is halved once more shows it is converged (reported beside the curves).
        // (and at most a 16th of RK4's own stable step, for the stiffest scenes of short sweeps)
        const double finest = frame_dt / std::pow(2.0, sweep.levels - 1);
        const double h_ref = std::min(finest, rk4_stable_step(wp.scene)) / 16.0;
        std::cerr << "[bench] work-precision: " << wp.name << " reference\n";
        const Point reference = simulate(wp.scene, Integrator::rk4, h_ref, 0);
        const Point half = simulate(wp.scene, Integrator::rk4, 0.5 * h_ref, 0);
        references.push_back({{"scene", wp.name},
                              {"description", wp.description},
                              {"reference_dt", h_ref},
                              {"halving_change_m", rms_distance(reference.positions, half.positions)},
                              {"energy_loss_w", reference.energy_loss},
                              {"stiffness_scale", wp.scene.bodies[0].stiffness_scale}});
        for (const Integrator integrator : integrators) {
            std::cerr << "[bench] work-precision: " << wp.name << ", " << to_string(integrator) << '\n';
            for (int level = 0; level < sweep.levels; ++level) {
                const double h = frame_dt / std::pow(2.0, level);
                const Point p = simulate(wp.scene, integrator, h, sweep.repeats);
                const double error = p.blew_up ? std::numeric_limits<double>::infinity()
                                               : rms_distance(p.positions, reference.positions);
                const bool blew_up = !(error < blow_up_error);
                records.push_back(
                    {{"scene", wp.name},
                     {"integrator", to_string(integrator)},
                     {"dt", h},
                     {"substeps", wp.sweep_substeps ? 1 << level : 1},
                     {"steps", std::lround(end_time / h)},
                     {"error_m", blew_up ? nlohmann::json() : nlohmann::json(error)},
                     {"wall_s", p.wall},
                     {"energy_loss_w", blew_up ? nlohmann::json() : nlohmann::json(p.energy_loss)},
                     {"artificial_loss_w",
                      blew_up ? nlohmann::json() : nlohmann::json(p.energy_loss - reference.energy_loss)},
                     {"blew_up", blew_up}});
            }
        }
        result.summary.push_back(
            {"work-precision", wp.name + ": cheapest to 1 mm RMS at T=1 s", headline(records, wp.name)});
    }
    nlohmann::json parameters = {{"end_time_s", end_time},
                                 {"frame_dt", frame_dt},
                                 {"repeats", sweep.repeats},
                                 {"error_target_m", error_target},
                                 {"blow_up_error_m", blow_up_error},
                                 {"references", references},
                                 {"hull", "star"},
                                 {"algorithm", "greedy"}};
    result.document = result_document("work-precision", context.scale, parameters, records);
    return result;
}

} // namespace meko::bench
