#pragma once

// Exact predicates and the paper's particle-against-segment response (section 2, docs/paper.md),
// behind World's obstacle contact. Internal: not installed; tests and benchmarks reach it through
// meko::runtime_internal.

#include "meko/obstacle.hpp"
#include "meko/vec2.hpp"
#include "meko/world.hpp"

namespace meko {

// Exact sign of the orientation of c relative to the directed line a->b for double inputs:
// +1 counter-clockwise (left), -1 clockwise (right), 0 exactly collinear.
int orientation(Vec2 a, Vec2 b, Vec2 c);

// Exact test whether the closed segments [p, q] and [a, b] share a point.
bool segments_touch(Vec2 p, Vec2 q, Vec2 a, Vec2 b);

// Exact test whether p lies on the closed segment [a, b].
bool point_on_segment(Vec2 p, Vec2 a, Vec2 b);

// True when a particle exactly on segment s (p on the closed segment) moving straight to `to` enters
// s, judged from the side of `reference` (the body's centre, see resolve_particle_move): it is
// taken to be infinitesimally displaced from p toward `reference`. Leaving to the reference's side
// is free; moving along s's line onto or over s, or to the other side across s, enters it; moving
// off past an end point is free. When `reference` lies on s's line, the move is free unless it goes
// along the line over s. `to == p` never enters. Exact for double inputs.
bool enters_segment(const Segment& s, Vec2 p, Vec2 to, Vec2 reference);

// True when moving straight from `from` to `to` touches no segment, except at `from` itself when
// `from` lies on a segment and the move does not enter it (enters_segment with `reference`).
// Exact for double inputs.
bool path_is_clear(const Obstacles& obstacles, Vec2 from, Vec2 to, Vec2 reference);

// A particle's move after contact resolution.
struct ParticleMove {
    Vec2 position;   // where the particle ends the step
    Vec2 velocity;   // its velocity after bounces
    int bounces = 0; // segments it was reflected off (0 = free flight)
};

// Resolves the displacement `from` -> `to` of a particle with velocity `velocity` (its velocity at
// the end of the step, before contact) against the obstacles: reflects the end point and the
// velocity off the first segment hit, repeats for corners up to max_bounces, and finally keeps the
// particle at `from` if the straight path from `from` to the result would touch a segment.
// A particle left within resting_distance of a segment with a velocity into it then gets the same
// velocity response, so integrators that update velocity after position rest without alternating.
// `reference` decides the side of a particle that starts exactly on a segment (a body spawned on
// the floor): it stays on the reference's side (World passes the body's centre of mass at the
// start of the step); a move into such a segment is a hit at the start, with the normal toward
// that side. Only segments whose boxes are near the path are looked at (Obstacles::visit_near).
// Guarantee: path_is_clear(obstacles, from, result.position, reference) or result.position == from.
ParticleMove resolve_particle_move(const Obstacles& obstacles, const ContactModel& model, Vec2 from, Vec2 to,
                                   Vec2 velocity, Vec2 reference);

} // namespace meko
