#include <gtest/gtest.h>

#include <cmath>

#include "tunneling_oracle.hpp"

#include "meko/internal/moving_collision.hpp"

// The continuous test of a particle against a moving segment (runtime/src/contact/collision_moving.cpp),
// each case also judged by the exact oracle (tunneling_oracle.hpp).

namespace meko {
namespace {

MovingSegment translated(Segment s, Vec2 d)
{
    return {s, {s.a + d, s.b + d}};
}

// Rotated by `turn` about `pivot`, the end points moving on chords.
MovingSegment rotated(Segment s, Vec2 pivot, double turn)
{
    RigidStep step{pivot, pivot, std::cos(turn), std::sin(turn)};
    return {s, {step.apply(s.a), step.apply(s.b)}};
}

// The test's answer, checked against the exact oracle: a clear answer must be true.
bool touches(const MovingSegment& s, Vec2 from, Vec2 to, Vec2 reference = {0.0, 10.0})
{
    const bool touch = moving_segment_touch(s, from, to, reference).touches;
    if (!touch) {
        EXPECT_FALSE(test::moving_path_violates(from, to, s, reference));
    }
    return touch;
}

const Segment unit{{-1.0, 0.0}, {1.0, 0.0}};

TEST(MovingCollision, TranslatingSegmentSweepsOverAStillParticle)
{
    const MovingSegment up = translated(unit, {0.0, 0.1});
    EXPECT_TRUE(touches(up, {0.0, 0.05}, {0.0, 0.05}));
    EXPECT_TRUE(test::moving_path_violates({0.0, 0.05}, {0.0, 0.05}, up, {0.0, 10.0}));
    const MovingTouch t = moving_segment_touch(up, {0.0, 0.05}, {0.0, 0.05}, {0.0, 10.0});
    EXPECT_NEAR(t.t, 0.5, 1e-9);
    EXPECT_EQ(t.side, 1);
    EXPECT_FALSE(touches(up, {0.0, 0.2}, {0.0, 0.2}));   // above where it stops
    EXPECT_FALSE(touches(up, {2.0, 0.05}, {2.0, 0.05})); // beside it
    EXPECT_FALSE(touches(up, {0.0, 0.05}, {0.0, 0.3}));  // running away faster
    EXPECT_FALSE(touches(up, {0.0, 0.05}, {0.0, 0.12})); // ending just above it
    EXPECT_TRUE(touches(up, {0.0, 0.05}, {0.0, 0.08}));  // too slowly
}

TEST(MovingCollision, RotatingSegment)
{
    const Segment s{{0.0, 0.0}, {1.0, 0.0}};
    const MovingSegment turn = rotated(s, {0.0, 0.0}, 0.5);
    EXPECT_TRUE(touches(turn, {0.5, 0.1}, {0.5, 0.1}));  // at 0.197 rad: swept
    EXPECT_FALSE(touches(turn, {0.5, 0.3}, {0.5, 0.3})); // at 0.540 rad: beyond the turn
    EXPECT_FALSE(touches(turn, {1.2, 0.1}, {1.2, 0.1})); // beyond its end
    // Turning about its middle: both halves sweep.
    const MovingSegment spin = rotated(unit, {0.0, 0.0}, 0.3);
    EXPECT_TRUE(touches(spin, {-0.5, -0.05}, {-0.5, -0.05}));
    EXPECT_TRUE(touches(spin, {0.5, 0.05}, {0.5, 0.05}));
    EXPECT_FALSE(touches(spin, {-0.5, 0.05}, {-0.5, 0.05}));
}

TEST(MovingCollision, StartOnTheSegment)
{
    const MovingSegment up = translated(unit, {0.0, 0.1});
    // The reference above: left behind by the rising segment, the particle would end below it.
    EXPECT_TRUE(touches(up, {0.5, 0.0}, {0.5, 0.0}, {0.0, 1.0}));
    EXPECT_FALSE(touches(up, {0.5, 0.0}, {0.5, 0.2}, {0.0, 1.0})); // rising faster: leaves upward
    EXPECT_TRUE(touches(up, {0.5, 0.0}, {0.5, 0.1}, {0.0, 1.0}));  // riding exactly: undecided
    // The reference below: the segment leaving upward leaves the particle on its side.
    EXPECT_FALSE(touches(up, {0.5, 0.0}, {0.5, 0.0}, {0.0, -1.0}));
    EXPECT_TRUE(test::moving_path_violates({0.5, 0.0}, {0.5, 0.0}, up, {0.0, 1.0}));
    EXPECT_FALSE(test::moving_path_violates({0.5, 0.0}, {0.5, 0.0}, up, {0.0, -1.0}));
    // At an end point, leaving past the end.
    EXPECT_FALSE(touches(up, {1.0, 0.0}, {1.5, 0.2}, {0.0, 1.0}));
}

TEST(MovingCollision, GrazingAnEnd)
{
    const MovingSegment up = translated({{0.0, 0.0}, {1.0, 0.0}}, {0.0, 0.2});
    EXPECT_FALSE(touches(up, {1.0 + 1e-9, 0.1}, {1.0 + 1e-9, 0.1}));
    EXPECT_TRUE(touches(up, {1.0 - 1e-9, 0.1}, {1.0 - 1e-9, 0.1}));
    EXPECT_TRUE(touches(up, {1.0, 0.1}, {1.0, 0.1})); // exactly through the end point
    // The end sweeping past a particle moving across its path.
    EXPECT_FALSE(touches(up, {1.5, 0.1}, {1.0 + 1e-9, 0.1}));
}

TEST(MovingCollision, ParallelMotion)
{
    const MovingSegment right = translated(unit, {0.5, 0.0});
    EXPECT_FALSE(touches(right, {0.0, 1e-7}, {0.5, 1e-7})); // riding along just above
    EXPECT_FALSE(touches(right, {0.0, 1e-7}, {0.6, 1e-7})); // sliding along it
    EXPECT_FALSE(touches(right, {2.0, 0.0}, {2.0, 0.0}));   // on its line ahead, not reached
    EXPECT_TRUE(touches(right, {2.0, 0.0}, {1.2, 0.0}));    // on its line, meeting its end
    EXPECT_FALSE(touches(right, {-3.0, 0.0}, {-2.0, 0.0})); // on its line behind
    EXPECT_TRUE(touches(right, {0.0, -1e-7}, {0.5, 1e-7})); // across it while it slides
}

// A particle resting on a platform moving right at 1 m/s rides it: no tunnelling, and friction
// gives it the platform's velocity.
TEST(MovingCollision, RestingParticleRidesAPlatform)
{
    const double dt = 1.0 / 60.0;
    MovingObstacles moving;
    moving.duration = dt;
    moving.motions.push_back({{0.0, 0.0}, {dt, 0.0}, 1.0, 0.0});
    moving.add(translated(unit, {dt, 0.0}));
    ContactModel model;
    model.friction = 0.5;
    const Vec2 from{0.0, 1e-7};
    const Vec2 v{1.0, -9.81 * dt}; // already at the platform's speed, falling onto it
    const MovingMove move = resolve_moving_contact(moving, model, from, from + v * dt, v, {0.0, 1.0});
    EXPECT_TRUE(move.certified);
    EXPECT_FALSE(move.carried);
    EXPECT_GT(move.bounces, 0);
    EXPECT_GT(move.position.y, 0.0);
    EXPECT_LT(move.position.y, 1e-6);
    EXPECT_NEAR(move.position.x, dt, 1e-9);
    EXPECT_NEAR(move.velocity.x, 1.0, 1e-9);
    EXPECT_NEAR(move.velocity.y, 0.0, 1e-9);
    EXPECT_TRUE(moving_path_is_clear(moving, from, move.position, {0.0, 1.0}));

    // At rest on it, friction 0.5: the platform drags it by friction times the normal impulse.
    const Vec2 still{0.0, -9.81 * dt};
    const MovingMove dragged =
        resolve_moving_contact(moving, model, from, from + still * dt, still, {0.0, 1.0});
    EXPECT_NEAR(dragged.velocity.x, 0.5 * 9.81 * dt, 1e-9);
    EXPECT_GT(dragged.position.y, 0.0);
}

TEST(MovingCollision, RisingPlatformLiftsAStillParticle)
{
    const double dt = 1.0 / 60.0;
    MovingObstacles moving;
    moving.duration = dt;
    moving.motions.push_back({{0.0, 0.0}, {0.0, 0.5}, 1.0, 0.0});
    moving.add(translated(unit, {0.0, 0.5}));
    const MovingMove move =
        resolve_moving_contact(moving, ContactModel{}, {0.2, 0.25}, {0.2, 0.25}, {}, {0.0, 1.0});
    EXPECT_TRUE(move.certified);
    EXPECT_GT(move.position.y, 0.5);
    EXPECT_NEAR(move.velocity.y, 0.5 / dt, 1e-6);
    EXPECT_FALSE(test::moving_path_violates({0.2, 0.25}, move.position, moving.segments[0], {0.0, 1.0}));
}

// A spinning bar sweeping through a particle.
TEST(MovingCollision, SpinningBarPushesAParticle)
{
    const double dt = 1.0 / 60.0;
    MovingObstacles moving;
    moving.duration = dt;
    const double turn = 0.4;
    moving.motions.push_back({{0.0, 0.0}, {0.0, 0.0}, std::cos(turn), std::sin(turn)});
    moving.add(rotated(unit, {0.0, 0.0}, turn));
    const Vec2 from{0.8, 0.1};
    const MovingMove move = resolve_moving_contact(moving, ContactModel{}, from, from, {}, {0.0, 1.0});
    EXPECT_TRUE(move.certified);
    EXPECT_FALSE(test::moving_path_violates(from, move.position, moving.segments[0], {0.0, 1.0}));
    EXPECT_GT(
        cross(moving.segments[0].to.b - moving.segments[0].to.a, move.position - moving.segments[0].to.a),
        0.0); // ahead of the bar
}

} // namespace
} // namespace meko
