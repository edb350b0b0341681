#include "peer_engines.hpp"

#if MEKO_BENCH_HAVE_BOX2D
#include <box2d/box2d.h>

#include <cfloat>
#include <chrono>
#include <numbers>
#include <string>

#include "meko/error.hpp"
#endif

namespace meko::bench {

#if MEKO_BENCH_HAVE_BOX2D

namespace {

constexpr uint16 terrain_category = 1;
constexpr uint16 particle_category = 2;
// Box2D's recommended solver iterations.
constexpr int velocity_iterations = 8;
constexpr int position_iterations = 3;

b2Vec2 to_b2(Vec2 p)
{
    return {static_cast<float>(p.x), static_cast<float>(p.y)};
}

void add_terrain(b2World& world, const DropProblem& problem)
{
    b2BodyDef ground_def;
    b2Body* ground = world.CreateBody(&ground_def);
    for (const auto& line : problem.obstacles) {
        for (std::size_t k = 0; k + 1 < line.size(); ++k) {
            b2EdgeShape edge;
            edge.SetTwoSided(to_b2(line[k]), to_b2(line[k + 1]));
            b2FixtureDef fixture;
            fixture.shape = &edge;
            fixture.friction = static_cast<float>(problem.friction);
            fixture.restitution = static_cast<float>(problem.restitution);
            fixture.filter.categoryBits = terrain_category;
            fixture.filter.maskBits = particle_category;
            ground->CreateFixture(&fixture);
        }
    }
}

// `group`: the body's negative group index (Box2D never collides fixtures of the same negative
// group), from -1 down.
void add_body(b2World& world, const DropProblem& problem, Vec2 origin, int16 group, std::vector<b2Body*>& all)
{
    const Asset& asset = problem.body;
    const std::size_t first = all.size();
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(problem.particle_radius);
    const double circle_area = std::numbers::pi * problem.particle_radius * problem.particle_radius;
    for (std::size_t i = 0; i < asset.positions.size(); ++i) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position = to_b2(origin + asset.positions[i]);
        def.fixedRotation = true; // a particle is a point mass, as in meko
        b2Body* body = world.CreateBody(&def);
        b2FixtureDef fixture;
        fixture.shape = &circle;
        fixture.density = static_cast<float>(asset.masses[i] / circle_area);
        fixture.friction = static_cast<float>(problem.friction);
        fixture.restitution = static_cast<float>(problem.restitution);
        fixture.filter.categoryBits = particle_category;
        // With body contact the circles of different bodies collide; one body's never do.
        fixture.filter.maskBits =
            problem.body_contact ? terrain_category | particle_category : terrain_category;
        fixture.filter.groupIndex = group;
        body->CreateFixture(&fixture);
        all.push_back(body);
    }
    for (const AssetSpring& s : asset.springs) {
        b2DistanceJointDef joint;
        joint.bodyA = all[first + s.i];
        joint.bodyB = all[first + s.j];
        joint.length = static_cast<float>(s.rest_length);
        joint.minLength = 0.0f; // no length limits: a pure damped spring
        joint.maxLength = FLT_MAX;
        joint.stiffness = static_cast<float>(s.stiffness);
        joint.damping = static_cast<float>(s.damping);
        world.CreateJoint(&joint);
    }
}

// Touching contacts after the last step: between two particles, and against the static terrain.
void count_contacts(b2World& world, DropRun& run)
{
    for (b2Contact* c = world.GetContactList(); c != nullptr; c = c->GetNext()) {
        if (!c->IsTouching()) continue;
        const bool terrain = c->GetFixtureA()->GetBody()->GetType() == b2_staticBody ||
                             c->GetFixtureB()->GetBody()->GetType() == b2_staticBody;
        ++(terrain ? run.obstacle_contacts : run.body_contacts);
    }
}

DropRun run_box2d(const DropProblem& problem)
{
    b2World world(to_b2(problem.gravity));
    // Sleeping off, as Chipmunk2D's default; the records say which engines sleep.
    world.SetAllowSleeping(false);
    add_terrain(world, problem);
    std::vector<b2Body*> particles;
    if (problem.body_origins.size() > 32767) throw Error("box2d", "", "more bodies than Box2D group indices");
    int16 group = 0;
    for (const Vec2 origin : problem.body_origins) add_body(world, problem, origin, --group, particles);

    const auto dt = static_cast<float>(problem.step_dt);
    const auto start = std::chrono::steady_clock::now();
    for (int step = 0; step < problem.steps; ++step) world.Step(dt, velocity_iterations, position_iterations);
    const auto stop = std::chrono::steady_clock::now();

    DropRun run;
    run.wall_seconds = std::chrono::duration<double>(stop - start).count();
    for (const b2Body* body : particles) {
        const b2Vec2 p = body->GetPosition();
        run.positions.push_back({p.x, p.y});
    }
    count_contacts(world, run);
    return run;
}

} // namespace

std::optional<PeerEngine> box2d_engine()
{
    const std::string version = std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) +
                                "." + std::to_string(b2_version.revision);
    return PeerEngine{"box2d", version, &run_box2d};
}

#else

std::optional<PeerEngine> box2d_engine()
{
    return std::nullopt;
}

#endif

} // namespace meko::bench
