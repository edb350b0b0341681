#include <gtest/gtest.h>

#include <numbers>

#include "tunneling_oracle.hpp"

#include "meko/internal/collision.hpp"

namespace meko {
namespace {

// 10^5 random trajectories (grazing hits, corner hits, starts on segments, speeds up to 10^4
// obstacle lengths per step): no move may cross or touch an obstacle, judged exactly by CGAL.
TEST(Tunneling, HundredThousandRandomTrajectoriesNeverCrossAnObstacle)
{
    const test::TunnelingReport report = test::run_random_trajectories(20261213, 25000, 4, 64);
    EXPECT_EQ(report.moves, 100000);
    EXPECT_GT(report.bounces, 10000);          // the trajectories do hit things
    EXPECT_GT(report.starts_on_segment, 5000); // and often start exactly on a segment
    EXPECT_GT(report.starts_on_corner, 1000);  // or at a segment's end point
    EXPECT_EQ(report.violations, 0) << report.first;
}

// Every move starts exactly on a segment, half of them at an end point (many shared by two
// segments): none ends on the far side from its reference point, on the segment, or across it.
TEST(Tunneling, MovesStartingOnASegmentStayOnTheReferenceSide)
{
    const test::TunnelingReport report = test::run_on_segment_starts(99, 40000, 64);
    EXPECT_EQ(report.starts_on_segment, 40000);
    EXPECT_GT(report.starts_on_corner, 15000);
    EXPECT_GT(report.bounces, 10000);
    EXPECT_EQ(report.violations, 0) << report.first;
}

TEST(Tunneling, OracleCatchesParticlesThatIgnoreObstacles)
{
    const test::TunnelingReport report = test::run_random_trajectories(7, 2000, 4, 16, false);
    EXPECT_GT(report.violations, 1000);
    // Particles leaving a segment they start on to its far side are caught too; the oracle without
    // the side rule let them all through.
    const test::TunnelingReport starts = test::run_on_segment_starts(7, 4000, 16, false);
    EXPECT_GT(starts.violations, starts.old_rule_violations + 500);
}

// The bug this oracle missed: a body resting exactly on the floor moves up in its first step, and
// the old rule took its bottom particles to come from below the floor (the side they do not move
// to), so the bounce sent them through. The resolver with the reference point below the floor
// makes exactly that decision; judged against the body's real centre the oracle flags every such
// move, while the exemption for moves starting on a segment alone (the old oracle) flagged none.
TEST(Tunneling, OracleFlagsTheOldRuleForBodiesStartingOnTheFloor)
{
    Obstacles floor;
    const Vec2 line[] = {{-10.0, 0.0}, {0.0, 0.0}, {10.0, 0.0}};
    floor.add_polyline(line);
    const Vec2 centre{0.5, 0.5};
    ContactModel model;
    model.restitution = 0.5;
    int moves = 0, flagged = 0, old_flagged = 0;
    for (const Vec2 from : {Vec2{0.5, 0.0}, Vec2{0.0, 0.0}, Vec2{-3.25, 0.0}}) {
        for (int k = 0; k < 16; ++k) {
            const double angle = (k + 0.5) * std::numbers::pi / 16.0; // upward, any slant
            const Vec2 v{3.0 * std::cos(angle), 3.0 * std::sin(angle)};
            const Vec2 to = from + v / 60.0;
            const Vec2 old_rule_side{from.x, -0.5}; // "comes from the side it does not move to"
            const ParticleMove old_move = resolve_particle_move(floor, model, from, to, v, old_rule_side);
            EXPECT_LT(old_move.position.y, 0.0) << k; // through the floor
            ++moves;
            bool bad = false, old_bad = false;
            for (const Segment& s : floor.segments()) {
                bad = bad || test::path_violates(from, old_move.position, s, centre);
                old_bad = old_bad || test::path_violates_ignoring_side(from, old_move.position, s);
            }
            flagged += bad;
            old_flagged += old_bad;
            // The rule as it is now keeps the particle above.
            const ParticleMove move = resolve_particle_move(floor, model, from, to, v, centre);
            EXPECT_GT(move.position.y, 0.0) << k;
            EXPECT_EQ(move.position, to) << k; // leaving upward is free
        }
    }
    EXPECT_EQ(flagged, moves);
    EXPECT_EQ(old_flagged, 0);
}

// Moving segments (translating, rotating up to 0.1 rad per step, both, still), the exact oracle
// extended to them: 2 * 10^4 chained moves and 10^4 starts exactly on a moving segment (the slow
// suite runs 10^6 of each).
TEST(Tunneling, RandomTrajectoriesNeverCrossAMovingSegment)
{
    const test::TunnelingReport report = test::run_moving_trajectories(20261225, 5000, 4, 64);
    EXPECT_EQ(report.moves, 20000);
    EXPECT_GT(report.bounces, 2000);
    EXPECT_GT(report.starts_on_segment, 1000);
    EXPECT_EQ(report.uncertified, 0);
    EXPECT_EQ(report.violations, 0) << report.first;
    const test::TunnelingReport starts = test::run_moving_on_segment_starts(31, 10000, 64);
    EXPECT_EQ(starts.uncertified, 0);
    EXPECT_EQ(starts.starts_on_segment, 10000);
    EXPECT_GT(starts.bounces, 1000);
    EXPECT_EQ(starts.violations, 0) << starts.first;
}

// Turns up to 0.6 rad per step (36 rad/s at 60 Hz): every move the resolver proves clear is clear.
// What it cannot prove (a start exactly where two segments cross, under a fast turn) is all the
// oracle rejects, and it is rare (docs/runtime.md, "Kinematic obstacles").
TEST(Tunneling, FastTurnsLeaveOnlyRareUncertifiedMoves)
{
    const test::TunnelingReport report = test::run_moving_trajectories(5, 2500, 4, 64, true, 0.6);
    EXPECT_EQ(report.violations, report.uncertified) << report.first;
    EXPECT_LT(report.uncertified, 10);
    const test::TunnelingReport starts = test::run_moving_on_segment_starts(6, 5000, 64, true, 0.6);
    EXPECT_EQ(starts.violations, starts.uncertified) << starts.first;
    EXPECT_LT(starts.uncertified, 30);
}

TEST(Tunneling, MovingOracleCatchesParticlesThatIgnoreObstacles)
{
    const test::TunnelingReport report = test::run_moving_trajectories(8, 2000, 4, 16, false);
    EXPECT_GT(report.violations, 1000);
    const test::TunnelingReport starts = test::run_moving_on_segment_starts(8, 4000, 16, false);
    EXPECT_GT(starts.violations, 1000);
}

} // namespace
} // namespace meko
