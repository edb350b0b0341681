// The hull canvas driven with the mouse and keyboard as a user would, asserting on the document.
#include <QApplication>
#include <QTest>
#include <QWheelEvent>

#include <cmath>
#include <limits>

#include "canvas.hpp"
#include "document.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

// The test view: 100 pixels per scene unit, scene origin at widget pixel (200, 200), y up.
constexpr double pixelsPerUnit = 100.0;
const QPoint origin(200, 200);

QPoint pixelOf(double x, double y)
{
    return {origin.x() + static_cast<int>(std::lround(x * pixelsPerUnit)),
            origin.y() - static_cast<int>(std::lround(y * pixelsPerUnit))};
}

void dragMouse(QWidget* w, QPoint from, QPoint to, int steps)
{
    QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, from);
    for (int k = 1; k <= steps; ++k) QTest::mouseMove(w, from + (to - from) * k / steps);
    QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, to);
}

} // namespace

class CanvasTest : public QObject {
    Q_OBJECT

private:
    Document* mDoc = nullptr;
    Canvas* mCanvas = nullptr;

    void clickAt(double x, double y)
    {
        QTest::mouseClick(mCanvas, Qt::LeftButton, Qt::NoModifier, pixelOf(x, y));
    }

    void drawSquare()
    {
        clickAt(0, 0);
        clickAt(1, 0);
        clickAt(1, 1);
        clickAt(0, 1);
        clickAt(0, 0); // on the first vertex: closes the hull
    }

private slots:
    void init()
    {
        mDoc = new Document;
        mCanvas = new Canvas(mDoc);
        mCanvas->resize(400, 400);
        mCanvas->show();
        QVERIFY(
            QTest::qWaitForWindowExposed(mCanvas, std::numeric_limits<int>::max())); // a state, not a time
        mCanvas->setView(pixelsPerUnit, origin);
        mCanvas->setSnapToGrid(false);
    }

    void cleanup()
    {
        delete mCanvas;
        delete mDoc;
    }

    void aClickThatSnapsOntoTheFirstVertexCloses()
    {
        // Snap on, grid step 0.5 at this zoom: a click 0.2 right of and 0.1 above the first vertex
        // (22 pixels away, outside the 8-pixel pick radius) snaps onto it and closes the hull.
        mCanvas->setSnapToGrid(true);
        QCOMPARE(mCanvas->gridStep(), 0.5);
        clickAt(0, 0);
        clickAt(1, 0);
        clickAt(1, 1);
        clickAt(0.2, 0.1);
        QCOMPARE(mDoc->points().size(), std::size_t{3});
        QVERIFY(mDoc->isClosed());
        QVERIFY(mDoc->isMeshable());
    }

    void aClickThatSnapsOntoAnotherVertexAddsNoDuplicate()
    {
        mCanvas->setSnapToGrid(true);
        clickAt(0, 0);
        clickAt(1, 0);
        clickAt(1, 1);
        clickAt(1.1, 0.2); // snaps onto (1, 0)
        QCOMPARE(mDoc->points().size(), std::size_t{3});
        QVERIFY(!mDoc->isClosed());
        QCOMPARE(mCanvas->selectedVertex(), 1);
    }

    void clicksAddVerticesAndTheFirstOneCloses()
    {
        drawSquare();
        const std::vector<Vec2> expected{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        QCOMPARE(mDoc->points().size(), expected.size());
        for (std::size_t k = 0; k < expected.size(); ++k) QVERIFY(mDoc->points()[k] == expected[k]);
        QVERIFY(mDoc->isClosed());
        QVERIFY(mDoc->isMeshable());
        QCOMPARE(mDoc->undoStack()->count(), 5);
    }

    void undoAndRedoWithTheKeyboardShortcutsOfTheStack()
    {
        drawSquare();
        mDoc->undoStack()->undo();
        QVERIFY(!mDoc->isClosed());
        mDoc->undoStack()->undo();
        QCOMPARE(mDoc->points().size(), std::size_t{3});
        mDoc->undoStack()->redo();
        mDoc->undoStack()->redo();
        QVERIFY(mDoc->isClosed());
        QCOMPARE(mDoc->points().size(), std::size_t{4});
    }

    void dragMovesAVertexInOneUndoStep()
    {
        drawSquare();
        const int steps = mDoc->undoStack()->count();
        dragMouse(mCanvas, pixelOf(1, 1), pixelOf(1.5, 1.25), 6);
        QVERIFY(mDoc->points()[2] == (Vec2{1.5, 1.25}));
        QCOMPARE(mDoc->undoStack()->count(), steps + 1);
        mDoc->undoStack()->undo();
        QVERIFY(mDoc->points()[2] == (Vec2{1, 1}));
        mDoc->undoStack()->redo();
        QVERIFY(mDoc->points()[2] == (Vec2{1.5, 1.25}));
    }

    void clickOnAnEdgeOfAClosedHullInserts()
    {
        drawSquare();
        // The middle of edge 1 -> 2 (x = 1), a little off the line but within the pick distance.
        QTest::mouseClick(mCanvas, Qt::LeftButton, Qt::NoModifier, pixelOf(1, 0.5) + QPoint(3, 0));
        QCOMPARE(mDoc->points().size(), std::size_t{5});
        QVERIFY(mDoc->points()[2] == (Vec2{1, 0.5}));
        QVERIFY(mDoc->points()[3] == (Vec2{1, 1}));
        QCOMPARE(mCanvas->selectedVertex(), 2);
        // Clicking empty space inside a closed hull adds nothing.
        clickAt(0.5, 0.5);
        QCOMPARE(mDoc->points().size(), std::size_t{5});
    }

    void deleteRemovesTheSelectedVertex()
    {
        drawSquare();
        QTest::mouseClick(mCanvas, Qt::LeftButton, Qt::NoModifier, pixelOf(1, 1));
        QCOMPARE(mCanvas->selectedVertex(), 2);
        QTest::keyClick(mCanvas, Qt::Key_Delete);
        QCOMPARE(mDoc->points().size(), std::size_t{3});
        QVERIFY(mDoc->points()[2] == (Vec2{0, 1}));
        mDoc->undoStack()->undo();
        QVERIFY(mDoc->points()[2] == (Vec2{1, 1}));
    }

    void snappingRoundsToTheGrid()
    {
        mCanvas->setSnapToGrid(true);
        // At 100 px per unit the grid step is 0.5 (0.2 would be under 24 px).
        QCOMPARE(mCanvas->gridStep(), 0.5);
        clickAt(1.13, 0.61);
        clickAt(-0.22, 1.8);
        QVERIFY(mDoc->points()[0] == (Vec2{1.0, 0.5}));
        QVERIFY(mDoc->points()[1] == (Vec2{0.0, 2.0}));
    }

    void crossingEdgesAreFlagged()
    {
        clickAt(0, 0);
        clickAt(1, 1);
        clickAt(1, 0);
        clickAt(0, 1);
        QTest::keyClick(mCanvas, Qt::Key_C);
        QVERIFY(mDoc->isClosed());
        QVERIFY(!mDoc->isMeshable());
        QCOMPARE(mDoc->validation().badEdges, (std::vector<int>{0, 2}));
        QVERIFY(!mDoc->validation().reason.isEmpty());
    }

    void wheelZoomsAroundTheCursor()
    {
        const QPointF anchor(300, 120);
        const Vec2 before = mCanvas->toScene(anchor);
        QWheelEvent wheel(anchor, mCanvas->mapToGlobal(anchor), QPoint(), QPoint(0, 240), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(mCanvas, &wheel);
        QCOMPARE(mCanvas->viewScale(), pixelsPerUnit * 1.44);
        const Vec2 after = mCanvas->toScene(anchor);
        QVERIFY(std::abs(after.x - before.x) < 1e-12 && std::abs(after.y - before.y) < 1e-12);
    }

    void rightDragPans()
    {
        QTest::mousePress(mCanvas, Qt::RightButton, Qt::NoModifier, QPoint(100, 100));
        QTest::mouseMove(mCanvas, QPoint(130, 80));
        QTest::mouseRelease(mCanvas, Qt::RightButton, Qt::NoModifier, QPoint(130, 80));
        QCOMPARE(mCanvas->viewOrigin(), QPointF(230, 180));
        QCOMPARE(mDoc->points().size(), std::size_t{0});
    }

    void fitToViewFramesTheHull()
    {
        drawSquare();
        mCanvas->setView(3.0, QPointF(-500, 900));
        mCanvas->fitToView();
        for (Vec2 p : mDoc->points()) QVERIFY(mCanvas->rect().contains(mCanvas->toWidget(p).toPoint()));
        const QPointF centre = mCanvas->toWidget({0.5, 0.5});
        QVERIFY(std::abs(centre.x() - 200.0) < 1.0 && std::abs(centre.y() - 200.0) < 1.0);
    }
};

QTEST_MAIN(CanvasTest)
#include "canvas_test.moc"
