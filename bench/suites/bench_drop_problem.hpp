#pragma once

#include <cstddef>
#include <vector>

#include "meko/asset.hpp"
#include "meko/vec2.hpp"

namespace meko::bench {

// N copies of one soft body dropped onto a bumpy segment terrain between two walls: the scene that
// meko and the peer engines simulate in the peer benchmark. Bodies collide with the terrain and,
// with `body_contact`, with each other (never a body with itself): meko's body contact, and in the
// peers a collision filter that lets the circles of different bodies touch.
struct DropProblem {
    Asset body;                               // shared mesh, rest positions about the centre of mass (m)
    std::vector<Vec2> body_origins;           // starting centre of mass of each copy (m)
    std::vector<Vec2> terrain;                // ground polyline, x strictly increasing (m)
    std::vector<std::vector<Vec2>> obstacles; // every static polyline: the terrain and the two walls
    Vec2 gravity{0.0, -9.81};                 // m/s^2
    double step_dt = 1.0 / 240.0;             // seconds per engine step
    int steps = 240;                          // engine steps to run
    double friction = 0.5;                    // contact friction coefficient
    double restitution = 0.0;                 // contact restitution
    double particle_radius = 0.05;            // peers only: radius of the circle per particle (m)
    bool body_contact = true;                 // bodies collide with each other, not with themselves
};

// Final state of one engine run, in body order then particle order.
struct DropRun {
    std::vector<Vec2> positions; // final particle positions (m)
    double wall_seconds = 0.0;   // wall time of the stepping loop alone (s)
    int substeps = 0;            // sub-steps the engine chose inside each step (0: not its choice)
    // Touching contacts after the last step, as the engine counts them: meko a particle against an
    // edge or a segment (an obstacle corner against a hull edge counts as a body contact), the
    // peers a pair of touching shapes (circle-circle, circle-segment).
    std::size_t body_contacts = 0;     // between two bodies
    std::size_t obstacle_contacts = 0; // with the terrain and the walls
};

// What went wrong in a run, judged the same way for every engine.
struct DropVerdict {
    std::size_t tunneled_particles = 0; // particles that end below the terrain or outside the walls
    bool blew_up = false;               // a non-finite coordinate, or a particle farther than 1 km away
};

// Scales `asset` so that its bounding box is `size` m wide at most (positions and rest lengths),
// keeping masses and coefficients.
Asset scaled_to_size(const Asset& asset, double size);

// Builds the drop scene for `bodies` copies of `body` (already at scale), simulated for
// `seconds` at `step_dt`.
DropProblem make_drop_problem(const Asset& body, int bodies, double seconds, double step_dt);

// Terrain height (m) at x, by linear interpolation of the terrain polyline.
double terrain_height(const std::vector<Vec2>& terrain, double x);

// Judges a run: tunneling (a particle centre below the terrain) and blow-ups.
DropVerdict judge_drop_run(const DropProblem& problem, const DropRun& run);

// A conservative stable explicit step for an asset: 2 / sqrt(Gershgorin bound on M^-1 K) (s).
double conservative_stable_dt(const Asset& asset);

} // namespace meko::bench
