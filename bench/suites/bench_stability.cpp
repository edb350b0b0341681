#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>

#include "bench_drop_problem.hpp"
#include "bench_meko.hpp"
#include "bench_suites.hpp"

namespace meko::bench {

namespace {

// implicit-euler and xpbd are stable at any step: their maps show the top of the search range.
constexpr std::array integrators{Integrator::paper_euler,    Integrator::euler, Integrator::symplectic_euler,
                                 Integrator::verlet,         Integrator::rk2,   Integrator::rk4,
                                 Integrator::implicit_euler, Integrator::xpbd};
constexpr double energy_growth = 10.0; // blow-up: total energy above this multiple of the start's
constexpr double search_low = 1e-4;    // bisection range, as multiples of the predicted stable dt
constexpr double search_high = 8.0;
constexpr int bisections = 14;

struct StabilityPlan {
    int steps = 0;                        // steps a stable run must survive
    std::vector<double> stiffness_scales; // stiffness axis
    bool every_hull = false;              // algorithm axis over every sample hull, or star only
    std::vector<double> damping_scales;   // damped axis: multiples of the baked damping
};

StabilityPlan plan_for(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return {100, {1.0}, false, {1.0}};
    case Scale::quick: return {500, {0.1, 1.0, 10.0, 100.0}, false, {0.1, 1.0, 10.0}};
    case Scale::full: return {2000, {0.01, 0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0}, true, {0.1, 1.0, 10.0}};
    }
    return {};
}

// Weightless, slightly deformed body, undamped by default: its energy is then constant for an
// exact integrator.
BodyScene oscillator(const Asset& asset, double stiffness_scale, double damping_scale = 0.0)
{
    BodyScene scene;
    scene.asset = deformed_start(asset, 1.05);
    scene.world.gravity = {0.0, 0.0};
    BodyDef body;
    body.stiffness_scale = stiffness_scale;
    body.damping_scale = damping_scale;
    scene.bodies.push_back(body);
    return scene;
}

// Blow-up: a non-finite state, or total energy above energy_growth times its start, within `steps`.
// A damped body first loses the energy of its stable modes, and an unstable mode then grows from
// what little it held: for damped scenes the growth counts from the lowest energy seen (above
// 1e-12 of the start, where rounding is all that is left).
bool survives(const BodyScene& scene, Integrator integrator, double h, int steps)
{
    BodyScene own = scene;
    own.world.integrator = integrator;
    own.world.dt = h;
    World world = build_world(own);
    const double start = world.kinetic_energy() + world.potential_energy();
    const bool damped = scene.bodies[0].damping_scale > 0.0;
    double lowest = start;
    for (int s = 0; s < steps; ++s) {
        world.advance(h);
        const double energy = world.kinetic_energy() + world.potential_energy();
        lowest = std::min(lowest, std::max(energy, 1e-12 * start));
        const double base = damped ? lowest : start;
        if (!std::isfinite(energy) || energy > energy_growth * base) return false;
    }
    return world_is_finite(world);
}

// Largest surviving dt by bisection in log space; `bound` says when the range did not bracket it.
double largest_stable_dt(const BodyScene& scene, Integrator integrator, double predicted, int steps,
                         std::string& bound)
{
    double lo = search_low * predicted;
    double hi = search_high * predicted;
    bound = "bracketed";
    if (!survives(scene, integrator, lo, steps)) {
        bound = "below_range";
        return lo;
    }
    if (survives(scene, integrator, hi, steps)) {
        bound = "above_range";
        return hi;
    }
    for (int k = 0; k < bisections; ++k) {
        const double mid = std::sqrt(lo * hi);
        (survives(scene, integrator, mid, steps) ? lo : hi) = mid;
    }
    return lo;
}

// The runtime's own prediction for the scene's body with `integrator` (World::stable_step).
double runtime_prediction(const BodyScene& scene, Integrator integrator)
{
    BodyScene own = scene;
    own.world.integrator = integrator;
    const World world = build_world(own);
    return world.stable_step(world.bodies()[0].id);
}

nlohmann::json finite_or_null(double v)
{
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

void measure(const BodyScene& scene, Integrator integrator, double predicted, int steps,
             const nlohmann::json& base, nlohmann::json& records)
{
    std::string bound;
    const double dt = largest_stable_dt(scene, integrator, predicted, steps, bound);
    const double own = runtime_prediction(scene, integrator);
    nlohmann::json r = base;
    r["integrator"] = to_string(integrator);
    r["predicted_stable_dt"] = predicted;
    r["runtime_predicted_stable_dt"] = finite_or_null(own); // null: stable at any step
    r["ratio_to_runtime_prediction"] = std::isfinite(own) ? nlohmann::json(dt / own) : nlohmann::json();
    r["largest_stable_dt"] = dt;
    r["ratio_to_predicted"] = dt / predicted;
    r["bound"] = bound;
    records.push_back(r);
}

void measure_all(const BodyScene& scene, double predicted, int steps, nlohmann::json base,
                 nlohmann::json& records)
{
    for (const Integrator integrator : integrators)
        measure(scene, integrator, predicted, steps, base, records);
}

} // namespace

SuiteResult run_stability_suite(const SuiteContext& context)
{
    const StabilityPlan plan = plan_for(context.scale);
    nlohmann::json records = nlohmann::json::array();

    const auto star = sample_hull(context.samples, "star");
    const Asset greedy = bake_sample(star, meshgen::Algorithm::greedy);
    for (const double scale : plan.stiffness_scales) {
        std::cerr << "[bench] stability: stiffness x" << scale << '\n';
        // The runtime's symplectic Euler step for the undamped body centres the search.
        const BodyScene scene = oscillator(greedy, scale);
        measure_all(
            scene, runtime_prediction(scene, Integrator::symplectic_euler), plan.steps,
            {{"axis", "stiffness"}, {"hull", "star"}, {"algorithm", "greedy"}, {"stiffness_scale", scale}},
            records);
    }

    const std::vector<std::filesystem::path> hulls =
        plan.every_hull ? sample_hull_files(context.samples) : std::vector<std::filesystem::path>{star};
    for (const auto& hull : hulls) {
        const std::string name = hull_name(hull);
        for (const meshgen::Algorithm algorithm : meshgen::all_algorithms()) {
            std::cerr << "[bench] stability: " << name << ", " << meshgen::to_string(algorithm) << '\n';
            const Asset asset = bake_sample(hull, algorithm);
            const BodyScene scene = oscillator(asset, 1.0);
            measure_all(scene, runtime_prediction(scene, Integrator::symplectic_euler), plan.steps,
                        {{"axis", "algorithm"},
                         {"hull", name},
                         {"algorithm", meshgen::to_string(algorithm)},
                         {"stiffness_scale", 1.0}},
                        records);
        }
    }

    // Damped bodies (the bodies users bake): meshgen's stable_dt, which counts damping, against the
    // measured blow-up of symplectic Euler at 0.1x, 1x and 10x the baked damping.
    for (const auto& hull : hulls) {
        const std::string name = hull_name(hull);
        for (const meshgen::Algorithm algorithm : meshgen::all_algorithms()) {
            const Asset asset = bake_sample(hull, algorithm);
            for (const double damping : plan.damping_scales) {
                std::cerr << "[bench] stability: damped " << name << ", " << meshgen::to_string(algorithm)
                          << ", damping x" << damping << '\n';
                const BodyScene scene = oscillator(asset, 1.0, damping);
                measure(scene, Integrator::symplectic_euler,
                        runtime_prediction(scene, Integrator::symplectic_euler), plan.steps,
                        {{"axis", "damped"},
                         {"hull", name},
                         {"algorithm", meshgen::to_string(algorithm)},
                         {"stiffness_scale", 1.0},
                         {"damping_scale", damping}},
                        records);
            }
        }
    }

    SuiteResult result;
    double worst_damped = 0.0;
    for (const auto& r : records)
        if (r["axis"] == "damped")
            worst_damped = std::max(worst_damped, std::abs(r["ratio_to_predicted"].get<double>() - 1.0));
    result.summary.push_back({"stability", "damped bodies, every hull and algorithm: measured / predicted",
                              "within " + format_number(100.0 * worst_damped) + "%"});
    for (const auto& r : records) {
        if (r["axis"] == "stiffness" && r["stiffness_scale"] == 1.0) {
            result.summary.push_back(
                {"stability", "star greedy, " + r["integrator"].get<std::string>(),
                 "largest stable dt " + format_number(r["largest_stable_dt"].get<double>()) + " s = " +
                     (r["ratio_to_runtime_prediction"].is_null()
                          ? std::string("stable at any step tried (up to 8x the damped stable_dt)")
                          : format_number(r["ratio_to_runtime_prediction"].get<double>()) +
                                " x the runtime's prediction")});
        }
    }
    const nlohmann::json parameters = {
        {"steps", plan.steps},
        {"energy_growth_limit", energy_growth},
        {"blow_up",
         "a non-finite position or velocity, or kinetic + spring energy above 10x its initial value "
         "(damped axis: 10x the lowest energy seen, floored at 1e-12 of the initial) within `steps` "
         "steps; no gravity, start stretched 5% along x, undamped except on the damped axis"},
        {"bisections", bisections},
        {"search_range", {search_low, search_high}},
    };
    result.document = result_document("stability", context.scale, parameters, records);
    return result;
}

} // namespace meko::bench
