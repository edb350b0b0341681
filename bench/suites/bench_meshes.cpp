#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <string>

#include "bench_drop_problem.hpp"
#include "bench_meko.hpp"
#include "bench_meshes_report.hpp"
#include "bench_suites.hpp"

namespace meko::bench {

namespace {

constexpr double body_size = 1.0;    // m, every hull is scaled to this bounding box
constexpr double drop_seconds = 2.0; // s, fall, impact and settling
constexpr double longest_step = 1.0 / 240.0;
constexpr int blow_up_steps = 1000; // steps a body must survive at a stable step
constexpr int blow_up_bisections = 12;
constexpr double blow_up_energy = 10.0; // blow-up: energy above this multiple of the start's

struct MeshPlan {
    bool every_hull = false;
    bool every_variant = false;
    int repeats = 1;
};

MeshPlan plan_for(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return {false, false, 0};
    case Scale::quick: return {false, true, 2};
    case Scale::full: return {true, true, 5};
    }
    return {};
}

// One mesh of the study: an algorithm and the options that distinguish it.
struct Variant {
    std::string label;
    meshgen::Algorithm algorithm{};
    meshgen::GreedyFinish finish = meshgen::GreedyFinish::cdt;
    std::optional<double> refine_min_angle_deg;
};

std::vector<Variant> variants(bool every)
{
    using meshgen::Algorithm;
    using meshgen::GreedyFinish;
    std::vector<Variant> out{
        {"greedy-paper", Algorithm::greedy, GreedyFinish::none, {}},
        {"greedy", Algorithm::greedy, GreedyFinish::cdt, {}},
        {"cdt", Algorithm::cdt, GreedyFinish::cdt, {}},
    };
    if (!every) return out;
    out.insert(out.begin() + 1, {"greedy-finish-greedy", Algorithm::greedy, GreedyFinish::greedy, {}});
    out.push_back({"cdt-hull", Algorithm::cdt_hull, GreedyFinish::cdt, {}});
    for (double angle : {20.0, 25.0, 30.0, 33.0})
        out.push_back({"refined-" + std::to_string(static_cast<int>(angle)), Algorithm::refined,
                       GreedyFinish::cdt, angle});
    out.push_back({"all-pairs", Algorithm::all_pairs, GreedyFinish::cdt, {}});
    return out;
}

Asset bake_variant(const std::filesystem::path& hull_file, const Variant& variant)
{
    meshgen::HullSource hull = meshgen::read_hull_file(hull_file);
    hull.options.greedy_finish = variant.finish;
    if (variant.refine_min_angle_deg) hull.options.refine_min_angle_deg = *variant.refine_min_angle_deg;
    return meshgen::bake(hull, variant.algorithm);
}

// Worst shape error seen over a drop test, sampled after every step.
struct ShapeError {
    double area = 0.0;        // max |A - A0| / A0 of the hull polygon
    double perimeter = 0.0;   // max |P - P0| / P0 of the hull polygon
    double strain = 0.0;      // max |L - L0| / L0 over springs
    std::size_t inverted = 0; // most fill triangles with non-positive signed area at one time
    bool finite = true;
};

void sample_shape(const World& world, ShapeError& error)
{
    const BodyId id = world.bodies()[0].id;
    const Body& body = world.body(id);
    error.area = std::max(error.area, std::abs(world.hull_area(id) - body.rest_area) / body.rest_area);
    error.perimeter = std::max(error.perimeter, std::abs(world.hull_perimeter(id) - body.rest_perimeter) /
                                                    body.rest_perimeter);
    const auto rest = world.spring_rest_lengths();
    for (std::uint32_t s = 0; s < world.spring_count(); ++s) {
        error.strain = std::max(error.strain, std::abs(world.spring_length(s) - rest[s]) / rest[s]);
    }
    error.inverted = std::max(error.inverted, inverted_triangles(world, id));
    error.finite = error.finite && world_is_finite(world);
}

BodyScene drop_scene(const Asset& asset, double h)
{
    BodyScene scene;
    scene.asset = asset;
    scene.world.dt = h;
    scene.obstacles.push_back(floor_line(5.0));
    BodyDef body;
    body.position = {0.0, 1.5};
    body.rotation = 0.3;
    scene.bodies.push_back(body);
    return scene;
}

// Whether the weightless body, with its own damping (as meshgen's prediction counts it), released
// slightly deformed, keeps its energy bounded for blow_up_steps symplectic Euler steps of h.
bool survives(const Asset& asset, double h)
{
    BodyScene scene;
    scene.asset = deformed_start(asset, 1.01);
    scene.world.gravity = {0.0, 0.0};
    scene.world.integrator = Integrator::symplectic_euler;
    scene.world.dt = h;
    scene.world.substeps = 1;
    scene.bodies.push_back(BodyDef{});
    World world = build_world(scene);
    const double start = world.kinetic_energy() + world.potential_energy();
    for (int s = 0; s < blow_up_steps; ++s) {
        world.advance(h);
        const double energy = world.kinetic_energy() + world.potential_energy();
        if (!std::isfinite(energy) || energy > blow_up_energy * start) return false;
    }
    return true;
}

// The largest step the damped body survives, by bisection in log space around the prediction.
double measured_stable_dt(const Asset& asset, double predicted)
{
    double lo = predicted / 8.0;
    double hi = predicted * 8.0;
    if (!survives(asset, lo) || survives(asset, hi)) return NAN;
    for (int k = 0; k < blow_up_bisections; ++k) {
        const double mid = std::sqrt(lo * hi);
        (survives(asset, mid) ? lo : hi) = mid;
    }
    return lo;
}

ShapeError drop_errors(const BodyScene& scene, double h, int steps)
{
    ShapeError error;
    World world = build_world(scene);
    for (int s = 0; s < steps; ++s) {
        world.advance(h);
        sample_shape(world, error);
    }
    return error;
}

double wall_per_step(const BodyScene& scene, double h, int steps, int repeats)
{
    double wall = std::numeric_limits<double>::infinity();
    for (int run = 0; run <= repeats; ++run) { // run 0 is the warm-up
        World world = build_world(scene);
        const auto start = std::chrono::steady_clock::now();
        for (int s = 0; s < steps; ++s) world.advance(h);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (run > 0 || repeats == 0) wall = std::min(wall, seconds);
    }
    return wall / steps;
}

nlohmann::json measure(const std::string& hull, const Variant& variant, const Asset& baked, int repeats)
{
    const Asset asset = scaled_to_size(baked, body_size);
    const double predicted = predicted_stable_dt(asset);
    const double h = std::min(longest_step, 0.5 * predicted);
    const int steps = static_cast<int>(std::ceil(drop_seconds / h));
    const BodyScene scene = drop_scene(asset, h);
    const ShapeError error = drop_errors(scene, h, steps);
    const double measured = measured_stable_dt(asset, predicted);
    const double step_s = wall_per_step(scene, h, steps, repeats);
    const QualityMetrics& m = asset.metrics;
    return {
        {"hull", hull},
        {"algorithm", variant.label},
        {"particles", asset.positions.size()},
        {"springs", asset.springs.size()},
        {"triangles", asset.triangles.size()},
        {"floppy_modes", m.floppy_modes},
        {"min_angle_deg", m.min_triangle_angle_deg},
        {"worst_radius_edge", m.worst_radius_edge},
        {"stable_dt", predicted},
        {"measured_stable_dt", std::isfinite(measured) ? nlohmann::json(measured) : nlohmann::json(nullptr)},
        {"dt", h},
        {"steps", steps},
        {"step_s", step_s},
        {"wall_per_simulated_s", step_s / h},
        {"area_error", error.area},
        {"perimeter_error", error.perimeter},
        {"max_strain", error.strain},
        {"inverted_triangles", error.inverted},
        {"blew_up", !error.finite},
    };
}

// The study's records without the timings (deterministic for a given build).
nlohmann::json quality_records(const nlohmann::json& records)
{
    nlohmann::json out = nlohmann::json::array();
    for (nlohmann::json r : records) {
        r.erase("step_s");
        r.erase("wall_per_simulated_s");
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace

SuiteResult run_meshes_suite(const SuiteContext& context)
{
    const MeshPlan plan = plan_for(context.scale);
    const auto hulls = plan.every_hull
                           ? sample_hull_files(context.samples)
                           : std::vector<std::filesystem::path>{sample_hull(context.samples, "star")};
    nlohmann::json records = nlohmann::json::array();
    for (const auto& hull : hulls) {
        for (const Variant& variant : variants(plan.every_variant)) {
            std::cerr << "[bench] meshes: " << hull_name(hull) << ", " << variant.label << '\n';
            records.push_back(measure(hull_name(hull), variant, bake_variant(hull, variant), plan.repeats));
        }
    }
    SuiteResult result;
    for (const auto& r : records) {
        if (r["hull"] != "star") continue;
        result.summary.push_back({"meshes", "star " + r["algorithm"].get<std::string>(),
                                  format_number(r["step_s"].get<double>() * 1e6) + " us/step, area err " +
                                      format_number(100.0 * r["area_error"].get<double>()) +
                                      "%, max strain " +
                                      format_number(100.0 * r["max_strain"].get<double>()) + "%, inverted " +
                                      std::to_string(r["inverted_triangles"].get<std::size_t>())});
    }
    nlohmann::json parameters = {
        {"body_size_m", body_size},
        {"drop_seconds", drop_seconds},
        {"drop_height_m", 1.5},
        {"integrator", "symplectic-euler"},
        {"dt_rule", "min(1/240 s, stable_dt / 2) per mesh"},
        {"repeats", plan.repeats},
        {"measured_stable_dt_rule", "largest symplectic Euler step of the damped body surviving " +
                                        std::to_string(blow_up_steps) + " steps from a 1% stretch, " +
                                        std::to_string(blow_up_bisections) +
                                        " log bisections in [dt/8, 8 dt]"},
    };
    result.document = result_document("meshes", context.scale, parameters, records);
    // The quality study, timings left out: what docs/meshgen.md shows.
    const nlohmann::json quality = quality_records(records);
    parameters.erase("repeats");
    std::filesystem::create_directories(context.out);
    write_result(context.out, result_document("mesh-quality", context.scale, parameters, quality));
    write_mesh_quality_table(context.out / "mesh-quality.md", quality);
    write_mesh_quality_plot(context.out / "mesh-quality.svg", quality);
    return result;
}

} // namespace meko::bench
