// The live preview's pile: copies of each pane's body stacked in its column, "Drop another" onto
// the running pile, the view framing every body, and body contact keeping the copies apart.
#include <QCheckBox>
#include <QSpinBox>
#include <QTest>
#include <QToolButton>

#include <algorithm>
#include <cmath>
#include <limits>

#include "meko/asset.hpp"
#include "meko/world.hpp"
#include "preview.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

Asset sampleAsset(const char* name)
{
    return read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/" + name);
}

std::vector<Vec2> hullOf(const World& world, BodyId id)
{
    std::vector<Vec2> loop;
    for (std::uint32_t p : world.hull(id)) loop.push_back(world.position(p));
    return loop;
}

bool inside(const std::vector<Vec2>& loop, Vec2 p)
{
    bool in = false;
    for (std::size_t k = 0, j = loop.size() - 1; k < loop.size(); j = k++) {
        const Vec2 a = loop[k], b = loop[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
}

double distanceToLoop(const std::vector<Vec2>& loop, Vec2 p)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < loop.size(); ++k) {
        const Vec2 a = loop[k], b = loop[(k + 1) % loop.size()];
        const Vec2 ab = b - a;
        const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
        best = std::min(best, length(p - (a + ab * t)));
    }
    return best;
}

// How far the deepest hull particle of one body is inside another body's hull polygon (m).
double deepestOverlap(const World& world)
{
    double deepest = 0.0;
    for (std::uint32_t a = 0; a < world.bodies().size(); ++a)
        for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
            if (a == b) continue;
            const std::vector<Vec2> loop = hullOf(world, world.bodies()[b].id);
            for (Vec2 p : hullOf(world, world.bodies()[a].id))
                if (inside(loop, p)) deepest = std::max(deepest, distanceToLoop(loop, p));
        }
    return deepest;
}

struct Span {
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
};

Span heightOf(const World& world, BodyId id)
{
    Span s;
    for (Vec2 p : hullOf(world, id)) {
        s.low = std::min(s.low, p.y);
        s.high = std::max(s.high, p.y);
    }
    return s;
}

bool frames(const Preview& preview)
{
    const World& world = *preview.world();
    const QRectF frame = preview.frame();
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b) {
        const Box box = world.bounding_box(world.bodies()[b].id);
        if (!frame.contains(QPointF(box.min.x, box.min.y)) || !frame.contains(QPointF(box.max.x, box.max.y)))
            return false;
    }
    return true;
}

} // namespace

class PreviewTest : public QObject {
    Q_OBJECT

private:
    Asset mSquare = sampleAsset("square.greedy.meko");
    Asset mTriangle = sampleAsset("triangle.greedy.meko");

private slots:
    void playBeforeAMeshExistsDoesNotLatch()
    {
        Preview preview;
        auto* play = preview.findChild<QToolButton*>("playButton");
        QVERIFY(play);
        play->click();
        QVERIFY(!play->isChecked());
        QVERIFY(!preview.isPlaying());
        // Once there is a body, the first press plays (it would have paused had the first latched).
        preview.setBodies({mSquare});
        play->click();
        QVERIFY(play->isChecked());
        QVERIFY(preview.isPlaying());
        play->click();
        QVERIFY(!preview.isPlaying());
    }

    void eachBodyKeepsItsPanesShapeKeeping()
    {
        Preview preview;
        preview.setBodies({mSquare, mTriangle}, {ShapeKeeping::area, ShapeKeeping::perimeter});
        QVERIFY(preview.world());
        QVERIFY(preview.world()->bodies()[0].shape_keeping == ShapeKeeping::area);
        QVERIFY(preview.world()->bodies()[1].shape_keeping == ShapeKeeping::perimeter);
        preview.dropAnother(); // copies keep their column's choice
        QVERIFY(preview.world()->bodies()[2].shape_keeping == ShapeKeeping::area);
        // Drawing goes through the runtime's render geometry, bodies dropped in included.
        preview.resize(600, 300);
        for (int k = 0; k < 30; ++k) preview.stepOnce();
        QVERIFY(!preview.grab().isNull());
        preview.setBodies({mSquare});
        QVERIFY(preview.world()->bodies()[0].shape_keeping == ShapeKeeping::none);
    }

    void bodiesTakeTheAssetsBodyModel()
    {
        // The material panel's pressure and shape matching reach the preview through the baked asset.
        Asset balloon = mSquare;
        balloon.model = {300.0, 0.4, 0.1};
        Preview preview;
        preview.setBodies({balloon, mTriangle});
        QCOMPARE(preview.world()->bodies()[0].model.pressure, 300.0);
        QCOMPARE(preview.world()->bodies()[0].model.shape_stiffness, 0.4);
        QCOMPARE(preview.world()->bodies()[0].model.shape_linear, 0.1);
        QCOMPARE(preview.world()->bodies()[1].model.pressure, 0.0);
        for (int k = 0; k < 120; ++k) preview.stepOnce();
        for (double x : preview.world()->positions_x()) QVERIFY(std::isfinite(x));
    }

    void bodyContactIsOnByDefault()
    {
        Preview preview;
        preview.setBodies({mSquare});
        QVERIFY(preview.world());
        QVERIFY(preview.bodyContact());
        QVERIFY(preview.world()->def().contact.bodies);
        auto* box = preview.findChild<QCheckBox*>("bodyContactBox");
        QVERIFY(box && box->isChecked());
        box->setChecked(false);
        QVERIFY(!preview.world()->def().contact.bodies);
        preview.setBodyContact(true);
        QVERIFY(box->isChecked());
        QVERIFY(preview.world()->def().contact.bodies);
    }

    void dropAnotherAddsACopyAboveThePile()
    {
        Preview preview;
        preview.setBodies({mSquare});
        QCOMPARE(preview.world()->bodies().size(), std::size_t{1});
        for (int k = 0; k < 30; ++k) preview.stepOnce();
        const World* world = preview.world();
        for (int n = 2; n <= 4; ++n) {
            preview.dropAnother();
            QCOMPARE(preview.world(), world); // into the running world, not a new one
            QCOMPARE(world->bodies().size(), std::size_t(n));
            QCOMPARE(preview.copies(), n);
            // Above every body already there, in the same column.
            const BodyId added = world->bodies()[static_cast<std::size_t>(n - 1)].id;
            for (std::uint32_t b = 0; b + 1 < static_cast<std::uint32_t>(n); ++b) {
                QVERIFY(heightOf(*world, added).low > heightOf(*world, world->bodies()[b].id).high);
                QVERIFY(std::abs(world->center_of_mass(added).x -
                                 world->center_of_mass(world->bodies()[b].id).x) < 0.1);
            }
            QVERIFY(frames(preview));
        }
        QCOMPARE(preview.findChild<QSpinBox*>("copiesBox")->value(), 4);
        QVERIFY(world->time() > 0.0);
        // Reset keeps the copies, stacked at their drop positions.
        preview.reset();
        QCOMPARE(preview.world()->bodies().size(), std::size_t{4});
        QCOMPARE(preview.world()->time(), 0.0);
        QVERIFY(frames(preview));
        for (std::uint32_t b = 1; b < 4; ++b)
            QVERIFY(heightOf(*preview.world(), preview.world()->bodies()[b].id).low >
                    heightOf(*preview.world(), preview.world()->bodies()[b - 1].id).high);
        // Back to one body.
        preview.setCopies(1);
        QCOMPARE(preview.world()->bodies().size(), std::size_t{1});
    }

    // The button takes the lowest copy of each pane out of the running world: the stacks fall by
    // about a body, every column keeps its other copies, and the drawing follows.
    void takeOneOutRemovesTheLowestCopyOfEachPane()
    {
        Preview preview;
        preview.setBodies({mSquare, mTriangle});
        preview.setCopies(3);
        const World* world = preview.world();
        QCOMPARE(world->bodies().size(), std::size_t{6});
        for (int k = 0; k < 480; ++k) preview.stepOnce(); // two seconds: the stacks settle
        const auto highest = [&] {
            double top = 0.0;
            for (const Body& b : world->bodies()) top = std::max(top, heightOf(*world, b.id).high);
            return top;
        };
        const double before = highest();
        auto* button = preview.findChild<QToolButton*>("takeOneOutButton");
        QVERIFY(button);
        QTest::mouseClick(button, Qt::LeftButton);
        QCOMPARE(preview.world(), world); // the running world, not a new one
        QCOMPARE(world->bodies().size(), std::size_t{4});
        QCOMPARE(preview.copies(), 2);
        QCOMPARE(preview.findChild<QSpinBox*>("copiesBox")->value(), 2);
        for (int k = 0; k < 480; ++k) preview.stepOnce();
        QVERIFY(highest() < before - 0.5); // square.hull.json is 1 m wide
        QVERIFY(frames(preview));
        // Both columns keep two copies: one more drop lands above each.
        preview.dropAnother();
        QCOMPARE(world->bodies().size(), std::size_t{6});
        QTest::mouseClick(button, Qt::LeftButton);
        QTest::mouseClick(button, Qt::LeftButton);
        QTest::mouseClick(button, Qt::LeftButton); // at one copy it stops
        QCOMPARE(world->bodies().size(), std::size_t{2});
        QCOMPARE(preview.copies(), 1);
    }

    void theButtonDropsOneCopyOfEachPane()
    {
        Preview preview;
        preview.setBodies({mSquare, mTriangle});
        QCOMPARE(preview.world()->bodies().size(), std::size_t{2});
        auto* button = preview.findChild<QToolButton*>("dropAnotherButton");
        QVERIFY(button);
        QTest::mouseClick(button, Qt::LeftButton);
        QTest::mouseClick(button, Qt::LeftButton);
        const World& world = *preview.world();
        QCOMPARE(world.bodies().size(), std::size_t{6});
        // Body k is in column k % 2: the squares on the left, the triangles on the right.
        for (std::uint32_t b = 0; b < 6; ++b) {
            QCOMPARE(world.bodies()[b].particle_count, world.bodies()[b % 2].particle_count);
            QVERIFY(std::abs(world.center_of_mass(world.bodies()[b].id).x -
                             world.center_of_mass(world.bodies()[b % 2].id).x) < 0.1);
        }
        QVERIFY(world.center_of_mass(world.bodies()[0].id).x < world.center_of_mass(world.bodies()[1].id).x);
        QVERIFY(frames(preview));
        preview.setCopies(3);
        QCOMPARE(preview.world()->bodies().size(), std::size_t{6});
    }

    void stackedCopiesLandOnEachOther()
    {
        Preview preview;
        preview.setBodies({mSquare});
        preview.setCopies(3);
        const World& world = *preview.world();
        QCOMPARE(world.bodies().size(), std::size_t{3});
        std::uint64_t bodyContacts = 0;
        const int steps = static_cast<int>(std::lround(3.0 / world.def().dt));
        for (int k = 0; k < steps; ++k) {
            preview.stepOnce();
            bodyContacts += world.last_body_contacts();
        }
        for (double y : world.positions_y()) QVERIFY(y >= 0.0);
        QVERIFY(bodyContacts > 0);
        // A pile, not three squares in one place: the top one rests on the others.
        const double size = 1.0; // square.hull.json is 1 m wide
        QVERIFY2(deepestOverlap(world) < 0.05 * size, qPrintable(QString::number(deepestOverlap(world))));
        QVERIFY(heightOf(world, world.bodies()[2].id).low > 1.5 * size);
    }
};

QTEST_MAIN(PreviewTest)
#include "preview_test.moc"
