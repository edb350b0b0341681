// meko-bench-box2d-v3: the peers benchmark's drop problem on Box2D v3, in an executable of its own
// (Box2D v3's headers and CMake target clash with Debian's Box2D 2.4, which meko-bench-peers links).
//
//   meko-bench-box2d-v3 PROBLEM_FILE RUN_FILE   simulates the problem, writes the run
//   meko-bench-box2d-v3 --version               prints the Box2D version, e.g. "3.2.0"
//
// `meko bench --only peers` writes the problem file, runs this and reads the run file back; both
// formats are described in bench/suites/bench_peers_child.hpp. Errors are one line on stderr, exit 1.
//
// The scene: one dynamic circle body per particle (fixed rotation, the problem's particle radius,
// density giving the particle's mass), a distance joint per spring as a spring (no length limits),
// static two-sided segments for the terrain and the walls. Circles of different bodies collide; one
// body's never do (a negative group index per body). b2World_Step(world, step_dt, 4): Box2D v3's
// default 4 sub-steps. One thread: no task system is set up (workerCount 1). Sleeping is Box2D v3's
// default (on). Only the stepping loop is timed.

#include <box2d/box2d.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <iostream>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "bench_drop_problem.hpp"
#include "bench_peers_child.hpp"
#include "meko/error.hpp"

namespace meko::bench {

namespace {

constexpr uint64_t obstacle_category = 1;
constexpr uint64_t particle_category = 2;

b2Vec2 to_b2(Vec2 p)
{
    return {static_cast<float>(p.x), static_cast<float>(p.y)};
}

// A distance joint's spring as Box2D v3 takes it: frequency and damping ratio of the joint's
// effective mass.
struct SpringTuning {
    float hertz = 0.0f;
    float damping_ratio = 0.0f;
};

// Box2D 2.4 (the "box2d" peer) is given k and c themselves; its b2LinearStiffness relates them to a
// frequency and a damping ratio through the reduced mass m = mA mB / (mA + mB): k = m w^2,
// c = 2 m zeta w. This is its inverse, so both versions see the same k and c. (Box2D v3's soft
// spring uses that same mass, the joint's axial mass, and the same implicit k and c.)
SpringTuning spring_tuning(double stiffness, double damping, double mass_a, double mass_b)
{
    if (stiffness <= 0.0) return {}; // hertz 0: Box2D v3 applies no spring (nor its damping)
    const double mass = mass_a * mass_b / (mass_a + mass_b);
    const double omega = std::sqrt(stiffness / mass);
    return {static_cast<float>(omega / (2.0 * std::numbers::pi)),
            static_cast<float>(damping / (2.0 * mass * omega))};
}

b2WorldId make_world(const DropProblem& problem)
{
    b2WorldDef def = b2DefaultWorldDef();
    def.gravity = to_b2(problem.gravity);
    def.enableSleep = box2d_v3::sleeping;
    def.workerCount = 1; // one thread: no enqueueTask/finishTask, no internal scheduler
    return b2CreateWorld(&def);
}

void add_obstacles(b2WorldId world, const DropProblem& problem)
{
    const b2BodyDef body_def = b2DefaultBodyDef(); // static
    const b2BodyId ground = b2CreateBody(world, &body_def);
    b2ShapeDef shape = b2DefaultShapeDef();
    shape.material.friction = static_cast<float>(problem.friction);
    shape.material.restitution = static_cast<float>(problem.restitution);
    shape.filter.categoryBits = obstacle_category;
    shape.filter.maskBits = particle_category;
    for (const auto& line : problem.obstacles) {
        for (std::size_t k = 0; k + 1 < line.size(); ++k) {
            const b2Segment segment{to_b2(line[k]), to_b2(line[k + 1])};
            b2CreateSegmentShape(ground, &shape, &segment);
        }
    }
}

// One body's particles, appended to `particles`; `group` is the body's negative group index
// (shapes of one negative group never collide).
void add_particles(b2WorldId world, const DropProblem& problem, Vec2 origin, int group,
                   std::vector<b2BodyId>& particles)
{
    const Asset& asset = problem.body;
    const double radius = problem.particle_radius;
    const b2Circle circle{{0.0f, 0.0f}, static_cast<float>(radius)};
    b2ShapeDef shape = b2DefaultShapeDef();
    shape.material.friction = static_cast<float>(problem.friction);
    shape.material.restitution = static_cast<float>(problem.restitution);
    shape.filter.categoryBits = particle_category;
    shape.filter.maskBits = problem.body_contact ? obstacle_category | particle_category : obstacle_category;
    shape.filter.groupIndex = group;
    for (std::size_t i = 0; i < asset.positions.size(); ++i) {
        b2BodyDef def = b2DefaultBodyDef();
        def.type = b2_dynamicBody;
        def.position = to_b2(origin + asset.positions[i]);
        def.motionLocks.angularZ = true; // fixed rotation: a particle is a point mass, as in meko
        const b2BodyId body = b2CreateBody(world, &def);
        shape.density = static_cast<float>(asset.masses[i] / (std::numbers::pi * radius * radius));
        b2CreateCircleShape(body, &shape, &circle);
        particles.push_back(body);
    }
}

// One body's springs between its particles, which start at particles[first].
void add_springs(b2WorldId world, const Asset& asset, const std::vector<b2BodyId>& particles,
                 std::size_t first)
{
    for (const AssetSpring& s : asset.springs) {
        b2DistanceJointDef joint = b2DefaultDistanceJointDef(); // anchors at the body centres
        joint.base.bodyIdA = particles[first + s.i];
        joint.base.bodyIdB = particles[first + s.j];
        joint.length = static_cast<float>(s.rest_length);
        joint.enableSpring = true; // no length limits (enableLimit stays false): a damped spring
        const SpringTuning tuning =
            spring_tuning(s.stiffness, s.damping, asset.masses[s.i], asset.masses[s.j]);
        joint.hertz = tuning.hertz;
        joint.dampingRatio = tuning.damping_ratio;
        b2CreateDistanceJoint(world, &joint);
    }
}

// Touching contacts after the last step: between two particles (each seen from both of its bodies,
// so counted twice) and against the static terrain.
void count_contacts(const std::vector<b2BodyId>& particles, DropRun& run)
{
    std::vector<b2ContactData> contacts;
    std::size_t twice_between = 0;
    for (const b2BodyId body : particles) {
        contacts.resize(static_cast<std::size_t>(b2Body_GetContactCapacity(body)));
        const int count = b2Body_GetContactData(body, contacts.data(), static_cast<int>(contacts.size()));
        for (int k = 0; k < count; ++k) {
            const b2ContactData& c = contacts[static_cast<std::size_t>(k)];
            if (c.manifold.pointCount == 0) continue;
            const bool terrain = b2Body_GetType(b2Shape_GetBody(c.shapeIdA)) == b2_staticBody ||
                                 b2Body_GetType(b2Shape_GetBody(c.shapeIdB)) == b2_staticBody;
            ++(terrain ? run.obstacle_contacts : twice_between);
        }
    }
    run.body_contacts = twice_between / 2;
}

DropRun run_box2d_v3(const DropProblem& problem)
{
    const b2WorldId world = make_world(problem);
    add_obstacles(world, problem);
    std::vector<b2BodyId> particles;
    int group = 0;
    for (const Vec2 origin : problem.body_origins) {
        const std::size_t first = particles.size();
        add_particles(world, problem, origin, --group, particles);
        add_springs(world, problem.body, particles, first);
    }

    const auto dt = static_cast<float>(problem.step_dt);
    const auto start = std::chrono::steady_clock::now();
    for (int step = 0; step < problem.steps; ++step) b2World_Step(world, dt, box2d_v3::substeps);
    const auto stop = std::chrono::steady_clock::now();

    DropRun run;
    run.wall_seconds = std::chrono::duration<double>(stop - start).count();
    for (const b2BodyId body : particles) {
        const b2Pos p = b2Body_GetPosition(body);
        run.positions.push_back({p.x, p.y});
    }
    count_contacts(particles, run);
    b2DestroyWorld(world);
    return run;
}

std::string version()
{
    const b2Version v = b2GetVersion();
    return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.revision);
}

} // namespace

} // namespace meko::bench

int main(int argc, char** argv)
{
    using namespace meko::bench;
    const char* name = box2d_v3::executable;
    try {
        if (argc == 2 && std::string_view(argv[1]) == "--version") {
            std::cout << version() << '\n';
            return 0;
        }
        if (argc != 3) {
            std::cerr << "usage: " << name << " PROBLEM_FILE RUN_FILE | --version\n";
            return 2;
        }
        write_drop_run(argv[2], run_box2d_v3(read_drop_problem(argv[1])));
        return 0;
    } catch (const std::exception& error) {
        std::cerr << name << ": " << error.what() << '\n';
        return 1;
    }
}
