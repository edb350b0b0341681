#include <gtest/gtest.h>

#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

// The constrained Delaunay triangulation maximises the minimum angle over all triangulations of
// the polygon, so with no stop angle greedy's minimum triangle angle can never be larger.
TEST(MinAngleOracle, GreedyNeverBeatsTheConstrainedDelaunay)
{
    for (HullSource hull : test::sample_hulls()) {
        SCOPED_TRACE(hull.name);
        hull.options.min_angle_deg = 0.0;
        const Asset greedy = bake(hull, Algorithm::greedy);
        const Asset cdt = bake(hull, Algorithm::cdt);
        ASSERT_EQ(greedy.positions.size(), cdt.positions.size());
        EXPECT_LE(greedy.metrics.min_triangle_angle_deg, cdt.metrics.min_triangle_angle_deg + 1e-9);
    }
}

} // namespace
} // namespace meko::meshgen
