// The floppy-mode analysis and the angle histogram, against frameworks whose answers are known.
#include <QTest>

#include <cmath>

#include "angle_histogram.hpp"
#include "rigidity.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

std::vector<AssetSpring> springs(std::initializer_list<std::pair<std::uint32_t, std::uint32_t>> pairs)
{
    std::vector<AssetSpring> out;
    for (auto [i, j] : pairs) {
        AssetSpring s;
        s.i = i;
        s.j = j;
        out.push_back(s);
    }
    return out;
}

const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

} // namespace

class MeshAnalysisTest : public QObject {
    Q_OBJECT

private slots:
    void squareOfHullSpringsShears()
    {
        // 2V - 3 - rank = 8 - 3 - 4: one floppy mode, the shear of the paper's section 4 (docs/paper.md).
        const auto ring = springs({{0, 1}, {1, 2}, {2, 3}, {3, 0}});
        const RigidityAnalysis analysis = analyseRigidity(square, ring);
        QCOMPARE(analysis.floppyModes, 1);
        QCOMPARE(analysis.mode.size(), std::size_t{4});
        QVERIFY(rigidityResidual(square, ring, analysis.mode) < 1e-9);
        // Not a rigid motion: the diagonal 0-2 changes length under it.
        const Vec2 d = square[2] - square[0];
        const double diagonalRate = dot(d, analysis.mode[2] - analysis.mode[0]);
        QVERIFY(std::abs(diagonalRate) > 1e-3);
        double largest = 0.0;
        for (Vec2 v : analysis.mode) largest = std::max(largest, length(v));
        QCOMPARE(largest, 1.0);
    }

    void diagonalMakesTheSquareRigid()
    {
        const auto braced = springs({{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}});
        const RigidityAnalysis analysis = analyseRigidity(square, braced);
        QCOMPARE(analysis.floppyModes, 0);
        QVERIFY(analysis.mode.empty());
    }

    void chainOfFourHasThreeModes()
    {
        // A path 0-1-2-3 of three springs: 8 - 3 - 3 = 2 modes; with one more free particle, 3.
        std::vector<Vec2> points = square;
        points.push_back({3, 3});
        const auto path = springs({{0, 1}, {1, 2}, {2, 3}});
        QCOMPARE(analyseRigidity(std::span(points).first(4), path).floppyModes, 2);
        QCOMPARE(analyseRigidity(points, path).floppyModes, 4);
    }

    void collinearTriangleIsInfinitesimallyFloppy()
    {
        // Three collinear particles, all pairs joined: the middle one can move sideways.
        const std::vector<Vec2> line{{0, 0}, {1, 0}, {2, 0}};
        const auto all = springs({{0, 1}, {1, 2}, {0, 2}});
        const RigidityAnalysis analysis = analyseRigidity(line, all);
        QCOMPARE(analysis.floppyModes, 1);
        QVERIFY(rigidityResidual(line, all, analysis.mode) < 1e-9);
    }

    void histogramOfKnownTriangles()
    {
        Asset asset;
        const double h = std::sqrt(3.0) / 2.0;
        // An equilateral triangle (3 x 60) and a right isosceles one (90, 45, 45).
        asset.positions = {{0, 0}, {1, 0}, {0.5, h}, {0, 0}, {1, 0}, {0, 1}};
        asset.triangles = {{0, 1, 2}, {3, 4, 5}};
        const std::vector<double> angles = triangleAnglesDeg(asset);
        QCOMPARE(angles.size(), std::size_t{6});
        double sum = 0.0;
        for (double a : angles) sum += a;
        QVERIFY(std::abs(sum - 360.0) < 1e-9);
        // Nudge to keep exact 60 and 45 values in their bins whatever the rounding.
        std::vector<double> nudged;
        for (double a : angles) nudged.push_back(a + 1e-6);
        const auto bins = angleHistogram(nudged);
        QCOMPARE(bins[6], 3);
        QCOMPARE(bins[4], 2);
        QCOMPARE(bins[9], 1);
        QCOMPARE(angleHistogram({180.0, 0.0})[angleBinCount - 1], 1);
        QCOMPARE(angleHistogram({180.0, 0.0})[0], 1);
    }
};

QTEST_MAIN(MeshAnalysisTest)
#include "mesh_analysis_test.moc"
