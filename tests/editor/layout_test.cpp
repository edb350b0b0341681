// The editor fits a laptop screen: on a 1,280 x 720 screen (the offscreen platform, configured) the
// window opens inside the screen with the canvas, both mesh panes, their metrics and the preview
// on it, the canvas the widest; the same at a 1,280 x 720 window; and the layout is restored on
// the next start, but not a geometry that is off the screen.
#include <QDir>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <limits>

#include "canvas.hpp"
#include "main_window.hpp"
#include "mesh_pane.hpp"
#include "mesh_view.hpp"
#include "preview.hpp"
#include "preview_scene.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

constexpr int untilReady = std::numeric_limits<int>::max();
const QRect laptop(0, 0, 1280, 720);

QMessageBox::StandardButton discard(const QString&, const QString&, QMessageBox::StandardButtons)
{
    return QMessageBox::Discard;
}

} // namespace

class LayoutTest : public QObject {
    Q_OBJECT

    QTemporaryDir mDir;

    // Each part the comparison needs is shown, usable (not squeezed to nothing), unclipped by the
    // widgets it sits in, and inside `bounds`, both mapped to the window and to the screen.
    static void checkReachable(MainWindow& window, const QRect& inWindow, const QRect& onScreen)
    {
        QList<std::pair<QString, QWidget*>> parts{
            {"canvas", window.canvas()},
            {"preview", window.preview()},
            {"preview scene", window.preview()->findChild<PreviewScene*>()}};
        QCOMPARE(window.panes().size(), 2);
        for (int k = 0; k < window.panes().size(); ++k) {
            MeshPane* pane = window.panes()[k];
            parts.append({QString("pane %1").arg(k), pane});
            parts.append({QString("pane %1 mesh").arg(k), pane->view()});
            parts.append({QString("pane %1 metrics").arg(k), pane->metricsTable()});
        }
        for (const auto& [name, widget] : parts) {
            QVERIFY2(widget, qPrintable(name));
            QVERIFY2(widget->isVisible(), qPrintable(name + " is hidden"));
            const QRect local(widget->mapTo(&window, QPoint(0, 0)), widget->size());
            const QRect global(widget->mapToGlobal(QPoint(0, 0)), widget->size());
            const auto where = [&] {
                return QString("%1 at %2,%3 %4x%5 (on the screen %6,%7)")
                    .arg(name)
                    .arg(local.x())
                    .arg(local.y())
                    .arg(local.width())
                    .arg(local.height())
                    .arg(global.x())
                    .arg(global.y());
            };
            QVERIFY2(widget->width() >= 100 && widget->height() >= 50, qPrintable(where() + ": too small"));
            QVERIFY2(inWindow.contains(local), qPrintable(where() + ": outside the window"));
            QVERIFY2(onScreen.contains(global), qPrintable(where() + ": off the screen"));
            QVERIFY2(widget->visibleRegion().boundingRect() == widget->rect(),
                     qPrintable(where() + ": partly covered or clipped"));
        }
        for (MeshPane* pane : window.panes())
            QVERIFY2(window.canvas()->width() > pane->width(),
                     qPrintable(QString("the canvas (%1 px) is narrower than a pane (%2 px)")
                                    .arg(window.canvas()->width())
                                    .arg(pane->width())));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(mDir.isValid());
        qputenv("HOME", mDir.filePath("home").toLocal8Bit());
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, mDir.filePath("settings"));
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, mDir.filePath("settings"));
        QCoreApplication::setOrganizationName("meko-test");
        QCoreApplication::setApplicationName("meko-editor-layout-test");
        QCOMPARE(QGuiApplication::primaryScreen()->availableGeometry(), laptop);
    }

    void opensInsideALaptopScreen()
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window, untilReady));
        QVERIFY2(laptop.contains(window.frameGeometry()),
                 qPrintable(QString("the window is %1 x %2").arg(window.width()).arg(window.height())));
        checkReachable(window, window.rect(), laptop);
    }

    void fitsAWindowOfALaptopScreensSize()
    {
        MainWindow window;
        window.setGeometry(laptop);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window, untilReady));
        QCOMPARE(window.size(), laptop.size());
        checkReachable(window, QRect(QPoint(0, 0), laptop.size()), window.geometry());
        if (!qEnvironmentVariableIsEmpty("MEKO_LAYOUT_SCREENSHOT"))
            QVERIFY(window.grab().save(qEnvironmentVariable("MEKO_LAYOUT_SCREENSHOT")));
    }

    void layoutIsRestoredButNotOffTheScreen()
    {
        QList<int> central;
        QRect geometry;
        {
            MainWindow window;
            window.setPrompter(discard);
            window.setGeometry(100, 80, 1000, 560);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window, untilReady));
            auto* splitter = window.findChild<QSplitter*>("centralSplitter");
            QVERIFY(splitter);
            splitter->setSizes({300, 500});
            central = splitter->sizes();
            geometry = window.geometry();
            QVERIFY(window.close());
        }
        {
            MainWindow window;
            window.restoreWindowState();
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window, untilReady));
            QCOMPARE(window.geometry(), geometry);
            QCOMPARE(window.findChild<QSplitter*>("centralSplitter")->sizes(), central);
            // Saved where no screen is now (a monitor unplugged): ignored.
            window.setPrompter(discard);
            window.setGeometry(3000, 2000, 1000, 560);
            QVERIFY(window.close());
        }
        MainWindow window;
        window.restoreWindowState();
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window, untilReady));
        QVERIFY2(laptop.contains(window.frameGeometry()),
                 qPrintable(QString("the window's frame is at %1,%2 %3 x %4")
                                .arg(window.frameGeometry().x())
                                .arg(window.frameGeometry().y())
                                .arg(window.frameGeometry().width())
                                .arg(window.frameGeometry().height())));
    }
};

int main(int argc, char** argv)
{
    // A 1,280 x 720 screen: the offscreen platform (as the other GUI tests run), configured.
    QTemporaryDir config;
    if (!config.isValid()) return 2;
    QFile screens(config.filePath("laptop.json"));
    if (!screens.open(QIODevice::WriteOnly)) return 2;
    screens.write(R"({"screens": [{"name": "laptop", "x": 0, "y": 0, "width": 1280, "height": 720,
                      "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]})");
    screens.close();
    qputenv("QT_QPA_PLATFORM", ("offscreen:configfile=" + screens.fileName()).toLocal8Bit());
    QApplication app(argc, argv);
    LayoutTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "layout_test.moc"
