// Dragging and pinning in the live preview with the mouse, as a user would: a drag pulls the body
// toward the cursor while the world keeps stepping, Ctrl+click pins the nearest particle where it is
// and a second Ctrl+click on it removes the pin, and a reset or a body taken out lets go.
#include <QTest>

#include <cmath>
#include <limits>

#include "meko/asset.hpp"
#include "meko/world.hpp"
#include "preview.hpp"
#include "preview_scene.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

Asset sampleAsset(const char* name)
{
    return read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/" + name);
}

// The world particle of `body` nearest to `point`, found here by brute force.
std::uint32_t nearestTo(const World& world, BodyId body, Vec2 point)
{
    const Body& b = world.body(body);
    std::uint32_t nearest = b.first_particle;
    for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p)
        if (length(world.position(p) - point) < length(world.position(nearest) - point)) nearest = p;
    return nearest;
}

QString text(Vec2 p)
{
    return QString("(%1, %2)").arg(p.x).arg(p.y);
}

} // namespace

class PreviewHoldsTest : public QObject {
    Q_OBJECT

private:
    Asset mSquare = sampleAsset("square.greedy.meko"); // 1 m wide

    // Shows `preview` with one square, dropped and not yet stepped; returns its scene.
    PreviewScene* show(Preview& preview, int copies = 1)
    {
        preview.resize(800, 420);
        preview.setBodies({mSquare});
        preview.setCopies(copies);
        preview.show();
        if (!QTest::qWaitForWindowExposed(&preview, std::numeric_limits<int>::max())) return nullptr;
        return preview.findChild<PreviewScene*>();
    }

    // The pixel of the scene showing world point `p` now (the view follows the bodies).
    static QPoint pixelOf(const PreviewScene& scene, Vec2 p) { return scene.toPixel(p).toPoint(); }

    // Presses at `from`, moves to `to` in a few steps, and keeps the button down.
    static void pressAndMove(PreviewScene* scene, QPoint from, QPoint to)
    {
        QTest::mousePress(scene, Qt::LeftButton, Qt::NoModifier, from);
        for (int k = 1; k <= 4; ++k) QTest::mouseMove(scene, from + (to - from) * k / 4);
    }

private slots:
    void dragPullsTheBodyTowardTheCursor()
    {
        const int steps = 240; // 1 s at the preview's 1/240 s step
        Vec2 undragged;
        {
            Preview preview;
            QVERIFY(show(preview));
            for (int k = 0; k < steps; ++k) preview.stepOnce();
            undragged = preview.world()->center_of_mass(preview.world()->bodies()[0].id);
        }
        Preview preview;
        PreviewScene* scene = show(preview);
        QVERIFY(scene);
        const World& world = *preview.world();
        const BodyId body = world.bodies()[0].id;
        const Vec2 start = world.center_of_mass(body);

        // A press beside the body grabs nothing.
        QTest::mousePress(scene, Qt::LeftButton, Qt::NoModifier, pixelOf(*scene, start - Vec2{0.8, 0.0}));
        QCOMPARE(world.attachment_count(), std::size_t{0});
        QTest::mouseRelease(scene, Qt::LeftButton, Qt::NoModifier, pixelOf(*scene, start - Vec2{0.8, 0.0}));

        // On the body: grabbed, and pulled up and to the right, inside the view.
        const QPoint from = pixelOf(*scene, start);
        const QPoint to = pixelOf(*scene, start + Vec2{0.8, 0.4});
        QVERIFY(scene->rect().contains(to));
        pressAndMove(scene, from, to);
        QCOMPARE(world.attachment_count(), std::size_t{1});
        const Vec2 target = scene->toWorld(to);
        QVERIFY(preview.holds().drag(world));
        QVERIFY2(length(preview.holds().target() - target) < 1e-9,
                 qPrintable(text(preview.holds().target())));
        for (int k = 0; k < steps; ++k) preview.stepOnce(); // the button stays down
        QVERIFY(!scene->grab().isNull());                   // drawn with the drag's line
        const Vec2 dragged = world.center_of_mass(body);
        QTest::mouseRelease(scene, Qt::LeftButton, Qt::NoModifier, to);
        QCOMPARE(world.attachment_count(), std::size_t{0});
        QVERIFY(!preview.holds().drag(world));

        // Left alone the square lands under its drop point; dragged, it hangs near the cursor.
        const QString where =
            "dragged " + text(dragged) + ", undragged " + text(undragged) + ", target " + text(target);
        QVERIFY2(dragged.x > undragged.x + 0.5 && dragged.y > undragged.y + 0.5, qPrintable(where));
        QVERIFY2(length(dragged - target) < 0.25 * length(undragged - target), qPrintable(where));
    }

    void theWorldKeepsSteppingWhileABodyIsDragged()
    {
        Preview preview;
        PreviewScene* scene = show(preview);
        QVERIFY(scene);
        const World& world = *preview.world();
        const Vec2 start = world.center_of_mass(world.bodies()[0].id);
        preview.play();
        const QPoint to = pixelOf(*scene, start + Vec2{0.3, 0.3});
        pressAndMove(scene, pixelOf(*scene, start), to);
        QCOMPARE(world.attachment_count(), std::size_t{1});
        const double time = world.time();
        QTRY_VERIFY(world.time() > time + 0.1);
        QVERIFY(preview.isPlaying());
        QCOMPARE(world.attachment_count(), std::size_t{1});
        QTest::mouseRelease(scene, Qt::LeftButton, Qt::NoModifier, to);
        QCOMPARE(world.attachment_count(), std::size_t{0});
        QVERIFY(preview.isPlaying());
    }

    void ctrlClickPinsTheNearestParticleWhereItIs()
    {
        Preview preview;
        PreviewScene* scene = show(preview);
        QVERIFY(scene);
        const World& world = *preview.world();
        const BodyId body = world.bodies()[0].id;
        const Box box = world.bounding_box(body);

        // A Ctrl+click in the air pins nothing.
        QTest::mouseClick(scene, Qt::LeftButton, Qt::ControlModifier,
                          pixelOf(*scene, {box.max.x + 0.3, box.max.y}));
        QCOMPARE(world.pin_count(), std::size_t{0});

        // Near the square's top left corner, inside it.
        const QPoint pixel = pixelOf(*scene, {box.min.x + 0.1, box.max.y - 0.1});
        const std::uint32_t particle = nearestTo(world, body, scene->toWorld(pixel));
        const Vec2 pinnedAt = world.position(particle);
        const Vec2 centre = world.center_of_mass(body);
        QTest::mouseClick(scene, Qt::LeftButton, Qt::ControlModifier, pixel);
        QCOMPARE(world.pin_count(), std::size_t{1});
        QCOMPARE(world.attachment_count(), std::size_t{0}); // a pin, not a drag
        QCOMPARE(preview.holds().pins().size(), std::size_t{1});
        QCOMPARE(world.body(body).first_particle + preview.holds().pins()[0].particle, particle);
        for (int k = 0; k < 480; ++k) {
            preview.stepOnce();
            QVERIFY2(length(world.position(particle) - pinnedAt) < 1e-9,
                     qPrintable(text(world.position(particle))));
        }
        QVERIFY(!scene->grab().isNull()); // drawn with the pin's marker
        // The rest of the square swung down from it.
        QVERIFY2(world.center_of_mass(body).y < centre.y - 0.05,
                 qPrintable(text(world.center_of_mass(body))));

        // Ctrl+click on the pinned particle removes the pin: it falls.
        QTest::mouseClick(scene, Qt::LeftButton, Qt::ControlModifier, pixelOf(*scene, pinnedAt));
        QCOMPARE(world.pin_count(), std::size_t{0});
        QVERIFY(preview.holds().pins().empty());
        for (int k = 0; k < 240; ++k) preview.stepOnce();
        QVERIFY2(world.position(particle).y < pinnedAt.y - 0.2, qPrintable(text(world.position(particle))));
    }

    void resetLetsGo()
    {
        Preview preview;
        PreviewScene* scene = show(preview);
        QVERIFY(scene);
        const Vec2 start = preview.world()->center_of_mass(preview.world()->bodies()[0].id);
        QTest::mouseClick(scene, Qt::LeftButton, Qt::ControlModifier,
                          pixelOf(*scene, start + Vec2{0.3, 0.3}));
        pressAndMove(scene, pixelOf(*scene, start), pixelOf(*scene, start + Vec2{0.2, 0.2}));
        QCOMPARE(preview.world()->pin_count(), std::size_t{1});
        QCOMPARE(preview.world()->attachment_count(), std::size_t{1});
        preview.reset();
        const World& world = *preview.world();
        QCOMPARE(world.pin_count(), std::size_t{0});
        QCOMPARE(world.attachment_count(), std::size_t{0});
        QVERIFY(preview.holds().pins().empty());
        QVERIFY(!preview.holds().drag(world));
        // The button still down from before the reset moves and lets go of nothing.
        QTest::mouseMove(scene, pixelOf(*scene, start + Vec2{0.4, 0.4}));
        QTest::mouseRelease(scene, Qt::LeftButton, Qt::NoModifier, pixelOf(*scene, start + Vec2{0.4, 0.4}));
        QCOMPARE(world.attachment_count(), std::size_t{0});
    }

    void aBodyTakenOutLetsGo()
    {
        Preview preview;
        PreviewScene* scene = show(preview, 2);
        QVERIFY(scene);
        const World& world = *preview.world();
        const Vec2 lowest = world.center_of_mass(world.bodies()[0].id);
        QTest::mouseClick(scene, Qt::LeftButton, Qt::ControlModifier,
                          pixelOf(*scene, lowest + Vec2{0.3, 0.3}));
        pressAndMove(scene, pixelOf(*scene, lowest), pixelOf(*scene, lowest + Vec2{0.5, 0.0}));
        QCOMPARE(world.pin_count(), std::size_t{1});
        QCOMPARE(world.attachment_count(), std::size_t{1});
        preview.takeOneOut(); // the held body goes, and its holds with it
        QCOMPARE(world.bodies().size(), std::size_t{1});
        QCOMPARE(world.pin_count(), std::size_t{0});
        QCOMPARE(world.attachment_count(), std::size_t{0});
        QVERIFY(!scene->grab().isNull()); // draws neither the stale pin nor the stale drag
        QTest::mouseMove(scene, pixelOf(*scene, lowest + Vec2{0.6, 0.0}));
        QTest::mouseRelease(scene, Qt::LeftButton, Qt::NoModifier, pixelOf(*scene, lowest + Vec2{0.6, 0.0}));
        preview.stepOnce();
        QCOMPARE(world.attachment_count(), std::size_t{0});
    }
};

QTEST_MAIN(PreviewHoldsTest)
#include "preview_holds_test.moc"
