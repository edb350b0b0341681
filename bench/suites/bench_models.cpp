// The body models suite: the same drop with plain springs, gas pressure, shape matching and both,
// across sample hulls and mesh algorithms. Does the body keep its area and its shape at rest, and
// does any triangle fold? The records hold no timings, so they are the same on any machine; what a
// model costs per particle is BM_BodyModel in the runtime micro-benchmarks.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "bench_drop_problem.hpp"
#include "bench_meko.hpp"
#include "bench_suites.hpp"

namespace meko::bench {

namespace {

constexpr double body_size = 1.0;      // m, every hull is scaled to this bounding box
constexpr double drop_seconds = 3.0;   // s: fall from 1.5 m, impact, settling
constexpr double settle_seconds = 1.0; // s at the end over which the resting shape is measured
constexpr double frame = 1.0 / 60.0;   // s, stepped with auto substeps
// Gas pressure as a multiple of the body's weight per metre of width: the load the gas carries.
constexpr double pressure_per_weight = 20.0;
constexpr double shape_stiffness = 0.5;

struct Model {
    const char* label;
    bool pressure;
    bool shape;
};
constexpr Model models[] = {
    {"springs", false, false}, {"pressure", true, false}, {"shape", false, true}, {"both", true, true}};

struct Mesh {
    const char* label;
    meshgen::Algorithm algorithm;
};

std::vector<Mesh> meshes(Scale scale)
{
    if (scale == Scale::smoke) return {{"greedy", meshgen::Algorithm::greedy}};
    return {{"greedy", meshgen::Algorithm::greedy},
            {"cdt", meshgen::Algorithm::cdt},
            {"refined", meshgen::Algorithm::refined}};
}

BodyDef body_def(const Asset& asset, const Model& model)
{
    BodyDef def;
    def.position = {0.0, 1.5};
    def.rotation = 0.3;
    double mass = 0.0;
    for (const double m : asset.masses) mass += m;
    if (model.pressure) def.pressure = pressure_per_weight * mass * 9.81 / body_size;
    if (model.shape) def.shape_stiffness = shape_stiffness;
    return def;
}

// Largest distance of a particle from the rest shape best fitted to the body (rotation found by
// the closed-form 2D polar decomposition about the centre of mass), over the body size.
double shape_error(const World& world, const Asset& asset)
{
    const Body& b = world.bodies()[0];
    const Vec2 c = world.center_of_mass(world.bodies()[0].id);
    double sxx = 0.0, sxy = 0.0, syx = 0.0, syy = 0.0;
    for (std::uint32_t k = 0; k < b.particle_count; ++k) {
        const Vec2 r = world.position(b.first_particle + k) - c;
        const Vec2 q = asset.positions[k];
        sxx += asset.masses[k] * r.x * q.x;
        sxy += asset.masses[k] * r.x * q.y;
        syx += asset.masses[k] * r.y * q.x;
        syy += asset.masses[k] * r.y * q.y;
    }
    const double angle = std::atan2(syx - sxy, sxx + syy), cs = std::cos(angle), sn = std::sin(angle);
    double worst = 0.0;
    for (std::uint32_t k = 0; k < b.particle_count; ++k) {
        const Vec2 q = asset.positions[k];
        const Vec2 goal = c + Vec2{cs * q.x - sn * q.y, sn * q.x + cs * q.y};
        worst = std::max(worst, length(world.position(b.first_particle + k) - goal));
    }
    return worst / body_size;
}

nlohmann::json measure(const std::string& hull, const Mesh& mesh, const Asset& asset, const Model& model)
{
    BodyScene scene;
    scene.asset = asset;
    scene.world.dt = frame;
    scene.obstacles.push_back(floor_line(5.0));
    scene.bodies.push_back(body_def(asset, model));
    World world = build_world(scene);
    const BodyId id = world.bodies()[0].id;
    const int frames = static_cast<int>(std::lround(drop_seconds / frame));
    const int settling = static_cast<int>(std::lround(settle_seconds / frame));
    double area = 0.0, shape = 0.0;
    std::size_t inverted = 0;
    for (int f = 0; f < frames; ++f) {
        world.step();
        inverted = std::max(inverted, inverted_triangles(world, id));
        if (f < frames - settling) continue;
        area = std::max(area,
                        std::abs(world.hull_area(id) - world.body(id).rest_area) / world.body(id).rest_area);
        shape = std::max(shape, shape_error(world, asset));
    }
    return {{"hull", hull},
            {"algorithm", mesh.label},
            {"model", model.label},
            {"particles", asset.positions.size()},
            {"substeps", world.substeps()},
            {"rest_area_error", area},
            {"rest_shape_error", shape},
            {"max_inverted_triangles", inverted},
            {"finite", world_is_finite(world)}};
}

} // namespace

SuiteResult run_models_suite(const SuiteContext& context)
{
    std::vector<std::string> names{"star"};
    if (context.scale != Scale::smoke) names = {"blob", "star", "plus"};
    if (context.scale == Scale::full)
        names = {"blob", "circle200", "gear", "horseshoe", "letter_c", "plus", "star"};
    nlohmann::json records = nlohmann::json::array();
    for (const std::string& name : names) {
        const auto hull = sample_hull(context.samples, name);
        for (const Mesh& mesh : meshes(context.scale)) {
            const Asset asset = scaled_to_size(bake_sample(hull, mesh.algorithm), body_size);
            for (const Model& model : models) {
                std::cerr << "[bench] models: " << name << ", " << mesh.label << ", " << model.label << '\n';
                records.push_back(measure(name, mesh, asset, model));
            }
        }
    }
    SuiteResult result;
    for (const auto& r : records) {
        if (r["hull"] != "blob" || r["algorithm"] != "greedy") continue;
        result.summary.push_back(
            {"models", "blob greedy " + r["model"].get<std::string>(),
             "area " + format_number(100.0 * r["rest_area_error"].get<double>()) + "%, shape " +
                 format_number(100.0 * r["rest_shape_error"].get<double>()) + "% of size, folded " +
                 std::to_string(r["max_inverted_triangles"].get<std::size_t>())});
    }
    const nlohmann::json parameters = {
        {"body_size_m", body_size},
        {"drop_height_m", 1.5},
        {"drop_seconds", drop_seconds},
        {"rest_window_s", settle_seconds},
        {"frame_s", frame},
        {"substeps", "auto"},
        {"integrator", "symplectic-euler"},
        {"materials", "the sample hulls' own, as baked"},
        {"pressure_rule",
         "pressure = " + format_number(pressure_per_weight) + " * body weight / body width (N/m)"},
        {"shape_stiffness", shape_stiffness},
        {"errors", "rest_*: worst over the last rest_window_s; shape = largest particle distance from the "
                   "fitted rest shape / body size; inverted: most fill triangles folded at one time"},
    };
    result.document = result_document("models", context.scale, parameters, records);
    return result;
}

} // namespace meko::bench
