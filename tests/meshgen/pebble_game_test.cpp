// The pebble game's floppy-mode count against the numeric rank of the rigidity matrix, which
// agree for generic (random) placements, and the degenerate placements where only the numeric
// count is right.

#include <gtest/gtest.h>

#include <random>

#include "../../meshgen/src/pebble_game.hpp"
#include "../../meshgen/src/rigidity.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

using Pair = std::pair<std::uint32_t, std::uint32_t>;

TEST(PebbleGame, LamanCountsOfSmallFrameworks)
{
    const std::vector<Pair> triangle{{0, 1}, {1, 2}, {2, 0}};
    EXPECT_EQ(independent_springs(3, triangle), 3u);
    const std::vector<Pair> square{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    EXPECT_EQ(independent_springs(4, square), 4u);
    const std::vector<Pair> k4{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {1, 3}};
    EXPECT_EQ(independent_springs(4, k4), 5u); // one spring too many for 2 * 4 - 3
    const std::vector<Pair> repeated{{0, 1}, {0, 1}, {1, 0}, {2, 2}};
    EXPECT_EQ(independent_springs(3, repeated), 1u);
    // Two triangles sharing one particle: a hinge, one floppy mode.
    const std::vector<Pair> hinge{{0, 1}, {1, 2}, {2, 0}, {2, 3}, {3, 4}, {4, 2}};
    EXPECT_EQ(independent_springs(5, hinge), 6u);
}

TEST(PebbleGame, AgreesWithTheNumericRankOnRandomFrameworks)
{
    std::mt19937 rng(1997);
    for (int round = 0; round < 200; ++round) {
        const auto particles = static_cast<std::uint32_t>(3 + round % 25);
        std::uniform_int_distribution<std::size_t> springs(1, 3 * std::size_t{particles});
        const Asset asset = test::random_framework(rng, particles, springs(rng));
        ASSERT_FALSE(has_degenerate_placement(asset)) << round;
        EXPECT_EQ(generic_floppy_modes(asset), numeric_floppy_modes(asset)) << "round " << round;
    }
}

TEST(PebbleGame, AgreesWithTheNumericRankOnBakedMeshesWithSpringsRemoved)
{
    std::mt19937 rng(5);
    for (const HullSource& hull : test::sample_hulls()) {
        for (Algorithm algorithm : {Algorithm::greedy, Algorithm::cdt_hull, Algorithm::refined}) {
            SCOPED_TRACE(hull.name + " " + to_string(algorithm));
            Asset asset = bake(hull, algorithm);
            if (asset.positions.size() > 300) continue; // the numeric rank is slow (and tested) beyond
            EXPECT_EQ(generic_floppy_modes(asset), numeric_floppy_modes(asset));
            // Knock out a random tenth of the springs: floppy, and still counted alike.
            std::bernoulli_distribution drop(0.1);
            std::erase_if(asset.springs, [&](const AssetSpring&) { return drop(rng); });
            if (has_degenerate_placement(asset)) continue;
            EXPECT_EQ(generic_floppy_modes(asset), numeric_floppy_modes(asset));
        }
    }
}

TEST(PebbleGame, CollinearPlacementsAreCountedNumerically)
{
    // Generically a triangle, but on a line: overlapping springs at the ends.
    const Asset line = test::asset_of({{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 2}, {0, 2}});
    EXPECT_TRUE(has_degenerate_placement(line));
    EXPECT_EQ(generic_floppy_modes(line), 0);
    EXPECT_EQ(measure_quality(line).floppy_modes, 1);
    // A particle held by two springs on one line can move across it to first order.
    const Asset straight =
        test::asset_of({{0, 0}, {2, 0}, {1, 1}, {1, 0}}, {{0, 2}, {1, 2}, {0, 3}, {3, 1}, {2, 3}});
    EXPECT_FALSE(has_degenerate_placement(straight)); // particle 3 also has a spring to 2
    EXPECT_EQ(measure_quality(straight).floppy_modes, 0);
    const Asset loose =
        test::asset_of({{0, 0}, {2, 0}, {1, 1}, {1, 0}}, {{0, 2}, {1, 2}, {0, 1}, {0, 3}, {3, 1}});
    EXPECT_TRUE(has_degenerate_placement(loose));
    EXPECT_EQ(generic_floppy_modes(loose), 0);
    EXPECT_EQ(measure_quality(loose).floppy_modes, 1);
}

TEST(PebbleGame, RefinedThousandVertexHullIsRigid)
{
    std::vector<Vec2> circle;
    for (int k = 0; k < 1000; ++k) {
        const double a = 2.0 * 3.14159265358979323846 * k / 1000.0;
        circle.push_back({std::cos(a), std::sin(a)});
    }
    const Asset asset = bake(test::hull_of("circle1000", circle), Algorithm::refined);
    ASSERT_GT(asset.positions.size(), 1000u);
    EXPECT_EQ(asset.metrics.floppy_modes, 0);
    EXPECT_FALSE(has_degenerate_placement(asset));
}

} // namespace
} // namespace meko::meshgen
