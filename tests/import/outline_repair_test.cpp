// Outlines that touch themselves become valid hulls: split where they touch, the larger side kept
// (make_hulls repairs before meshgen validates). Oracles: the areas and vertices of the sides.

#include <gtest/gtest.h>

#include <algorithm>

#include "import_oracles.hpp"
#include "meko/error.hpp"
#include "meko/import/import.hpp"
#include "meko/meshgen/hull_check.hpp"

namespace meko::import {
namespace {

using test::polygon_area;

meshgen::HullSource hull_of(const Outline& outline)
{
    Outlines outlines;
    outlines.outer = {outline};
    ImportOptions options;
    options.scale = 1.0;
    return make_hulls(outlines, options, "pinched.png", "pinched").hulls.at(0);
}

bool has_vertex(const std::vector<Vec2>& hull, Vec2 p)
{
    return std::any_of(hull.begin(), hull.end(), [&](Vec2 q) { return q.x == p.x && q.y == p.y; });
}

TEST(OutlineRepair, APinchPointKeepsTheLargerSide)
{
    // A 20 x 20 square and a 10 x 10 one meeting at the corner (20, 20), drawn as one outline.
    const Outline pinched{{0, 0}, {20, 0}, {20, 20}, {30, 20}, {30, 30}, {20, 30}, {20, 20}, {0, 20}};
    ASSERT_FALSE(meshgen::check_hull(pinched).valid());
    const meshgen::HullSource hull = hull_of(pinched);
    EXPECT_NEAR(polygon_area(hull.hull), 400.0, 1e-9);
    EXPECT_EQ(hull.hull.size(), 4u);
    EXPECT_FALSE(has_vertex(hull.hull, {30, 30}));
}

TEST(OutlineRepair, ACrossingKeepsTheLargerLoop)
{
    // A bow tie whose right loop is the larger: (0,0) (4,4) (4,-4)... crossing at the origin side.
    const Outline bow_tie{{-1, -1}, {3, 3}, {3, -3}, {-1, 1}};
    ASSERT_FALSE(meshgen::check_hull(bow_tie).valid());
    const meshgen::HullSource hull = hull_of(bow_tie);
    EXPECT_TRUE(meshgen::check_hull(hull.hull).valid());
    EXPECT_TRUE(has_vertex(hull.hull, {3, 3}) && has_vertex(hull.hull, {3, -3}));
    EXPECT_GT(polygon_area(hull.hull), 2.0);
}

TEST(OutlineRepair, AVertexOnAnotherEdgeIsSplitThere)
{
    // A U whose right arm's tip (10, 0) lies on the bottom edge: two loops meeting at that point.
    const Outline touching{{0, 0}, {20, 0}, {20, 10}, {12, 10}, {10, 0}, {8, 10}, {0, 10}};
    ASSERT_FALSE(meshgen::check_hull(touching).valid());
    const meshgen::HullSource hull = hull_of(touching);
    EXPECT_TRUE(meshgen::check_hull(hull.hull).valid());
    EXPECT_NEAR(polygon_area(hull.hull), 90.0, 1e-9); // one of the two equal sides, 10 x 10 less a triangle
}

TEST(OutlineRepair, WhatNoSplitMendsIsStillRefused)
{
    EXPECT_THROW(hull_of({{0, 0}, {1, 0}, {2, 0}}), Error); // no area
}

} // namespace
} // namespace meko::import
