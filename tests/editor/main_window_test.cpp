// The whole editor driven as a user would: draw a hull on the canvas, drag, undo and redo,
// generate both meshes, export them, save, reopen, recover an autosave, drop a file, preview.
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QMimeData>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include <cmath>
#include <limits>
#include <tuple>

#include "canvas.hpp"
#include "document.hpp"
#include "main_window.hpp"
#include "meko/asset.hpp"
#include "meko/internal/asset_fields.hpp"
#include "meko/world.hpp"
#include "mesh_pane.hpp"
#include "mesh_view.hpp"
#include "preview.hpp"
#include "stretch_rate.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

// Waits for a state, not for a time: no bound but ctest's timeout, however slow the machine.
constexpr int untilReady = std::numeric_limits<int>::max();

QPoint pixelOf(double x, double y)
{
    return {200 + static_cast<int>(std::lround(x * 100.0)), 200 - static_cast<int>(std::lround(y * 100.0))};
}

double shoelaceArea(const std::vector<Vec2>& loop)
{
    double twice = 0.0;
    for (std::size_t k = 0; k < loop.size(); ++k) twice += cross(loop[k], loop[(k + 1) % loop.size()]);
    return twice / 2.0;
}

double assetHullArea(const Asset& asset)
{
    std::vector<Vec2> loop;
    for (std::uint32_t index : asset.hull) loop.push_back(asset.positions[index]);
    return shoelaceArea(loop);
}

// An L shape drawn counter-clockwise: six vertices, concave at (1, 1).
const std::vector<Vec2> lShape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};

} // namespace

class MainWindowTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir mDir;
    std::unique_ptr<MainWindow> mWindow;
    QList<QString> mQuestions;
    QMessageBox::StandardButton mAnswer = QMessageBox::Discard;

    QString file(const QString& name) const { return mDir.filePath(name); }

    void drawL()
    {
        Canvas* canvas = mWindow->canvas();
        canvas->setView(100.0, QPointF(200, 200));
        for (Vec2 p : lShape) QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, pixelOf(p.x, p.y));
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, pixelOf(0, 0));
    }

    bool waitForMeshes()
    {
        return QTest::qWaitFor([this] { return mWindow->meshesReady(); }, untilReady);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(mDir.isValid());
        // The application data folder (autosaves) is this test's own: ~/.qttest/share in test mode.
        qputenv("HOME", mDir.filePath("home").toLocal8Bit());
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, mDir.filePath("settings"));
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, mDir.filePath("settings"));
        QCoreApplication::setOrganizationName("meko-test");
        QCoreApplication::setApplicationName("meko-editor-test");
    }

    void init()
    {
        QDir(MainWindow::autosaveDirectory()).removeRecursively();
        mWindow = std::make_unique<MainWindow>();
        mQuestions.clear();
        mAnswer = QMessageBox::Discard;
        mWindow->setPrompter(
            [this](const QString&, const QString& text, QMessageBox::StandardButtons buttons) {
                mQuestions << text;
                if (buttons & mAnswer) return mAnswer;
                return buttons & QMessageBox::Ok ? QMessageBox::Ok : QMessageBox::Cancel;
            });
        mWindow->resize(1400, 900);
        mWindow->show();
        QVERIFY(QTest::qWaitForWindowExposed(mWindow.get(), untilReady));
    }

    void cleanup()
    {
        mAnswer = QMessageBox::Discard;
        mWindow.reset();
    }

    void drawGenerateExportReopen()
    {
        drawL();
        Document* doc = mWindow->document();
        QCOMPARE(doc->points().size(), lShape.size());
        QVERIFY(doc->isMeshable());

        // Drag vertex 3 (the concave corner) and back partway, then undo and redo the drag.
        Canvas* canvas = mWindow->canvas();
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, pixelOf(1, 1));
        QTest::mouseMove(canvas, pixelOf(1.2, 1.1));
        QTest::mouseMove(canvas, pixelOf(1.5, 1.5));
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, pixelOf(1.5, 1.5));
        QVERIFY(doc->points()[3] == (Vec2{1.5, 1.5}));
        const int steps = doc->undoStack()->count();
        doc->undoStack()->undo();
        QVERIFY(doc->points()[3] == (Vec2{1, 1}));
        doc->undoStack()->redo();
        doc->undoStack()->undo();
        QCOMPARE(doc->undoStack()->index(), steps - 1);

        QVERIFY(waitForMeshes());
        const QList<MeshPane*>& panes = mWindow->panes();
        QCOMPARE(panes.size(), 2);
        QCOMPARE(panes[0]->algorithm(), meshgen::Algorithm::greedy);
        QCOMPARE(panes[1]->algorithm(), meshgen::Algorithm::cdt);
        for (MeshPane* pane : panes) {
            QVERIFY2(pane->result().asset.has_value(), qPrintable(pane->result().error));
            const Asset& asset = *pane->result().asset;
            QCOMPARE(asset.hull.size(), lShape.size());
            // The mesh is of the current hull (the undone drag), not of a stale one.
            QVERIFY(std::abs(assetHullArea(asset) - shoelaceArea(lShape)) < 1e-9);
        }
        // A CDT of a simple polygon with n vertices and no added ones: n - 2 triangles, 2n - 3 springs.
        const Asset& cdt = *panes[1]->result().asset;
        QCOMPARE(cdt.triangles.size(), lShape.size() - 2);
        QCOMPARE(cdt.springs.size(), 2 * lShape.size() - 3);
        // One row per field of the QualityMetrics table, labelled as the table says, and the sag at
        // rest after the stable step; the default material (the rubber preset) sags 2%.
        constexpr auto metricCount = std::tuple_size_v<decltype(fields::quality_metrics_fields)>;
        QCOMPARE(panes[1]->metricsTable()->rowCount(), int(metricCount) + 1);
        QCOMPARE(panes[1]->metricsTable()->item(int(metricCount), 0)->text(),
                 QString::fromUtf8(std::get<metricCount - 1>(fields::quality_metrics_fields).label.data()));
        int sagRow = -1;
        for (int r = 0; r < panes[1]->metricsTable()->rowCount(); ++r)
            if (panes[1]->metricsTable()->item(r, 0)->text() == QStringLiteral("sag at rest")) sagRow = r;
        QVERIFY(sagRow > 0);
        QCOMPARE(panes[1]->metricsTable()->item(sagRow - 1, 0)->text(), QStringLiteral("stable dt"));
        QCOMPARE(panes[1]->metricsTable()->item(sagRow, 1)->text(), QStringLiteral("2.0%"));

        QVERIFY(mWindow->exportPane(0, file("l-greedy.meko")));
        QVERIFY(mWindow->exportPane(1, file("l-cdt.meko.json")));
        const Asset greedyBack = read_asset(file("l-greedy.meko").toStdString());
        const Asset cdtBack = read_asset(file("l-cdt.meko.json").toStdString());
        QCOMPARE(greedyBack.springs.size(), panes[0]->result().asset->springs.size());
        QCOMPARE(greedyBack.generator, std::string("greedy"));
        QCOMPARE(cdtBack.triangles.size(), cdt.triangles.size());
        QCOMPARE(cdtBack.generator, std::string("cdt"));
        for (std::size_t k = 0; k < cdt.positions.size(); ++k)
            QVERIFY(cdtBack.positions[k] == cdt.positions[k]);

        QVERIFY(doc->isDirty());
        QVERIFY(mWindow->saveTo(file("l.hull.json")));
        QVERIFY(!doc->isDirty());
        QVERIFY(QFileInfo::exists(file("l.hull.json")));
        mWindow->newProject();
        QCOMPARE(doc->points().size(), std::size_t{0});
        QVERIFY(mQuestions.isEmpty());

        QVERIFY(mWindow->openFile(file("l.hull.json")));
        QCOMPARE(doc->points().size(), lShape.size());
        for (std::size_t k = 0; k < lShape.size(); ++k) QVERIFY(doc->points()[k] == lShape[k]);
        QVERIFY(doc->isClosed());
        QVERIFY(!doc->isDirty());
        QCOMPARE(doc->name(), QString("l"));
        QVERIFY(QSettings()
                    .value("recentFiles")
                    .toStringList()
                    .contains(QFileInfo(file("l.hull.json")).absoluteFilePath()));
    }

    void exportWithoutAMeshFails()
    {
        QVERIFY(!mWindow->exportPane(0, file("nothing.meko")));
        QVERIFY(!QFileInfo::exists(file("nothing.meko")));
        QCOMPARE(mQuestions.size(), 1);
    }

    void unsavedChangesArePromptedFor()
    {
        drawL();
        Document* doc = mWindow->document();
        mAnswer = QMessageBox::Cancel;
        mWindow->newProject();
        QCOMPARE(mQuestions.size(), 1);
        QCOMPARE(doc->points().size(), lShape.size());
        QVERIFY(!mWindow->close());
        mAnswer = QMessageBox::Discard;
        mWindow->newProject();
        QCOMPARE(doc->points().size(), std::size_t{0});
    }

    void autosaveIsRecoveredAfterACrash()
    {
        drawL();
        mWindow->writeAutosave();
        const QString autosave = mWindow->autosavePath();
        QVERIFY(QFileInfo::exists(autosave));
        // A crash: the window goes away without closeEvent, the autosave copy stays.
        mWindow->setPrompter([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Discard;
        });
        mWindow->hide();
        mWindow.reset();
        QVERIFY(QFileInfo::exists(autosave));

        MainWindow recovered;
        recovered.setPrompter(
            [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Yes; });
        QVERIFY(recovered.recoverAutosave());
        QCOMPARE(recovered.document()->points().size(), lShape.size());
        for (std::size_t k = 0; k < lShape.size(); ++k)
            QVERIFY(recovered.document()->points()[k] == lShape[k]);
        QVERIFY(recovered.document()->isDirty());
        // The recovered copy is the new window's autosave now, and goes with its clean exit.
        QVERIFY(!QFileInfo::exists(autosave));
        QVERIFY(QFileInfo::exists(recovered.autosavePath()));
        recovered.setPrompter([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Discard;
        });
        QVERIFY(recovered.close());
        QVERIFY(!QFileInfo::exists(recovered.autosavePath()));
    }

    void droppedHullFileOpens()
    {
        mWindow->document()->reset(meshgen::HullSource{}, false, QString());
        meshgen::HullSource triangle;
        triangle.name = "dropped";
        triangle.hull = {{0, 0}, {3, 0}, {0, 2}};
        {
            MainWindow writer;
            writer.document()->reset(triangle, true, QString());
            QVERIFY(writer.saveTo(file("dropped.hull.json")));
        }
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(file("dropped.hull.json"))});
        QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(mWindow.get(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(mWindow.get(), &drop);
        QCOMPARE(mWindow->document()->points().size(), std::size_t{3});
        QCOMPARE(mWindow->document()->name(), QString("dropped"));
    }

    void floppyMeshCanBeAnimated()
    {
        // A square whose greedy mesh stops before any diagonal (45 degrees < 59) and is left as the
        // paper leaves it (no finish): a shearing quad.
        meshgen::HullSource square;
        square.name = "square";
        square.hull = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        square.options.min_angle_deg = 59.0;
        square.options.greedy_finish = meshgen::GreedyFinish::none;
        mWindow->document()->reset(square, true, QString());
        QVERIFY(waitForMeshes());
        MeshPane* greedy = mWindow->panes()[0];
        QVERIFY2(greedy->result().asset.has_value(), qPrintable(greedy->result().error));
        const Asset& asset = *greedy->result().asset;
        QCOMPARE(asset.metrics.floppy_modes, 1);
        QCOMPARE(greedy->result().floppyMode.size(), asset.positions.size());
        QVERIFY(test::stretchRate(asset, greedy->result().floppyMode) < 1e-9);
        greedy->setAnimateFloppy(true);
        QVERIFY(greedy->view()->isAnimating());
        // The CDT pane of the same square is rigid: nothing to animate.
        QCOMPARE(mWindow->panes()[1]->result().asset->metrics.floppy_modes, 0);
        QVERIFY(mWindow->panes()[1]->result().floppyMode.empty());
    }

    void greedyFinishIsChosenInThePane()
    {
        // The same square, finished by default; choosing "paper (no finish)" in the greedy pane's box
        // leaves the shearing quad (one floppy mode), as one undo step.
        meshgen::HullSource square;
        square.name = "square";
        square.hull = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        square.options.min_angle_deg = 59.0;
        mWindow->document()->reset(square, true, QString());
        QVERIFY(waitForMeshes());
        MeshPane* greedy = mWindow->panes()[0];
        QCOMPARE(greedy->result().asset->metrics.floppy_modes, 0);
        auto* finish = greedy->findChild<QComboBox*>("greedyFinishBox");
        QVERIFY(finish);
        QCOMPARE(finish->currentData().toInt(), static_cast<int>(meshgen::GreedyFinish::cdt));
        finish->setCurrentIndex(finish->findData(static_cast<int>(meshgen::GreedyFinish::none)));
        QCOMPARE(mWindow->document()->options().greedy_finish, meshgen::GreedyFinish::none);
        QVERIFY(waitForMeshes());
        QCOMPARE(greedy->result().asset->metrics.floppy_modes, 1);
        mWindow->document()->undoStack()->undo();
        QCOMPARE(mWindow->document()->options().greedy_finish, meshgen::GreedyFinish::cdt);
        QCOMPARE(finish->currentData().toInt(), static_cast<int>(meshgen::GreedyFinish::cdt));
    }

    void previewDropsBodiesOntoTheGround()
    {
        drawL();
        QVERIFY(waitForMeshes());
        Preview* preview = mWindow->preview();
        QVERIFY(preview->world() != nullptr);
        const World& world = *preview->world();
        QCOMPARE(world.bodies().size(), std::size_t{2});
        std::vector<double> startY;
        for (std::uint32_t b = 0; b < 2; ++b) startY.push_back(world.center_of_mass(world.bodies()[b].id).y);
        const int steps = 240;
        for (int k = 0; k < steps; ++k) preview->stepOnce();
        QCOMPARE(preview->world(), &world);
        QVERIFY(std::abs(world.time() - steps * world.def().dt) < 1e-9);
        for (std::uint32_t b = 0; b < 2; ++b)
            QVERIFY(world.center_of_mass(world.bodies()[b].id).y < startY[b]);
        // Nothing passes through the ground line y = 0.
        for (double y : world.positions_y()) QVERIFY(y >= 0.0);
        preview->reset();
        QVERIFY(preview->world()->time() == 0.0);
        // Simulate > Drop Another drops one more copy of each pane's body onto the pile.
        auto* drop = mWindow->findChild<QAction*>("dropAnotherAction");
        QVERIFY(drop);
        drop->trigger();
        drop->trigger();
        QCOMPARE(preview->world()->bodies().size(), std::size_t{6});
        QCOMPARE(preview->copies(), 3);
        QVERIFY(preview->world()->def().contact.bodies);
    }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
