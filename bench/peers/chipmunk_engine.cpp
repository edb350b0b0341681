#include "peer_engines.hpp"

#if MEKO_BENCH_HAVE_CHIPMUNK
#include <chipmunk/chipmunk.h>

#include <chrono>
#include <cmath>
#include <vector>
#endif

namespace meko::bench {

#if MEKO_BENCH_HAVE_CHIPMUNK

namespace {

constexpr cpBitmask terrain_category = 1;
constexpr cpBitmask particle_category = 2;

// Owns a space and everything added to it (cpSpaceFree frees none of its children).
class ChipmunkScene {
public:
    ChipmunkScene() : mSpace(cpSpaceNew()) {}
    ChipmunkScene(const ChipmunkScene&) = delete;
    ChipmunkScene& operator=(const ChipmunkScene&) = delete;
    ~ChipmunkScene()
    {
        for (cpConstraint* c : mConstraints) {
            cpSpaceRemoveConstraint(mSpace, c);
            cpConstraintFree(c);
        }
        for (cpShape* s : mShapes) {
            cpSpaceRemoveShape(mSpace, s);
            cpShapeFree(s);
        }
        for (cpBody* b : mBodies) {
            cpSpaceRemoveBody(mSpace, b);
            cpBodyFree(b);
        }
        cpSpaceFree(mSpace);
    }

    cpSpace* space() const { return mSpace; }
    const std::vector<cpBody*>& bodies() const { return mBodies; }

    cpBody* add(cpBody* body)
    {
        mBodies.push_back(cpSpaceAddBody(mSpace, body));
        return body;
    }
    cpShape* add(cpShape* shape)
    {
        mShapes.push_back(cpSpaceAddShape(mSpace, shape));
        return shape;
    }
    void add(cpConstraint* constraint) { mConstraints.push_back(cpSpaceAddConstraint(mSpace, constraint)); }

private:
    cpSpace* mSpace;
    std::vector<cpBody*> mBodies;
    std::vector<cpShape*> mShapes;
    std::vector<cpConstraint*> mConstraints;
};

void add_terrain(ChipmunkScene& scene, const DropProblem& problem)
{
    cpBody* ground = cpSpaceGetStaticBody(scene.space());
    for (const auto& line : problem.obstacles) {
        for (std::size_t k = 0; k + 1 < line.size(); ++k) {
            cpShape* segment = scene.add(
                cpSegmentShapeNew(ground, cpv(line[k].x, line[k].y), cpv(line[k + 1].x, line[k + 1].y), 0.0));
            cpShapeSetFriction(segment, problem.friction);
            cpShapeSetElasticity(segment, problem.restitution);
            cpShapeSetFilter(segment, cpShapeFilterNew(CP_NO_GROUP, terrain_category, particle_category));
        }
    }
}

// `group`: the body's own collision group (its circles never touch each other), from 1.
void add_body(ChipmunkScene& scene, const DropProblem& problem, Vec2 origin, cpGroup group)
{
    const Asset& asset = problem.body;
    std::vector<cpBody*> particles;
    for (std::size_t i = 0; i < asset.positions.size(); ++i) {
        // Infinite moment: a particle is a point mass and never rotates, as in meko.
        cpBody* body = scene.add(cpBodyNew(asset.masses[i], INFINITY));
        const Vec2 p = origin + asset.positions[i];
        cpBodySetPosition(body, cpv(p.x, p.y));
        cpShape* circle = scene.add(cpCircleShapeNew(body, problem.particle_radius, cpvzero));
        cpShapeSetFriction(circle, problem.friction);
        cpShapeSetElasticity(circle, problem.restitution);
        // Circles of one body share a group (Chipmunk never collides shapes of the same group);
        // with body contact they also collide with the circles of every other body.
        const cpBitmask touches =
            problem.body_contact ? terrain_category | particle_category : terrain_category;
        cpShapeSetFilter(circle, cpShapeFilterNew(group, particle_category, touches));
        particles.push_back(body);
    }
    for (const AssetSpring& s : asset.springs) {
        scene.add(cpDampedSpringNew(particles[s.i], particles[s.j], cpvzero, cpvzero, s.rest_length,
                                    s.stiffness, s.damping));
    }
}

// Touching arbiters of the particles after the last step: between two particles (each seen from both
// of its bodies, so counted twice) and against the static terrain.
void count_contacts(const ChipmunkScene& scene, DropRun& run)
{
    std::size_t counts[2] = {0, 0}; // twice the particle pairs, terrain contacts
    for (cpBody* body : scene.bodies()) {
        cpBodyEachArbiter(
            body,
            [](cpBody*, cpArbiter* arbiter, void* data) {
                if (cpArbiterGetCount(arbiter) == 0) return;
                CP_ARBITER_GET_BODIES(arbiter, a, b);
                const bool terrain =
                    cpBodyGetType(a) == CP_BODY_TYPE_STATIC || cpBodyGetType(b) == CP_BODY_TYPE_STATIC;
                ++static_cast<std::size_t*>(data)[terrain ? 1 : 0];
            },
            counts);
    }
    run.body_contacts = counts[0] / 2;
    run.obstacle_contacts = counts[1];
}

DropRun run_chipmunk(const DropProblem& problem)
{
    ChipmunkScene scene;
    cpSpaceSetGravity(scene.space(), cpv(problem.gravity.x, problem.gravity.y));
    add_terrain(scene, problem);
    cpGroup group = 0;
    for (const Vec2 origin : problem.body_origins) add_body(scene, problem, origin, ++group);

    const auto start = std::chrono::steady_clock::now();
    for (int step = 0; step < problem.steps; ++step) cpSpaceStep(scene.space(), problem.step_dt);
    const auto stop = std::chrono::steady_clock::now();

    DropRun run;
    run.wall_seconds = std::chrono::duration<double>(stop - start).count();
    for (cpBody* body : scene.bodies()) {
        const cpVect p = cpBodyGetPosition(body);
        run.positions.push_back({p.x, p.y});
    }
    count_contacts(scene, run);
    return run;
}

} // namespace

std::optional<PeerEngine> chipmunk_engine()
{
    return PeerEngine{"chipmunk2d", cpVersionString, &run_chipmunk};
}

#else

std::optional<PeerEngine> chipmunk_engine()
{
    return std::nullopt;
}

#endif

} // namespace meko::bench
