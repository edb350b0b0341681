#include "bench_meko.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>

#include "meko/error.hpp"

namespace meko::bench {

namespace {

// The problem's world; its WorldDef::dt is the problem's step, its sub-steps auto.
World drop_world(const DropProblem& problem, Integrator integrator)
{
    WorldDef def;
    def.gravity = problem.gravity;
    def.integrator = integrator;
    def.dt = problem.step_dt;
    def.contact.friction = problem.friction;
    def.contact.restitution = problem.restitution;
    def.contact.bodies = problem.body_contact;
    def.contact.self = false;
    World world(def);
    for (const auto& line : problem.obstacles) world.add_obstacle(line);
    for (const Vec2 origin : problem.body_origins) {
        BodyDef body;
        body.position = origin;
        world.add_body(problem.body, body);
    }
    return world;
}

} // namespace

DropRun run_meko_drop(const DropProblem& problem, Integrator integrator)
{
    World world = drop_world(problem, integrator); // advance(h) takes one step of h, whatever the sub-steps
    const auto start = std::chrono::steady_clock::now();
    for (int step = 0; step < problem.steps; ++step) world.advance(problem.step_dt);
    const auto stop = std::chrono::steady_clock::now();
    return {world_positions(world), std::chrono::duration<double>(stop - start).count(), 0,
            world.last_body_contacts(), world.last_contacts()};
}

DropRun run_meko_frames(const DropProblem& problem, Integrator integrator)
{
    World world = drop_world(problem, integrator);
    const auto start = std::chrono::steady_clock::now();
    for (int step = 0; step < problem.steps; ++step) world.step();
    const auto stop = std::chrono::steady_clock::now();
    return {world_positions(world), std::chrono::duration<double>(stop - start).count(), world.substeps(),
            world.last_body_contacts(), world.last_contacts()};
}

std::vector<Vec2> world_positions(const World& world)
{
    std::vector<Vec2> positions(world.particle_count());
    const auto x = world.positions_x();
    const auto y = world.positions_y();
    for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = {x[i], y[i]};
    return positions;
}

double rms_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b)
{
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) sum += length_squared(a[i] - b[i]);
    return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}

bool world_is_finite(const World& world)
{
    const auto finite = [](std::span<const double> values) {
        return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
    };
    return finite(world.positions_x()) && finite(world.positions_y()) && finite(world.velocities_x()) &&
           finite(world.velocities_y());
}

std::size_t inverted_triangles(const World& world, BodyId body)
{
    std::size_t inverted = 0;
    for (const AssetTriangle& t : world.triangles(body)) {
        const Vec2 a = world.position(t.a);
        if (cross(world.position(t.b) - a, world.position(t.c) - a) <= 0.0) ++inverted;
    }
    return inverted;
}

std::vector<std::filesystem::path> sample_hull_files(const std::filesystem::path& folder)
{
    std::vector<std::filesystem::path> files;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        const std::string name = entry.path().filename().string();
        if (name.size() > 10 && name.ends_with(".hull.json")) files.push_back(entry.path());
    }
    if (error) throw Error(folder.string(), "", "cannot list the sample hulls: " + error.message());
    std::sort(files.begin(), files.end());
    return files;
}

std::filesystem::path sample_hull(const std::filesystem::path& folder, std::string_view name)
{
    auto path = folder / (std::string(name) + ".hull.json");
    if (!std::filesystem::is_regular_file(path)) throw Error(path.string(), "", "sample hull not found");
    return path;
}

Asset bake_sample(const std::filesystem::path& hull_file, meshgen::Algorithm algorithm)
{
    return meshgen::bake(meshgen::read_hull_file(hull_file), algorithm);
}

Asset deformed_start(const Asset& asset, double stretch)
{
    Asset deformed = asset;
    for (Vec2& p : deformed.positions) p = {p.x * stretch, p.y / stretch};
    return deformed;
}

} // namespace meko::bench

namespace meko::bench {

namespace {

// Even-odd test of p against the closed polygon through `hull`'s particles.
bool inside_polygon(const World& world, std::span<const std::uint32_t> hull, Vec2 p)
{
    bool inside = false;
    for (std::size_t k = 0, prev = hull.size() - 1; k < hull.size(); prev = k++) {
        const Vec2 a = world.position(hull[prev]);
        const Vec2 b = world.position(hull[k]);
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
            inside = !inside;
    }
    return inside;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b)
{
    const Vec2 ab = b - a;
    const double len2 = length_squared(ab);
    const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return length(p - (a + ab * t));
}

double distance_to_polygon(const World& world, std::span<const std::uint32_t> hull, Vec2 p)
{
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0, prev = hull.size() - 1; k < hull.size(); prev = k++) {
        nearest =
            std::min(nearest, distance_to_segment(p, world.position(hull[prev]), world.position(hull[k])));
    }
    return nearest;
}

bool inside_box(const Box& box, Vec2 p)
{
    return p.x >= box.min.x && p.x <= box.max.x && p.y >= box.min.y && p.y <= box.max.y;
}

} // namespace

double deepest_penetration(const World& world)
{
    const auto count = static_cast<std::uint32_t>(world.bodies().size());
    std::vector<Box> boxes(count);
    for (std::uint32_t k = 0; k < count; ++k) boxes[k] = world.bounding_box(world.bodies()[k].id);
    double deepest = 0.0;
    for (std::uint32_t a = 0; a < count; ++a) {
        for (std::uint32_t b = 0; b < count; ++b) {
            const Box& ba = boxes[a];
            const Box& bb = boxes[b];
            if (a == b || ba.min.x > bb.max.x || bb.min.x > ba.max.x || ba.min.y > bb.max.y ||
                bb.min.y > ba.max.y)
                continue;
            const auto polygon = world.hull(world.bodies()[b].id);
            if (polygon.size() < 3) continue;
            for (const std::uint32_t particle : world.hull(world.bodies()[a].id)) {
                const Vec2 p = world.position(particle);
                if (!inside_box(bb, p) || !inside_polygon(world, polygon, p)) continue;
                deepest = std::max(deepest, distance_to_polygon(world, polygon, p));
            }
        }
    }
    return deepest;
}

Vec2 total_momentum(const World& world)
{
    Vec2 sum;
    const auto m = world.masses();
    for (std::uint32_t i = 0; i < world.particle_count(); ++i) sum += world.velocity(i) * m[i];
    return sum;
}

double momentum_scale(const World& world)
{
    double sum = 0.0;
    const auto m = world.masses();
    for (std::uint32_t i = 0; i < world.particle_count(); ++i) sum += m[i] * length(world.velocity(i));
    return sum;
}

World build_world(const BodyScene& scene)
{
    World world(scene.world);
    for (const auto& line : scene.obstacles) world.add_obstacle(line);
    for (const BodyDef& body : scene.bodies) world.add_body(scene.asset, body);
    return world;
}

std::vector<Vec2> floor_line(double half_width)
{
    return {{-half_width, 0.0}, {half_width, 0.0}};
}

} // namespace meko::bench

namespace meko::bench {

double predicted_stable_dt(const Asset& asset)
{
    return asset.metrics.stable_dt > 0.0 ? asset.metrics.stable_dt : conservative_stable_dt(asset);
}

std::string hull_name(const std::filesystem::path& hull_file)
{
    const std::string name = hull_file.filename().string();
    const std::string suffix = ".hull.json";
    return name.ends_with(suffix) ? name.substr(0, name.size() - suffix.size()) : name;
}

} // namespace meko::bench
