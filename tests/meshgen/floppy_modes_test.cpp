// analyse_floppy_modes(): the count against the pebble game and hand-counted frameworks, and the
// motions checked independently: R v = 0 with R built here, orthonormal, orthogonal to the rigid
// motions, and (by a rank computed here by Gaussian elimination) spanning every deformation.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../../meshgen/src/pebble_game.hpp"
#include "meko/meshgen/floppy_modes.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

using Pair = std::pair<std::uint32_t, std::uint32_t>;
using Motion = std::vector<Vec2>;

// The rigidity matrix, dense: one row per spring, +u at particle i and -u at j.
std::vector<std::vector<double>> rigidity_matrix(const Asset& asset)
{
    std::vector<std::vector<double>> rows;
    for (const AssetSpring& s : asset.springs) {
        std::vector<double> row(2 * asset.positions.size(), 0.0);
        const Vec2 d = asset.positions[s.i] - asset.positions[s.j];
        const Vec2 u = d / length(d);
        row[2 * s.i] += u.x;
        row[2 * s.i + 1] += u.y;
        row[2 * s.j] -= u.x;
        row[2 * s.j + 1] -= u.y;
        rows.push_back(row);
    }
    return rows;
}

// Rank by Gaussian elimination with partial pivoting; entries below `tolerance` count as zero.
std::size_t rank(std::vector<std::vector<double>> rows, double tolerance = 1e-9)
{
    std::size_t r = 0;
    const std::size_t columns = rows.empty() ? 0 : rows[0].size();
    for (std::size_t c = 0; c < columns && r < rows.size(); ++c) {
        std::size_t pivot = r;
        for (std::size_t k = r; k < rows.size(); ++k)
            if (std::abs(rows[k][c]) > std::abs(rows[pivot][c])) pivot = k;
        if (std::abs(rows[pivot][c]) <= tolerance) continue;
        std::swap(rows[r], rows[pivot]);
        for (std::size_t k = r + 1; k < rows.size(); ++k) {
            const double f = rows[k][c] / rows[r][c];
            for (std::size_t j = c; j < columns; ++j) rows[k][j] -= f * rows[r][j];
        }
        ++r;
    }
    return r;
}

double inner(const Motion& a, const Motion& b)
{
    double sum = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) sum += dot(a[k], b[k]);
    return sum;
}

// |R v|: how fast the springs change length under v.
double stretch_rate(const Asset& asset, const Motion& v)
{
    double sum = 0.0;
    for (const std::vector<double>& row : rigidity_matrix(asset)) {
        double rate = 0.0;
        for (std::size_t k = 0; k < v.size(); ++k) rate += row[2 * k] * v[k].x + row[2 * k + 1] * v[k].y;
        sum += rate * rate;
    }
    return std::sqrt(sum);
}

// The two translations and the rotation about the centroid (not normalised).
std::vector<Motion> rigid_motions(const Asset& asset)
{
    Vec2 centre;
    for (Vec2 p : asset.positions) centre += p;
    centre = centre / static_cast<double>(asset.positions.size());
    Motion x, y, turn;
    for (Vec2 p : asset.positions) {
        x.push_back({1, 0});
        y.push_back({0, 1});
        turn.push_back({-(p - centre).y, (p - centre).x});
    }
    return {x, y, turn};
}

// Every property the header promises, checked from the asset alone.
void expect_floppy_motions(const Asset& asset, const FloppyModes& modes)
{
    ASSERT_EQ(modes.motions.size(), static_cast<std::size_t>(modes.count));
    const std::vector<Motion> rigid = rigid_motions(asset);
    for (std::size_t a = 0; a < modes.motions.size(); ++a) {
        const Motion& v = modes.motions[a];
        ASSERT_EQ(v.size(), asset.positions.size());
        EXPECT_LT(stretch_rate(asset, v), 1e-8) << "motion " << a;
        for (std::size_t b = 0; b < modes.motions.size(); ++b)
            EXPECT_NEAR(inner(v, modes.motions[b]), a == b ? 1.0 : 0.0, 1e-9) << a << " " << b;
        for (const Motion& r : rigid) EXPECT_NEAR(inner(v, r), 0.0, 1e-9 * std::sqrt(inner(r, r)));
    }
    // Every deformation is spanned: the null space of R has exactly count + 3 dimensions.
    const std::size_t coordinates = 2 * asset.positions.size();
    EXPECT_EQ(coordinates - rank(rigidity_matrix(asset)), static_cast<std::size_t>(modes.count) + 3);
}

std::int32_t pebble_game_count(const Asset& asset)
{
    std::vector<Pair> springs;
    for (const AssetSpring& s : asset.springs) springs.emplace_back(s.i, s.j);
    const auto particles = static_cast<std::int32_t>(asset.positions.size());
    return 2 * particles - 3 -
           static_cast<std::int32_t>(independent_springs(asset.positions.size(), springs));
}

const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

TEST(FloppyModes, SquareOfHullSpringsShears)
{
    // 2V - 3 - rank = 8 - 3 - 4: one mode, the shear of the paper's section 4 (docs/paper.md).
    const Asset ring = test::asset_of(square, {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
    const FloppyModes modes = analyse_floppy_modes(ring, FloppyMotions::compute);
    EXPECT_EQ(modes.count, 1);
    expect_floppy_motions(ring, modes);
    // Not a rigid motion: the diagonal 0-2 changes length under it.
    const Motion& shear = modes.motions.at(0);
    EXPECT_GT(std::abs(dot(square[2] - square[0], shear[2] - shear[0])), 1e-3);
}

TEST(FloppyModes, ADiagonalMakesTheSquareRigid)
{
    const Asset braced = test::asset_of(square, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}});
    const FloppyModes modes = analyse_floppy_modes(braced, FloppyMotions::compute);
    EXPECT_EQ(modes.count, 0);
    EXPECT_TRUE(modes.motions.empty());
}

TEST(FloppyModes, PathsAndFreeParticles)
{
    // A path of three springs: 8 - 3 - 3 = 2 modes; with one more, free particle 10 - 3 - 3 = 4.
    const Asset path = test::asset_of(square, {{0, 1}, {1, 2}, {2, 3}});
    EXPECT_EQ(analyse_floppy_modes(path).count, 2);
    expect_floppy_motions(path, analyse_floppy_modes(path, FloppyMotions::compute));
    std::vector<Vec2> five = square;
    five.push_back({3, 3});
    const Asset loose = test::asset_of(five, {{0, 1}, {1, 2}, {2, 3}});
    EXPECT_EQ(analyse_floppy_modes(loose).count, 4);
    expect_floppy_motions(loose, analyse_floppy_modes(loose, FloppyMotions::compute));
}

TEST(FloppyModes, CollinearTriangleIsInfinitesimallyFloppy)
{
    // Three particles on a line, all pairs joined: the middle one can move across the line.
    const Asset line = test::asset_of({{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 2}, {0, 2}});
    EXPECT_EQ(pebble_game_count(line), 0); // generically a rigid triangle
    const FloppyModes modes = analyse_floppy_modes(line, FloppyMotions::compute);
    EXPECT_EQ(modes.count, 1);
    expect_floppy_motions(line, modes);
}

TEST(FloppyModes, CountOnlyUnlessAsked)
{
    const Asset ring = test::asset_of(square, {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
    const FloppyModes modes = analyse_floppy_modes(ring);
    EXPECT_EQ(modes.count, 1);
    EXPECT_TRUE(modes.motions.empty());
    EXPECT_EQ(analyse_floppy_modes(test::asset_of({{0, 0}}, {})).count, 0); // never negative
}

TEST(FloppyModes, AgreeWithThePebbleGameOnRandomFrameworks)
{
    std::mt19937 rng(2718);
    for (int round = 0; round < 100; ++round) {
        const auto particles = static_cast<std::uint32_t>(3 + round % 15);
        std::uniform_int_distribution<std::size_t> springs(1, 3 * std::size_t{particles});
        const Asset asset = test::random_framework(rng, particles, springs(rng));
        SCOPED_TRACE("round " + std::to_string(round));
        const FloppyModes modes = analyse_floppy_modes(asset, FloppyMotions::compute);
        EXPECT_EQ(modes.count, std::max(0, pebble_game_count(asset)));
        expect_floppy_motions(asset, modes);
    }
}

TEST(FloppyModes, MotionsOfThePapersGreedyMeshes)
{
    // Without a finish the paper's greedy leaves floppy faces on the finer samples (blob: 14).
    int floppy = 0;
    for (HullSource hull : test::sample_hulls()) {
        if (hull.hull.size() > 60) continue; // the dense oracle rank is cubic
        SCOPED_TRACE(hull.name);
        hull.options.greedy_finish = GreedyFinish::none;
        const Asset asset = bake(hull, Algorithm::greedy);
        const FloppyModes modes = analyse_floppy_modes(asset, FloppyMotions::compute);
        EXPECT_EQ(modes.count, asset.metrics.floppy_modes);
        expect_floppy_motions(asset, modes);
        floppy += modes.count;
    }
    EXPECT_GT(floppy, 0);
}

} // namespace
} // namespace meko::meshgen
