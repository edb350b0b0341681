// Autosave recovery is offered only for a document whose editor is no longer running: each window
// autosaves to a file of its own beside a lock (QLockFile) it holds while it lives. Checked with a
// second window in this process and with a second editor process, running and then killed.
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>

#include <signal.h>

#include "document.hpp"
#include "main_window.hpp"
#include "mesh_pane.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

// A child that is never killed still ends, so that a failed test leaves no process behind (ms).
constexpr int childLifetimeMs = 300000;

const std::vector<Vec2> childHull{{0, 0}, {3, 0}, {3, 1}, {0, 1}};
const std::vector<Vec2> windowHull{{0, 0}, {1, 0}, {0, 1}};

// The same paths for parent and child, under `dir` (the application data folder is
// ~/.qttest/share in test mode).
void useTestPaths(const QString& dir)
{
    qputenv("HOME", QDir(dir).filePath("home").toLocal8Bit());
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, QDir(dir).filePath("settings"));
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, QDir(dir).filePath("settings"));
    QCoreApplication::setOrganizationName("meko-test");
    QCoreApplication::setApplicationName("meko-editor-session-test");
}

QMessageBox::StandardButton discard(const QString&, const QString&, QMessageBox::StandardButtons)
{
    return QMessageBox::Discard;
}

// Gives `window` unsaved changes of `hull` and autosaves them.
void editAndAutosave(MainWindow& window, const std::vector<Vec2>& hull)
{
    for (MeshPane* pane : window.panes()) pane->setAlgorithm(meshgen::Algorithm::cdt);
    meshgen::HullSource source;
    source.name = "session";
    source.hull = hull;
    window.document()->reset(source, true, QString());
    window.document()->markRecovered(); // unsaved
    window.writeAutosave();
}

// The child: an editor with an autosaved, unsaved project that keeps running (until killed).
int runChild(const QString& dir)
{
    useTestPaths(dir);
    MainWindow window;
    window.setPrompter(discard);
    editAndAutosave(window, childHull);
    if (!QFileInfo::exists(window.autosavePath())) return 3;
    QFile(QDir(dir).filePath("ready")).open(QIODevice::WriteOnly);
    QTimer::singleShot(childLifetimeMs, qApp, &QCoreApplication::quit);
    return QApplication::exec();
}

QStringList filesIn(const QString& dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Hidden);
}

} // namespace

class SessionTest : public QObject {
    Q_OBJECT

    QTemporaryDir mDir;

    // A new window that records the questions it is asked and answers Yes to recovery.
    struct Starter {
        QStringList questions;
        std::unique_ptr<MainWindow> window = std::make_unique<MainWindow>();
        Starter()
        {
            window->setPrompter([this](const QString&, const QString& text, QMessageBox::StandardButtons b) {
                questions << text;
                return b & QMessageBox::Yes ? QMessageBox::Yes : QMessageBox::Discard;
            });
        }
    };

    // Waits (for a state, not a time) until the child has autosaved.
    void waitForChild(QProcess& child)
    {
        while (!QFileInfo::exists(mDir.filePath("ready"))) {
            QVERIFY2(child.state() == QProcess::Running, "the child ended before it autosaved");
            QThread::msleep(5);
        }
    }

private slots:
    void initTestCase()
    {
        QVERIFY(mDir.isValid());
        useTestPaths(mDir.path());
    }

    void init() { QDir(MainWindow::autosaveDirectory()).removeRecursively(); }

    // A second window of this process beside one with an autosave: nothing to recover; once the
    // first is gone without a clean exit (its lock released, as a crash releases it), it is offered.
    void secondWindowBesideARunningOneOffersNothing()
    {
        auto first = std::make_unique<MainWindow>();
        first->setPrompter(discard);
        editAndAutosave(*first, windowHull);
        const QString autosave = first->autosavePath();
        QVERIFY(QFileInfo::exists(autosave));
        {
            Starter second;
            QVERIFY(!second.window->recoverAutosave());
            QCOMPARE(second.questions, QStringList());
            QVERIFY(QFileInfo::exists(autosave));
        }
        first.reset(); // no closeEvent: a crash
        QVERIFY(QFileInfo::exists(autosave));
        Starter third;
        QVERIFY(third.window->recoverAutosave());
        QCOMPARE(third.questions.size(), 1);
        QVERIFY(third.window->document()->points() == windowHull);
        QVERIFY(third.window->document()->isDirty());
    }

    // The faithful case: another editor process runs with an autosaved project. An editor started
    // beside it offers no recovery and leaves its files alone; once it is killed (its lock is
    // stale: its process is dead), an editor started then offers it and brings the project back.
    void editorBesideARunningProcessOffersNothingUntilItIsKilled()
    {
        QFile::remove(mDir.filePath("ready"));
        QProcess child;
        child.setProcessChannelMode(QProcess::ForwardedChannels);
        child.start(QCoreApplication::applicationFilePath(), {"--child", mDir.path()});
        QVERIFY(child.waitForStarted(-1));
        waitForChild(child);
        if (QTest::currentTestFailed()) return;
        const QStringList childFiles = filesIn(MainWindow::autosaveDirectory());
        QCOMPARE(childFiles.filter(".hull.json").size(), 1);
        QCOMPARE(childFiles.filter(".lock").size(), 1);

        // An empty settings lock (as a writer killed mid-lock leaves it) is not touched while
        // another editor runs: that editor may be writing the settings.
        const QString settingsLock = QSettings().fileName() + ".lock";
        QDir().mkpath(QFileInfo(settingsLock).absolutePath());
        QFile(settingsLock).open(QIODevice::WriteOnly);
        {
            Starter beside;
            QVERIFY(!beside.window->recoverAutosave());
            QCOMPARE(beside.questions, QStringList());
            QVERIFY(QFileInfo::exists(settingsLock));
            QFile::remove(settingsLock);
            beside.window->setPrompter(discard);
            QVERIFY(beside.window->close());
        }
        QCOMPARE(filesIn(MainWindow::autosaveDirectory()), childFiles);

        ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
        QVERIFY(child.waitForFinished(-1));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        Starter after;
        QVERIFY(after.window->recoverAutosave());
        QCOMPARE(after.questions.size(), 1);
        QVERIFY(after.window->document()->points() == childHull);
        QVERIFY(after.window->document()->isDirty());
        // Adopted: the killed editor's autosave and lock are gone, the project is this window's
        // autosave now, and a clean exit leaves nothing.
        QVERIFY(QFileInfo::exists(after.window->autosavePath()));
        after.window->setPrompter(discard);
        QVERIFY(after.window->close());
        after.window.reset();
        QCOMPARE(filesIn(MainWindow::autosaveDirectory()), QStringList());
    }

    // A clean exit removes the window's autosave and lock: nothing is offered next time.
    void cleanExitLeavesNothing()
    {
        {
            MainWindow window;
            window.setPrompter(discard);
            editAndAutosave(window, windowHull);
            QVERIFY(QFileInfo::exists(window.autosavePath()));
            QVERIFY(window.close());
        }
        QCOMPARE(filesIn(MainWindow::autosaveDirectory()), QStringList());
        Starter next;
        QVERIFY(!next.window->recoverAutosave());
        QCOMPARE(next.questions, QStringList());
    }

    // An empty settings lock left by a killed editor, with no other editor running, is removed at
    // start: the first settings write does not wait Qt's 30 s for it to go stale.
    void deadSettingsLockDoesNotDelayTheNextStart()
    {
        const QString settingsLock = QSettings().fileName() + ".lock";
        QDir().mkpath(QFileInfo(settingsLock).absolutePath());
        QVERIFY(QFile(settingsLock).open(QIODevice::WriteOnly));
        Starter next;
        QElapsedTimer clock;
        clock.start();
        QVERIFY(!next.window->recoverAutosave());
        QSettings().setValue("session-test/written", true);
        QCOMPARE(QSettings().status(), QSettings::NoError);
        QVERIFY2(clock.elapsed() < 10000, qPrintable(QString("took %1 ms").arg(clock.elapsed())));
        QVERIFY(!QFileInfo::exists(settingsLock));
    }
};

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    if (argc == 3 && QString(argv[1]) == "--child") return runChild(argv[2]);
    SessionTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "session_test.moc"
