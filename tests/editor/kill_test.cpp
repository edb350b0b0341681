// The editor killed for real (SIGKILL) while it saves and while it autosaves: the project file is
// always a whole project, the old one or the new one, never cut short; and a new editor process
// recovers the autosave the killed one left, so the document comes back.
//
// The child is this test program started again with --child: a real MainWindow that saves (or
// autosaves) a large hull in a loop until it is killed. The parent kills it at several delays
// after its first write.
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "document.hpp"
#include "main_window.hpp"
#include "mesh_pane.hpp"
#include "project_file.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

// Particles on the saved hull: enough that a write takes long enough for kills to land inside it.
constexpr int savedParticles = 6000;
// Kills per mode, at delays of 1..kills times `killStepMs` after the child's first write.
constexpr int kills = 8;
constexpr int killStepMs = 4;
// Longest wait for the child's first write (the ASan build is slow to start).
constexpr int readyTimeoutMs = 120000;

// A circle of `count` particles, counter-clockwise, whose first particle is moved out by `bump`.
std::vector<Vec2> circle(int count, double bump)
{
    std::vector<Vec2> points;
    for (int k = 0; k < count; ++k) {
        const double a = 2.0 * std::numbers::pi * k / count;
        const double r = k == 0 ? 1.0 + bump : 1.0;
        points.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return points;
}

meshgen::HullSource projectOf(const std::vector<Vec2>& points)
{
    meshgen::HullSource source;
    source.name = "kill";
    source.hull = points;
    return source;
}

// The same paths for parent and child: settings and the autosave copy live under `dir`.
void useTestPaths(const QString& dir)
{
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, QDir(dir).filePath("settings"));
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, QDir(dir).filePath("settings"));
    QCoreApplication::setOrganizationName("meko-test");
    QCoreApplication::setApplicationName("meko-editor-kill-test");
}

QMessageBox::StandardButton discard(const QString&, const QString&, QMessageBox::StandardButtons)
{
    return QMessageBox::Discard;
}

// The child: saves (mode "save") or autosaves (mode "autosave") the large hull until killed,
// touching `ready` after its first write.
int runChild(const QString& dir, const QString& mode)
{
    useTestPaths(dir);
    MainWindow window;
    window.setPrompter(discard);
    for (MeshPane* pane : window.panes()) pane->setAlgorithm(meshgen::Algorithm::cdt);
    window.document()->reset(projectOf(circle(savedParticles, 0.5)), true, QString());
    window.document()->markRecovered(); // unsaved, so autosave writes it
    const QString project = QDir(dir).filePath("project.hull.json");
    const QString ready = QDir(dir).filePath("ready");
    for (bool first = true;; first = false) {
        if (mode == "save") {
            if (!window.saveTo(project)) return 2;
        } else {
            window.writeAutosave();
            if (!QFileInfo::exists(MainWindow::autosavePath())) return 3;
        }
        if (first) QFile(ready).open(QIODevice::WriteOnly);
    }
}

// Hidden temporaries a killed writer left beside the files in `dir`.
int temporariesIn(const QString& dir)
{
    return static_cast<int>(QDir(dir).entryList({".*.tmp"}, QDir::Files | QDir::Hidden).size());
}

} // namespace

class KillTest : public QObject {
    Q_OBJECT

    QTemporaryDir mDir;

    // Starts the child in `mode` and waits for its first write; then kills it `delayMs` later or,
    // with `delayMs` < 0, as soon as a write creates its temporary in `watched` (an inotify event),
    // so that the kill lands inside the write.
    void startAndKill(const QString& mode, int delayMs, const QString& watched)
    {
        QFile::remove(mDir.filePath("ready"));
        QProcess child;
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(QCoreApplication::applicationFilePath(), {"--child", mDir.path(), mode});
        QVERIFY(child.waitForStarted());
        QElapsedTimer clock;
        clock.start();
        while (!QFileInfo::exists(mDir.filePath("ready"))) {
            QVERIFY2(child.state() == QProcess::Running, "the child ended before its first write");
            QVERIFY2(clock.elapsed() < readyTimeoutMs, "the child did not write in time");
            QThread::msleep(2);
        }
        if (delayMs >= 0) {
            QThread::msleep(static_cast<unsigned long>(delayMs));
        } else {
            QVERIFY2(awaitTemporary(watched), "no write created a temporary");
        }
        ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
        QVERIFY(child.waitForFinished());
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    }

    // Blocks until a file named like a temporary is created in `folder` (10 s at most).
    static bool awaitTemporary(const QString& folder)
    {
        const int watch = ::inotify_init1(IN_CLOEXEC);
        if (watch < 0) return false;
        bool seen = false;
        if (::inotify_add_watch(watch, QFile::encodeName(folder).constData(), IN_CREATE) >= 0) {
            alignas(inotify_event) char buffer[4096];
            pollfd ready{watch, POLLIN, 0};
            while (!seen && ::poll(&ready, 1, 10000) > 0) {
                const ssize_t length = ::read(watch, buffer, sizeof buffer);
                for (ssize_t at = 0; at < length;) {
                    const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
                    if (event->len > 0 && QString(event->name).endsWith(".tmp")) seen = true;
                    at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
                }
            }
        }
        ::close(watch);
        return seen;
    }

    // Kills the child in `mode` `kills` times, half at fixed delays and half inside a write; after
    // each, the file at `path` must be one of `written`. Returns the kills that left a temporary.
    int killRepeatedly(const QString& mode, const QString& path,
                       const std::vector<std::vector<Vec2>>& written)
    {
        const QString folder = QFileInfo(path).absolutePath();
        int midWrite = 0;
        for (int k = 1; k <= kills; ++k) {
            const int before = temporariesIn(folder);
            startAndKill(mode, k % 2 == 1 ? k * killStepMs : -1, folder);
            if (QTest::currentTestFailed()) return midWrite;
            if (!isWhole(path, written)) {
                QTest::qFail(qPrintable(QString("kill %1 left %2 cut short").arg(k).arg(path)), __FILE__,
                             __LINE__);
                return midWrite;
            }
            if (temporariesIn(folder) > before) ++midWrite;
        }
        std::printf("%s: %d of %d kills landed while a temporary was being written\n", qPrintable(mode),
                    midWrite, kills);
        return midWrite;
    }

    // The project at `path` is whole: exactly one of the hulls that were written there.
    static bool isWhole(const QString& path, const std::vector<std::vector<Vec2>>& written)
    {
        try {
            const meshgen::HullSource read = readProject(path);
            for (const std::vector<Vec2>& hull : written)
                if (read.hull == hull) return true;
            return false;
        } catch (const std::exception&) {
            return false;
        }
    }

private slots:
    void initTestCase()
    {
        QVERIFY(mDir.isValid());
        useTestPaths(mDir.path());
    }

    void killedSaveLeavesTheOldOrTheNewProject()
    {
        const QString project = mDir.filePath("project.hull.json");
        const std::vector<Vec2> old = circle(40, 0.0);
        writeProject(projectOf(old), project);
        const int midWrite = killRepeatedly("save", project, {old, circle(savedParticles, 0.5)});
        if (QTest::currentTestFailed()) return;
        QVERIFY2(midWrite > 0, "no kill landed inside a write: the test would not see a cut file");
    }

    void killedAutosaveIsWholeAndRecovered()
    {
        QFile::remove(MainWindow::autosavePath());
        const std::vector<std::vector<Vec2>> written{circle(savedParticles, 0.5)};
        const int midWrite = killRepeatedly("autosave", MainWindow::autosavePath(), written);
        if (QTest::currentTestFailed()) return;
        QVERIFY2(midWrite > 0, "no kill landed inside a write: the test would not see a cut file");

        // A new editor process finds the copy the killed one left and brings the document back.
        MainWindow recovered;
        for (MeshPane* pane : recovered.panes()) pane->setAlgorithm(meshgen::Algorithm::cdt);
        recovered.setPrompter(
            [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Yes; });
        QVERIFY(recovered.recoverAutosave());
        QVERIFY(recovered.document()->points() == written.front());
        QVERIFY(recovered.document()->isDirty());
        recovered.setPrompter(discard);
        QVERIFY(recovered.close());
    }
};

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    if (argc == 4 && QString(argv[1]) == "--child") return runChild(argv[2], argv[3]);
    KillTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "kill_test.moc"
