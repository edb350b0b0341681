#include <gtest/gtest.h>

#include "tunneling_oracle.hpp"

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
    EXPECT_EQ(report.violations, 0) << report.first;
}

TEST(Tunneling, OracleCatchesParticlesThatIgnoreObstacles)
{
    const test::TunnelingReport report = test::run_random_trajectories(7, 2000, 4, 16, false);
    EXPECT_GT(report.violations, 1000);
}

} // namespace
} // namespace meko
