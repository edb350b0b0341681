// meko_query_cost: World queries on the peers scene (bench/suites/bench_drop_problem.hpp: copies of
// the star, 1 m across, dropped onto a bumpy terrain between two walls), settled for 3 s, then a
// fixed number of random queries of one kind near random bodies, for an instruction counter:
//
//   valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file=/dev/null
//            build/release/bin/meko_query_cost 1000 ray 2000
//
// Only the query loop is instrumented (callgrind's client requests), so "Collected" is what the
// queries execute, settling excluded. Kinds: point (query_point), box (query_box of a box half a
// body wide), ray (ray_cast two bodies long), closest (closest_particle within half a body), and
// build: a step (not counted) then one point query, so its count is the index's rebuild plus one
// point query. Also prints the loop's wall time per query, for a run outside valgrind.

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "bench_drop_problem.hpp"
#include "meko/asset.hpp"
#include "meko/world.hpp"

namespace {

// valgrind.h's macros cast the C way.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wpedantic"
void start_counting()
{
    CALLGRIND_START_INSTRUMENTATION;
}
void stop_counting()
{
    CALLGRIND_STOP_INSTRUMENTATION;
}
#pragma GCC diagnostic pop

constexpr double body_size = 1.0;      // m, as in the peers suite
constexpr double settle_seconds = 3.0; // the peers suite's run
constexpr double frame_dt = 1.0 / 60.0;

meko::World settled_world(int bodies)
{
    const meko::Asset star = meko::bench::scaled_to_size(
        meko::read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/star.greedy.meko"), body_size);
    const meko::bench::DropProblem problem =
        meko::bench::make_drop_problem(star, bodies, settle_seconds, frame_dt);
    meko::WorldDef def = meko::default_world_def();
    def.gravity = problem.gravity;
    def.dt = frame_dt;
    def.substeps = meko::auto_substeps;
    def.contact.friction = problem.friction;
    def.contact.restitution = problem.restitution;
    def.contact.bodies = true;
    def.contact.self = false;
    meko::World world(def);
    for (const auto& line : problem.obstacles) world.add_obstacle(line);
    for (const meko::Vec2 origin : problem.body_origins) {
        meko::BodyDef body;
        body.position = origin;
        world.add_body(problem.body, body);
    }
    for (int s = 0; s < problem.steps; ++s) world.step();
    return world;
}

struct Query {
    meko::Vec2 at, to;
};

// Near a random body: its centre moved by up to a body size each way; rays two bodies long.
std::vector<Query> random_queries(const meko::World& world, long count)
{
    std::mt19937_64 random(12345);
    std::uniform_int_distribution<std::size_t> body(0, world.bodies().size() - 1);
    std::uniform_real_distribution<double> offset(-body_size, body_size), angle(0.0, 6.283185307179586);
    std::vector<Query> queries;
    for (long q = 0; q < count; ++q) {
        const meko::Vec2 at = world.center_of_mass(world.bodies()[body(random)].id) +
                              meko::Vec2{offset(random), offset(random)};
        const double a = angle(random);
        queries.push_back({at, at + meko::Vec2{std::cos(a), std::sin(a)} * (2.0 * body_size)});
    }
    return queries;
}

std::size_t run(const meko::World& world, const std::string& kind, const Query& q)
{
    std::array<meko::PointHit, 8> points;
    std::array<meko::BodyHit, 8> boxes;
    if (kind == "point" || kind == "build") return world.query_point(q.at, points);
    if (kind == "box") {
        const meko::Vec2 half{0.25 * body_size, 0.25 * body_size};
        return world.query_box({q.at - half, q.at + half}, boxes);
    }
    if (kind == "ray") return world.ray_cast(q.at, q.to).has_value() ? 1 : 0;
    return world.closest_particle(q.at, 0.5 * body_size).has_value() ? 1 : 0;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 4) {
        std::fprintf(stderr, "usage: meko_query_cost BODIES point|box|ray|closest|build QUERIES\n");
        return 2;
    }
    const int bodies = std::atoi(argv[1]);
    const std::string kind = argv[2];
    const long count = std::atol(argv[3]);
    meko::World world = settled_world(bodies);
    const std::vector<Query> queries = random_queries(world, count);
    std::size_t found = run(world, kind, queries[0]); // builds the index
    std::chrono::steady_clock::duration wall{};
    for (long q = 0; q < count; ++q) {
        if (kind == "build") world.step();
        const auto start = std::chrono::steady_clock::now();
        start_counting();
        found += run(world, kind, queries[static_cast<std::size_t>(q)]);
        stop_counting();
        wall += std::chrono::steady_clock::now() - start;
    }
    std::printf("%d bodies, %zu particles, %ld %s queries, %zu found, wall_ns_per_query %.1f\n", bodies,
                world.particle_count(), count, kind.c_str(), found,
                1e9 * std::chrono::duration<double>(wall).count() / static_cast<double>(count));
    return 0;
}
