#include <algorithm>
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

constexpr double body_size = 1.0;    // m, every hull is scaled to this bounding box
constexpr double drop_seconds = 2.0; // s, fall, impact and settling
constexpr double longest_step = 1.0 / 240.0;

struct MeshPlan {
    bool every_hull = false;
    int repeats = 1;
};

MeshPlan plan_for(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return {false, 0};
    case Scale::quick: return {false, 2};
    case Scale::full: return {true, 5};
    }
    return {};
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
    const BodyId id{0};
    const Body& body = world.body(id);
    error.area = std::max(error.area, std::abs(world.hull_area(id) - body.rest_area) / body.rest_area);
    error.perimeter = std::max(error.perimeter, std::abs(world.hull_perimeter(id) - body.rest_perimeter) /
                                                    body.rest_perimeter);
    const auto rest = world.spring_rest_lengths();
    for (std::uint32_t s = 0; s < world.spring_count(); ++s) {
        error.strain = std::max(error.strain, std::abs(world.spring_length(s) - rest[s]) / rest[s]);
    }
    std::size_t inverted = 0;
    for (const AssetTriangle& t : world.triangles(id)) {
        const Vec2 a = world.position(t.a);
        if (cross(world.position(t.b) - a, world.position(t.c) - a) <= 0.0) ++inverted;
    }
    error.inverted = std::max(error.inverted, inverted);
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

nlohmann::json measure(const std::string& hull, meshgen::Algorithm algorithm, const Asset& baked, int repeats)
{
    const Asset asset = scaled_to_size(baked, body_size);
    const double h = std::min(longest_step, 0.5 * predicted_stable_dt(asset));
    const int steps = static_cast<int>(std::ceil(drop_seconds / h));
    const BodyScene scene = drop_scene(asset, h);

    ShapeError error;
    {
        World world = build_world(scene);
        for (int s = 0; s < steps; ++s) {
            world.advance(h);
            sample_shape(world, error);
        }
    }
    double wall = std::numeric_limits<double>::infinity();
    for (int run = 0; run <= repeats; ++run) { // run 0 is the warm-up
        World world = build_world(scene);
        const auto start = std::chrono::steady_clock::now();
        for (int s = 0; s < steps; ++s) world.advance(h);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (run > 0 || repeats == 0) wall = std::min(wall, seconds);
    }
    return {
        {"hull", hull},
        {"algorithm", meshgen::to_string(algorithm)},
        {"particles", asset.positions.size()},
        {"springs", asset.springs.size()},
        {"triangles", asset.triangles.size()},
        {"floppy_modes", asset.metrics.floppy_modes},
        {"stable_dt", predicted_stable_dt(asset)},
        {"dt", h},
        {"steps", steps},
        {"step_s", wall / steps},
        {"wall_per_simulated_s", wall / (steps * h)},
        {"area_error", error.area},
        {"perimeter_error", error.perimeter},
        {"max_strain", error.strain},
        {"inverted_triangles", error.inverted},
        {"blew_up", !error.finite},
    };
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
        for (const meshgen::Algorithm algorithm : meshgen::all_algorithms()) {
            std::cerr << "[bench] meshes: " << hull_name(hull) << ", " << meshgen::to_string(algorithm)
                      << '\n';
            records.push_back(
                measure(hull_name(hull), algorithm, bake_sample(hull, algorithm), plan.repeats));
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
    const nlohmann::json parameters = {
        {"body_size_m", body_size},
        {"drop_seconds", drop_seconds},
        {"drop_height_m", 1.5},
        {"integrator", "symplectic-euler"},
        {"dt_rule", "min(1/240 s, stable_dt / 2) per mesh"},
        {"repeats", plan.repeats},
    };
    result.document = result_document("meshes", context.scale, parameters, records);
    return result;
}

} // namespace meko::bench
