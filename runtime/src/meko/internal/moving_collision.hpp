#pragma once

// Particles against moving (kinematic) obstacle segments: the certified continuous test of a
// point against a segment whose end points move linearly over a step, and the response in the
// segment's moving frame (docs/runtime.md, "Kinematic obstacles"). Internal: not installed; tests
// reach it through meko::runtime_internal.

#include <cstdint>
#include <vector>

#include "meko/internal/collision.hpp"

namespace meko {

// One obstacle segment over a step: each end point moves linearly from its place in `from` to its
// place in `to` (a(t) = from.a + t (to.a - from.a), t in [0, 1]).
struct MovingSegment {
    Segment from;
    Segment to;
};

// A kinematic polyline's rigid motion over the step: the point p of its start placement goes to
// to_origin + R(turn) (p - from_origin). Maps every end point at the start to the same end point at
// the end (up to rounding), so a point carried by it keeps its place relative to every segment.
struct RigidStep {
    Vec2 from_origin;
    Vec2 to_origin;
    double cos_turn = 1.0;
    double sin_turn = 0.0;

    Vec2 apply(Vec2 p) const
    {
        const Vec2 d = p - from_origin;
        return to_origin + Vec2{cos_turn * d.x - sin_turn * d.y, sin_turn * d.x + cos_turn * d.y};
    }
};

// The moving segments of one step, with their swept boxes and their polylines' motions.
struct MovingObstacles {
    std::vector<MovingSegment> segments;
    std::vector<double> boxes;            // per segment, 4: the box of its placements at both ends
    std::vector<std::uint32_t> polylines; // per segment: its polyline's entry in `motions`
    std::vector<RigidStep> motions;       // per polyline
    double duration = 1.0;                // the step (s): segment velocities are moves / duration

    bool empty() const { return segments.empty(); }
    void clear();
    // Appends a segment of the last polyline added to `motions`.
    void add(const MovingSegment& segment);
};

// What the continuous test says of one segment.
struct MovingTouch {
    bool touches = false; // false: proven never to touch (see moving_segment_touch)
    double t = 0.0;       // when touches: an estimate of the first touch, in [0, 1]
    int side = 0;         // the side of the segment's line the particle starts on (+1 left, -1 right)
};

// The continuous test of the particle moving straight from `from` (t = 0) to `to` (t = 1) against
// segment s moving as MovingSegment says. Contact at t means the particle lies on the closed
// segment then: orient(a(t), b(t), p(t)), a quadratic in t, is zero and p(t) lies between a(t) and
// b(t). touches = false is a proof that there is no contact for t in [0, 1]; a particle that
// starts exactly on the segment (exact test) may leave it: then touches = false proves no contact
// for t in (0, 1] and that it leaves to the side of `reference` (either side when `reference` is on
// the line). A particle exactly at an end point that moves exactly with it (from and to the end
// point's two places) stays where it started relative to the segment: no touch, as a particle
// staying put on a static segment. Certified, not exact: the Bernstein coefficients of both quadratics are
// evaluated in floating point with a rigorous error bound and subdivided; the signs at t = 0 and t = 1 are
// exact (predicates::orientation). An undecided case counts as a touch, so a clear answer is always
// true and a touch may be reported for a particle that passes within rounding of the segment.
MovingTouch moving_segment_touch(const MovingSegment& s, Vec2 from, Vec2 to, Vec2 reference);

// True when the straight move `from` -> `to` over the step is proven clear of every moving segment
// (moving_segment_touch false for each).
bool moving_path_is_clear(const MovingObstacles& moving, Vec2 from, Vec2 to, Vec2 reference);

// A particle's move after contact with moving segments.
struct MovingMove {
    Vec2 position;
    Vec2 velocity;
    int bounces = 0;       // responses to a segment (0 = untouched)
    bool carried = false;  // it fell back to moving with the obstacle it met
    bool certified = true; // position passed moving_path_is_clear (false: even the fallback did not)
};

// Resolves the move `from` -> `to` (velocity: the particle's at the end of the step) against the
// moving segments, in the frame of the segment met first: the velocity relative to the segment's
// point there gets restitution and Coulomb friction (ContactModel), the rest of the move relative
// to the segment likewise, and the particle ends model.offset off the segment where the contact
// point is at the end of the step. Repeated up to max_bounces while the straight move from `from`
// still touches a segment. Otherwise the particle is carried by the first polyline's rigid motion
// from where it started (pushed off by growing offsets until the move is proven clear). A particle
// left within resting_distance of a segment with a relative velocity into it gets the resting
// response. Guarantee: certified, and then moving_path_is_clear(moving, from, position, reference).
MovingMove resolve_moving_contact(const MovingObstacles& moving, const ContactModel& model, Vec2 from,
                                  Vec2 to, Vec2 velocity, Vec2 reference);

} // namespace meko
