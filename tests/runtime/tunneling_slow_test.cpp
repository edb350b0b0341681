#include <gtest/gtest.h>

#include "tunneling_oracle.hpp"

namespace meko {
namespace {

// The default suite's check at scale: 2.4 * 10^6 moves over many obstacle sets and seeds.
TEST(TunnelingSlow, MillionsOfRandomMovesNeverCrossAnObstacle)
{
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const test::TunnelingReport report = test::run_random_trajectories(seed, 100000, 8, 512);
        EXPECT_EQ(report.violations, 0) << "seed " << seed << ": " << report.first;
    }
}

// 10^6 moves that all start exactly on a segment (half of them at end points) with their own
// reference points: none ends on the far side, on the segment or across it.
TEST(TunnelingSlow, MillionMovesStartingOnASegmentKeepTheReferenceSide)
{
    for (std::uint64_t seed : {4u, 5u}) {
        const test::TunnelingReport report = test::run_on_segment_starts(seed, 500000, 512);
        EXPECT_EQ(report.violations, 0) << "seed " << seed << ": " << report.first;
    }
}

// 10^6 chained moves against translating and rotating segments (turns up to 0.1 rad per step), and
// 10^6 moves starting exactly on a moving segment, judged by the exact oracle.
TEST(TunnelingSlow, MillionRandomMovesNeverCrossAMovingSegment)
{
    for (std::uint64_t seed : {11u, 12u}) {
        const test::TunnelingReport report = test::run_moving_trajectories(seed, 125000, 4, 512);
        EXPECT_EQ(report.uncertified, 0) << "seed " << seed;
        EXPECT_EQ(report.violations, 0) << "seed " << seed << ": " << report.first;
    }
    for (std::uint64_t seed : {13u, 14u}) {
        const test::TunnelingReport report = test::run_moving_on_segment_starts(seed, 500000, 512);
        EXPECT_EQ(report.uncertified, 0) << "seed " << seed;
        EXPECT_EQ(report.violations, 0) << "seed " << seed << ": " << report.first;
    }
}

} // namespace
} // namespace meko
