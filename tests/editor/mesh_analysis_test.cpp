// What the editor derives from a mesh for its panes, against answers known by hand: the floppy
// mode it animates (meshgen's analysis, scaled), the angle histogram, and the background job that
// discards stale results. meshgen's floppy motions themselves are tested in tests/meshgen.
#include <QTest>

#include <cmath>
#include <limits>

#include "angle_histogram.hpp"
#include "document.hpp"
#include "mesh_job.hpp"
#include "stretch_rate.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

Asset framework(std::vector<Vec2> positions,
                std::initializer_list<std::pair<std::uint32_t, std::uint32_t>> pairs)
{
    Asset asset;
    asset.positions = std::move(positions);
    for (auto [i, j] : pairs) {
        AssetSpring s;
        s.i = i;
        s.j = j;
        asset.springs.push_back(s);
    }
    return asset;
}

const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

} // namespace

class MeshAnalysisTest : public QObject {
    Q_OBJECT

private slots:
    void squareOfHullSpringsShears()
    {
        // 2V - 3 - rank = 8 - 3 - 4: one floppy mode, the shear of the paper's section 4.
        const Asset ring = framework(square, {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
        const std::vector<Vec2> mode = floppyModeToAnimate(ring);
        QCOMPARE(mode.size(), std::size_t{4});
        QVERIFY(test::stretchRate(ring, mode) < 1e-9);
        // Not a rigid motion: the diagonal 0-2 changes length under it.
        const Vec2 d = square[2] - square[0];
        QVERIFY(std::abs(dot(d, mode[2] - mode[0])) > 1e-3);
        double fastest = 0.0;
        for (Vec2 v : mode) fastest = std::max(fastest, length(v));
        QCOMPARE(fastest, 1.0);
    }

    void rigidMeshesHaveNothingToAnimate()
    {
        QVERIFY(floppyModeToAnimate(framework(square, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}})).empty());
    }

    void collinearTriangleIsInfinitesimallyFloppy()
    {
        // Three collinear particles, all pairs joined: the middle one can move sideways.
        const Asset line = framework({{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 2}, {0, 2}});
        const std::vector<Vec2> mode = floppyModeToAnimate(line);
        QCOMPARE(mode.size(), std::size_t{3});
        QVERIFY(test::stretchRate(line, mode) < 1e-9);
    }

    void staleJobResultsAreDiscarded()
    {
        // A request while the square is meshed makes that result stale: the one result that
        // arrives is the triangle's.
        Document document;
        meshgen::HullSource source;
        source.hull = square;
        document.reset(source, true, QString());
        MeshJob job(&document);
        std::vector<MeshResult> results;
        QObject::connect(&job, &MeshJob::finished, [&](const MeshResult& r) { results.push_back(r); });
        job.request(meshgen::Algorithm::cdt);
        QVERIFY(job.isBusy());
        document.setHull({{0, 0}, {2, 0}, {0, 2}}, true);
        job.request(meshgen::Algorithm::cdt);
        QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), std::numeric_limits<int>::max()); // a state, not a time
        QCOMPARE(results.size(), std::size_t{1});
        QVERIFY2(results[0].asset.has_value(), qPrintable(results[0].error));
        QCOMPARE(results[0].asset->positions.size(), std::size_t{3});
        // An unmeshable hull answers at once, with the validation's reason.
        document.setHull({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, true);
        job.request(meshgen::Algorithm::cdt);
        QCOMPARE(results.size(), std::size_t{2});
        QVERIFY(!results[1].asset);
        QCOMPARE(results[1].error, document.validation().reason);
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
