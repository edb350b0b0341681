// `meko bench --only terrain`: the same bodies dropped on a floor of 10 segments and on floors of
// the same shape cut into 2,000 and 4,096 segments (and a flat one-segment floor), timed through
// the path `meko simulate` takes: a scene file written to a temporary folder, read with
// read_scene, built with load_world and advanced with World::step(). The broad phase should make
// the many-segment floors cost about the same as the few-segment one.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <unistd.h>
#include <vector>

#include "bench_drop_problem.hpp"
#include "bench_meko.hpp"
#include "bench_suites.hpp"
#include "meko/asset.hpp"
#include "meko/internal/collision.hpp"
#include "meko/internal/file_io.hpp"
#include "meko/scene.hpp"

namespace meko::bench {

namespace {

namespace fs = std::filesystem;

constexpr double frame_dt = 1.0 / 60.0;
constexpr double body_size = 0.5;       // m, bounding box of each body
constexpr double stiffness_scale = 8.0; // as in the pile suite
constexpr double spacing = 0.7;         // m between body centres in the starting grid
constexpr double half_width = 8.0;      // m, half the floor's width
constexpr int base_segments = 10;       // the floor's shape: a zigzag of this many segments
constexpr double zigzag_height = 0.25;  // m, peaks above the valleys (slopes of about 9 degrees)
constexpr double lowest_row = 1.2;      // m above y = 0
constexpr double wall_height = 6.0;     // m
constexpr int reference_segments = 10;  // the ratio is to this floor
constexpr double target_ratio = 1.5;    // the goal: many segments cost at most this times 10
constexpr double tunnel_tolerance = 1e-6;

struct TerrainPlan {
    int bodies = 0;
    double seconds = 0.0;
    std::vector<int> segments;
    int repeats = 1;
};

TerrainPlan plan_for(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return {4, 0.2, {10, 2000}, 1};
    case Scale::quick: return {40, 3.0, {1, 10, 2000, 4096}, 3};
    case Scale::full: return {80, 5.0, {1, 10, 2000, 4096}, 5};
    }
    return {};
}

// The floor, x increasing: one flat segment, or the zigzag's 10 segments each cut into equal
// pieces (segments >= 10; the pieces lie on the zigzag, so every floor has the same shape).
std::vector<Vec2> floor_points(int segments)
{
    if (segments == 1) return {{-half_width, 0.0}, {half_width, 0.0}};
    std::vector<Vec2> base;
    for (int k = 0; k <= base_segments; ++k) {
        base.push_back(
            {-half_width + 2.0 * half_width * k / base_segments, k % 2 == 0 ? zigzag_height : 0.0});
    }
    std::vector<Vec2> points{base.front()};
    for (int k = 0; k < base_segments; ++k) {
        const int pieces = segments / base_segments + (k < segments % base_segments ? 1 : 0);
        for (int j = 1; j <= pieces; ++j) {
            const double t = static_cast<double>(j) / pieces;
            points.push_back(j == pieces ? base[k + 1] : base[k] + (base[k + 1] - base[k]) * t);
        }
    }
    return points;
}

// The floor between two walls, as one polyline.
std::vector<Vec2> box_polyline(const std::vector<Vec2>& floor)
{
    std::vector<Vec2> line{{floor.front().x, wall_height}};
    line.insert(line.end(), floor.begin(), floor.end());
    line.push_back({floor.back().x, wall_height});
    return line;
}

// Obstacle corners as the runtime counts them: every end point except joints where the polyline
// goes exactly straight on.
std::size_t corner_count(const std::vector<Vec2>& line)
{
    std::size_t corners = 0;
    for (std::size_t k = 0; k < line.size(); ++k) {
        const bool inner = k > 0 && k + 1 < line.size();
        if (inner && orientation(line[k - 1], line[k], line[k + 1]) == 0 &&
            dot(line[k] - line[k - 1], line[k + 1] - line[k]) > 0.0)
            continue;
        ++corners;
    }
    return corners;
}

Scene terrain_scene(int bodies, int segments, int substeps)
{
    Scene scene;
    scene.world.integrator = Integrator::symplectic_euler;
    scene.world.stepping = TimeStepping::fixed;
    scene.world.dt = frame_dt;
    scene.world.substeps = substeps;
    scene.world.contact.bodies = true;
    scene.world.contact.self = false;
    scene.obstacles.push_back(box_polyline(floor_points(segments)));
    const int columns = std::clamp((bodies + 3) / 4, 1, 20);
    for (int k = 0; k < bodies; ++k) {
        const int column = k % columns;
        const int row = k / columns;
        SceneBody body;
        body.asset = (column + row) % 2 == 0 ? "star.meko" : "square.meko";
        body.def.position = {spacing * (column - 0.5 * (columns - 1)), lowest_row + spacing * row};
        body.def.rotation = 0.37 * k;
        body.def.stiffness_scale = stiffness_scale;
        scene.bodies.push_back(body);
    }
    return scene;
}

// A temporary folder removed when it goes out of scope.
struct TempFolder {
    fs::path path;
    TempFolder() : path(fs::temp_directory_path() / ("meko_bench_terrain_" + std::to_string(::getpid())))
    {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    ~TempFolder()
    {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
};

struct Timing {
    double load_s = std::numeric_limits<double>::infinity();  // read_scene + load_world
    double steps_s = std::numeric_limits<double>::infinity(); // the World::step() loop
    std::size_t tunneled = 0;
    bool blew_up = false;
    std::size_t particles = 0;
};

// What `meko simulate` does with the file, minus the output: read, build, step.
void time_simulate(const fs::path& scene_file, int frames, const std::vector<Vec2>& floor, Timing& timing)
{
    const auto load_start = std::chrono::steady_clock::now();
    Scene scene = read_scene(scene_file);
    scene.world.sleeping = false; // the cost of the steps, not of bodies at rest
    World world = load_world(scene);
    const auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < frames; ++f) world.step();
    const auto stop = std::chrono::steady_clock::now();
    timing.load_s = std::min(timing.load_s, std::chrono::duration<double>(start - load_start).count());
    timing.steps_s = std::min(timing.steps_s, std::chrono::duration<double>(stop - start).count());
    timing.particles = world.particle_count();
    timing.blew_up = !world_is_finite(world);
    timing.tunneled = 0;
    for (std::uint32_t i = 0; i < world.particle_count(); ++i) {
        const Vec2 p = world.position(i);
        const bool outside =
            p.x < floor.front().x - tunnel_tolerance || p.x > floor.back().x + tunnel_tolerance;
        if (outside || p.y < terrain_height(floor, p.x) - tunnel_tolerance) ++timing.tunneled;
    }
}

} // namespace

SuiteResult run_terrain_suite(const SuiteContext& context)
{
    const TerrainPlan plan = plan_for(context.scale);
    TempFolder temp;
    double stable = std::numeric_limits<double>::infinity();
    for (const char* name : {"star", "square"}) {
        const Asset asset = scaled_to_size(
            bake_sample(sample_hull(context.samples, name), meshgen::Algorithm::greedy), body_size);
        stable = std::min(stable, predicted_stable_dt(asset) / std::sqrt(stiffness_scale));
        write_asset(asset, temp.path / (std::string(name) + ".meko"), AssetFormat::binary);
    }
    const int substeps = std::max(1, static_cast<int>(std::ceil(frame_dt / (0.5 * stable))));
    const int frames = std::max(1, static_cast<int>(std::lround(plan.seconds / frame_dt)));

    std::vector<fs::path> files;
    for (const int segments : plan.segments) {
        files.push_back(temp.path / ("terrain-" + std::to_string(segments) + ".scene.json"));
        write_file_atomically(files.back(),
                              encode_scene_json(terrain_scene(plan.bodies, segments, substeps)));
    }
    // Warm-up, then the floors interleaved in every round, so a change of load hits them alike.
    std::vector<Timing> timings(plan.segments.size());
    Timing warm_up;
    time_simulate(files.front(), std::min(frames, 30), floor_points(plan.segments.front()), warm_up);
    for (int r = 0; r < plan.repeats; ++r) {
        for (std::size_t k = 0; k < plan.segments.size(); ++k) {
            std::cerr << "[bench] terrain: " << plan.segments[k] << " floor segments, " << plan.bodies
                      << " bodies (round " << r + 1 << " of " << plan.repeats << ")\n";
            time_simulate(files[k], frames, floor_points(plan.segments[k]), timings[k]);
        }
    }

    double reference_ms = 0.0;
    for (std::size_t k = 0; k < plan.segments.size(); ++k) {
        if (plan.segments[k] == reference_segments) reference_ms = 1e3 * timings[k].steps_s / frames;
    }
    nlohmann::json records = nlohmann::json::array();
    for (std::size_t k = 0; k < plan.segments.size(); ++k) {
        const int segments = plan.segments[k];
        const double step_ms = 1e3 * timings[k].steps_s / frames;
        const std::vector<Vec2> line = box_polyline(floor_points(segments));
        records.push_back({
            {"floor_segments", segments},
            {"shape", segments == 1 ? "flat" : "zigzag"},
            {"obstacle_segments", line.size() - 1},
            {"obstacle_corners", corner_count(line)},
            {"bodies", plan.bodies},
            {"particles", timings[k].particles},
            {"frame_dt", frame_dt},
            {"substeps", substeps},
            {"steps", frames},
            {"simulated_s", frames * frame_dt},
            {"load_s", timings[k].load_s},
            {"wall_s", timings[k].steps_s},
            {"step_ms", step_ms},
            {"integrator_step_ms", step_ms / substeps},
            {"ratio_to_10_segments",
             reference_ms > 0.0 ? nlohmann::json(step_ms / reference_ms) : nlohmann::json(nullptr)},
            {"tunneled_particles", timings[k].tunneled},
            {"blew_up", timings[k].blew_up},
        });
    }

    const nlohmann::json parameters = {
        {"assets", {"star", "square"}},
        {"algorithm", "greedy"},
        {"body_size_m", body_size},
        {"stiffness_scale", stiffness_scale},
        {"integrator", "symplectic-euler"},
        {"frame_dt", frame_dt},
        {"substeps", substeps},
        {"bodies", plan.bodies},
        {"seconds", plan.seconds},
        {"floor_width_m", 2.0 * half_width},
        {"floor_shape", "zigzag of 10 segments, peaks 0.25 m above valleys; more segments cut each of the 10 "
                        "into equal pieces "
                        "(1 segment: flat)"},
        {"wall_height_m", wall_height},
        {"body_contact", true},
        {"path",
         "scene file written to a temporary folder, read_scene + load_world + World::step() (meko simulate)"},
        {"reference_segments", reference_segments},
        {"target_ratio", target_ratio},
        {"repeats", plan.repeats},
    };

    SuiteResult result;
    for (const auto& r : records) {
        std::string value = format_number(r["step_ms"].get<double>()) + " ms/step";
        if (!r["ratio_to_10_segments"].is_null() && r["floor_segments"] != reference_segments) {
            value += " (" + format_number(r["ratio_to_10_segments"].get<double>()) +
                     "x 10 segments, target <= " + format_number(target_ratio) + ")";
        }
        if (r["tunneled_particles"].get<std::size_t>() > 0) value += ", tunneled";
        if (r["blew_up"].get<bool>()) value += ", blew up";
        result.summary.push_back({"terrain",
                                  std::to_string(r["floor_segments"].get<int>()) + " floor segments, " +
                                      std::to_string(plan.bodies) + " bodies",
                                  value});
    }
    result.document = result_document("terrain", context.scale, parameters, records);
    return result;
}

} // namespace meko::bench
