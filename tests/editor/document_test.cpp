// The document model and its undo commands, driven without widgets.
#include <QSignalSpy>
#include <QTest>

#include "addvertex.hpp"
#include "changematerial.hpp"
#include "changeoptions.hpp"
#include "closehull.hpp"
#include "document.hpp"
#include "hull_validation.hpp"
#include "insertvertex.hpp"
#include "movevertex.hpp"
#include "removevertex.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

void addSquare(Document& doc)
{
    for (Vec2 p : {Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}})
        doc.undoStack()->push(new AddVertex(&doc, p));
}

} // namespace

class DocumentTest : public QObject {
    Q_OBJECT

private slots:
    void addAndUndo()
    {
        Document doc;
        QSignalSpy changed(&doc, &Document::hullChanged);
        addSquare(doc);
        QCOMPARE(doc.points().size(), std::size_t{4});
        QCOMPARE(changed.count(), 4);
        QVERIFY(!doc.isClosed());
        QVERIFY(!doc.isMeshable());
        QVERIFY(doc.isDirty());
        doc.undoStack()->undo();
        QCOMPARE(doc.points().size(), std::size_t{3});
        doc.undoStack()->redo();
        QVERIFY(doc.points().back() == (Vec2{0, 1}));
    }

    void closeMakesItMeshable()
    {
        Document doc;
        addSquare(doc);
        doc.undoStack()->push(new CloseHull(&doc, true));
        QVERIFY(doc.isClosed());
        QVERIFY(doc.isMeshable());
        QVERIFY(doc.validation().reason.isEmpty());
        // Closing a closed hull changes nothing and leaves no undo step.
        const int steps = doc.undoStack()->count();
        doc.undoStack()->push(new CloseHull(&doc, true));
        QCOMPARE(doc.undoStack()->count(), steps);
        doc.undoStack()->undo();
        QVERIFY(!doc.isClosed());
    }

    void dragMergesIntoOneStep()
    {
        Document doc;
        addSquare(doc);
        const int steps = doc.undoStack()->count();
        const Vec2 start = doc.points()[2];
        Vec2 at = start;
        for (int k = 1; k <= 5; ++k) {
            const Vec2 next{1.0 + 0.1 * k, 1.0 + 0.05 * k};
            doc.undoStack()->push(new MoveVertex(&doc, 2, at, next, 7));
            at = next;
        }
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(doc.points()[2] == at);
        doc.undoStack()->undo();
        QVERIFY(doc.points()[2] == start);
        doc.undoStack()->redo();
        QVERIFY(doc.points()[2] == at);
        // A new drag (another number) is its own step.
        doc.undoStack()->push(new MoveVertex(&doc, 2, at, Vec2{2, 2}, 8));
        QCOMPARE(doc.undoStack()->count(), steps + 2);
    }

    void dragBackToStartLeavesNoStep()
    {
        Document doc;
        addSquare(doc);
        const int steps = doc.undoStack()->count();
        doc.undoStack()->push(new MoveVertex(&doc, 1, Vec2{1, 0}, Vec2{3, 0}, 1));
        doc.undoStack()->push(new MoveVertex(&doc, 1, Vec2{3, 0}, Vec2{1, 0}, 1));
        QCOMPARE(doc.undoStack()->count(), steps);
        QVERIFY(doc.points()[1] == (Vec2{1, 0}));
    }

    void insertAndRemove()
    {
        Document doc;
        addSquare(doc);
        doc.undoStack()->push(new CloseHull(&doc, true));
        doc.undoStack()->push(new InsertVertex(&doc, 1, Vec2{0.5, -0.2}));
        QCOMPARE(doc.points().size(), std::size_t{5});
        QVERIFY(doc.points()[1] == (Vec2{0.5, -0.2}));
        QVERIFY(doc.points()[2] == (Vec2{1, 0}));
        doc.undoStack()->push(new RemoveVertex(&doc, 3));
        QCOMPARE(doc.points().size(), std::size_t{4});
        QVERIFY(doc.points()[3] == (Vec2{0, 1}));
        doc.undoStack()->undo();
        QVERIFY(doc.points()[3] == (Vec2{1, 1}));
        doc.undoStack()->undo();
        QCOMPARE(doc.points().size(), std::size_t{4});
        QVERIFY(doc.points()[1] == (Vec2{1, 0}));
    }

    void spinBoxEditsOfOneFieldMergeIntoOneStep()
    {
        // Typing 2, 25, 250 in one box (one session) is one step; the same field in a later
        // session, or another field, is a new one.
        Document doc;
        const meshgen::Material original = doc.material();
        meshgen::Material m = original;
        for (double v : {2.0, 25.0, 250.0}) {
            m.stiffness = v;
            doc.undoStack()->push(new ChangeMaterial(&doc, m, "material stiffness", 7));
        }
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.material().stiffness, 250.0);
        m.stiffness = 300.0;
        doc.undoStack()->push(new ChangeMaterial(&doc, m, "material stiffness", 8));
        m.density = 3.0;
        doc.undoStack()->push(new ChangeMaterial(&doc, m, "density", 8));
        QCOMPARE(doc.undoStack()->count(), 3);
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(doc.material().stiffness, original.stiffness);

        meshgen::MeshOptions o = doc.options();
        for (double v : {1.0, 12.0}) {
            o.min_angle_deg = v;
            doc.undoStack()->push(new ChangeOptions(&doc, o, "min angle", 9));
        }
        QCOMPARE(doc.undoStack()->count(), 1); // the undone material steps were dropped
        QCOMPARE(doc.options().min_angle_deg, 12.0);
        // Typing back to where it started makes the merged step obsolete.
        o.min_angle_deg = meshgen::MeshOptions{}.min_angle_deg;
        doc.undoStack()->push(new ChangeOptions(&doc, o, "min angle", 9));
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    void optionsAndMaterialAreUndoable()
    {
        Document doc;
        QSignalSpy options(&doc, &Document::optionsChanged);
        meshgen::MeshOptions o = doc.options();
        const double before = o.min_angle_deg;
        o.min_angle_deg = before + 10.0;
        doc.undoStack()->push(new ChangeOptions(&doc, o));
        QCOMPARE(doc.options().min_angle_deg, before + 10.0);
        QCOMPARE(options.count(), 1);
        doc.undoStack()->push(new ChangeOptions(&doc, o));
        QCOMPARE(doc.undoStack()->count(), 1);
        doc.undoStack()->undo();
        QCOMPARE(doc.options().min_angle_deg, before);

        meshgen::Material m = doc.material();
        m.stretch_limit = !m.stretch_limit;
        doc.undoStack()->push(new ChangeMaterial(&doc, m));
        QCOMPARE(doc.material().stretch_limit, m.stretch_limit);
        doc.undoStack()->undo();
        QCOMPARE(doc.material().stretch_limit, !m.stretch_limit);
    }

    void dirtyFollowsTheCleanState()
    {
        Document doc;
        QVERIFY(!doc.isDirty());
        QSignalSpy dirty(&doc, &Document::dirtyChanged);
        addSquare(doc);
        QVERIFY(doc.isDirty());
        doc.markSaved("/tmp/square.hull.json");
        QVERIFY(!doc.isDirty());
        QCOMPARE(doc.filePath(), QString("/tmp/square.hull.json"));
        QCOMPARE(doc.name(), QString("square"));
        doc.undoStack()->undo();
        QVERIFY(doc.isDirty());
        doc.undoStack()->redo();
        QVERIFY(!doc.isDirty());
        QVERIFY(dirty.count() >= 3);
        meshgen::HullSource source;
        source.hull = {{0, 0}, {2, 0}, {0, 2}};
        doc.reset(source, true, QString());
        QVERIFY(!doc.isDirty());
        QCOMPARE(doc.undoStack()->count(), 0);
        doc.markRecovered();
        QVERIFY(doc.isDirty());
    }

    void bowTieEdgesAreHighlighted()
    {
        // 0-1 and 2-3 cross at (0.5, 0.5); the reason comes from meshgen's validation.
        const std::vector<Vec2> bowTie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
        const HullCheck check = checkHull(bowTie, true);
        QVERIFY(!check.ok());
        QCOMPARE(check.badEdges, (std::vector<int>{0, 2}));
        // The status bar names the hull once: "hull: ...", never "hull: hull: ...".
        QVERIFY2(check.reason.startsWith(QStringLiteral("hull")), qPrintable(check.reason));
        QVERIFY2(!check.reason.contains(QStringLiteral("hull: hull")), qPrintable(check.reason));
        // Open, the closing edge 3-0 is absent but 0-1 and 2-3 still cross.
        QCOMPARE(offendingEdges(bowTie, false), (std::vector<int>{0, 2}));
        const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        QVERIFY(checkHull(square, true).ok());
        QVERIFY(offendingEdges(square, true).empty());
    }

    void touchingAndDuplicateVerticesOffend()
    {
        // Vertex 3 lies on edge 0-1 (a T-junction): edges 0, 2 and 3 touch it.
        const std::vector<Vec2> touching{{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}};
        const std::vector<int> bad = offendingEdges(touching, true);
        QVERIFY(std::find(bad.begin(), bad.end(), 0) != bad.end());
        QVERIFY(std::find(bad.begin(), bad.end(), 2) != bad.end());
        QVERIFY(!checkHull(touching, true).ok());
        const std::vector<Vec2> duplicate{{0, 0}, {1, 0}, {1, 0}, {0, 1}};
        // Edge 1 has zero length, and edges 0 and 2, no longer neighbours, meet at the duplicate.
        QCOMPARE(offendingEdges(duplicate, true), (std::vector<int>{0, 1, 2}));
        QVERIFY(!checkHull(duplicate, true).ok());
    }
};

QTEST_MAIN(DocumentTest)
#include "document_test.moc"
