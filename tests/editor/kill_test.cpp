// The editor killed (SIGKILL) while it saves and while it autosaves: the project file is always a
// whole project, the old one or the new one, never cut short; and a new editor recovers the
// autosave the killed one left, so the document comes back.
//
// The child is this test program started again with --child: a real MainWindow that saves (or
// autosaves) a hull. Told by MEKO_KILL_AT (meko::faults, as meko-editor's main() reads it), it
// kills itself at a chosen point of its first write: before the temporary exists, in the middle of
// the temporary, after the temporary and before the rename, after the rename. What each point must
// leave is asserted exactly, whatever the machine's speed or load. One more child per mode writes
// in a loop and is killed from outside at a random moment: a smoke check that asserts only that
// the file is whole.
#include <QDir>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>

#include "document.hpp"
#include "main_window.hpp"
#include "meko/error.hpp"
#include "meko/faults/kill_point.hpp"
#include "mesh_pane.hpp"
#include "project_file.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

// Particles on the written hull: its file is several 4 KiB chunks, so a write has a middle.
constexpr int savedParticles = 400;
// The child's exit code when its write ended and no kill point fired.
constexpr int notKilled = 4;
// The smoke check's external kill lands this many milliseconds at most after the first write.
constexpr int smokeKillWindowMs = 40;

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

const std::vector<Vec2> oldHull = circle(40, 0.0);
const std::vector<Vec2> newHull = circle(savedParticles, 0.5);

meshgen::HullSource projectOf(const std::vector<Vec2>& points)
{
    meshgen::HullSource source;
    source.name = "kill";
    source.hull = points;
    return source;
}

// The same paths for parent and child: settings and the autosave copies live under `dir` (the
// application data folder is ~/.qttest/share in test mode).
void useTestPaths(const QString& dir)
{
    qputenv("HOME", QDir(dir).filePath("home").toLocal8Bit());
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

QString projectPath(const QString& dir)
{
    return QDir(dir).filePath("project.hull.json");
}

// The child: saves (mode "save") or autosaves (mode "autosave") the new hull once, or (`repeat`
// "loop") until it is killed, touching `ready` after its first write. Each window autosaves to a
// file of its own, so in mode "autosave" the child first autosaves the old hull (its process's
// first write), then the new one (the second, where the kill points are set).
int runChild(const QString& dir, const QString& mode, const QString& repeat)
{
    try {
        faults::kill_at_point_from_environment(); // as meko-editor's main() does
    } catch (const Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    useTestPaths(dir);
    MainWindow window;
    window.setPrompter(discard);
    for (MeshPane* pane : window.panes()) pane->setAlgorithm(meshgen::Algorithm::cdt);
    if (mode == "autosave") {
        window.document()->reset(projectOf(oldHull), true, QString());
        window.document()->markRecovered();
        window.writeAutosave();
    }
    window.document()->reset(projectOf(newHull), true, QString());
    window.document()->markRecovered(); // unsaved, so autosave writes it
    for (bool first = true;; first = false) {
        if (mode == "save") {
            if (!window.saveTo(projectPath(dir))) return 2;
        } else {
            window.writeAutosave();
            if (!QFileInfo::exists(window.autosavePath())) return 3;
        }
        if (repeat != "loop") return notKilled;
        if (first) QFile(QDir(dir).filePath("ready")).open(QIODevice::WriteOnly);
    }
}

// The hidden temporaries beside the files in `dir`.
QStringList temporariesIn(const QString& dir)
{
    return QDir(dir).entryList({".*.tmp"}, QDir::Files | QDir::Hidden);
}

void removeTemporaries(const QString& dir)
{
    for (const QString& name : temporariesIn(dir)) QFile::remove(QDir(dir).filePath(name));
}

// The hull in the project file at `path`, or nothing when it is not a whole project.
std::optional<std::vector<Vec2>> hullIn(const QString& path)
{
    try {
        return readProject(path).hull;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

// The one autosave copy in the application data folder (the killed child's).
QString onlyAutosave()
{
    const QDir dir(MainWindow::autosaveDirectory());
    const QStringList names = dir.entryList({"autosave*.hull.json"}, QDir::Files);
    return names.size() == 1 ? dir.filePath(names.front()) : QString();
}

} // namespace

class KillTest : public QObject {
    Q_OBJECT

    QTemporaryDir mDir;

    // Runs the child in `mode`; with `killPoint` it kills itself there in its first write, without
    // it the child loops and is killed from outside a random moment after its first write.
    void runKilledChild(const QString& mode, const QString& killPoint)
    {
        QFile::remove(mDir.filePath("ready"));
        QProcess child;
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.remove(faults::kill_point_variable);
        // In mode "autosave" the child's second write is the one killed (see runChild).
        if (!killPoint.isEmpty())
            environment.insert(faults::kill_point_variable,
                               mode == "autosave" ? killPoint + "@2" : killPoint);
        child.setProcessEnvironment(environment);
        const QString repeat = killPoint.isEmpty() ? "loop" : "once";
        child.start(QCoreApplication::applicationFilePath(), {"--child", mDir.path(), mode, repeat});
        QVERIFY(child.waitForStarted(-1));
        if (killPoint.isEmpty()) killAfterFirstWrite(child);
        QVERIFY(child.waitForFinished(-1));
        QVERIFY2(
            child.exitStatus() == QProcess::CrashExit,
            qPrintable(QString("the child exited with %1 instead of being killed").arg(child.exitCode())));
        QCOMPARE(child.exitCode(), SIGKILL);
    }

    // Waits (for a state, not a time) until the looping child has written once, then kills it
    // after a random delay.
    void killAfterFirstWrite(QProcess& child)
    {
        while (!QFileInfo::exists(mDir.filePath("ready"))) {
            QVERIFY2(child.state() == QProcess::Running, "the child ended before its first write");
            QThread::msleep(2);
        }
        std::mt19937 random{std::random_device{}()};
        QThread::msleep(std::uniform_int_distribution<unsigned long>(0, smokeKillWindowMs)(random));
        ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    }

    // The file at `path` and its folder after a kill at `point`.
    static void checkLeft(const QString& path, const faults::KillPointInfo& point)
    {
        const QString name = QString::fromUtf8(point.name.data(), static_cast<qsizetype>(point.name.size()));
        const auto hull = hullIn(path);
        QVERIFY2(hull, qPrintable(QString("%1 is not a whole project after a kill at %2").arg(path, name)));
        QVERIFY2(*hull == (point.replaced ? newHull : oldHull),
                 qPrintable(QString("%1 holds the %2 hull after a kill at %3")
                                .arg(path, point.replaced ? "old" : "new", name)));
        const QString folder = QFileInfo(path).absolutePath();
        const QStringList temporaries = temporariesIn(folder);
        QCOMPARE(temporaries.size(), point.temporary == faults::TemporaryLeft::none ? 0 : 1);
        if (point.temporary == faults::TemporaryLeft::none) return;
        const QString temporary = QDir(folder).filePath(temporaries.front());
        const qint64 size = QFileInfo(temporary).size();
        if (point.temporary == faults::TemporaryLeft::cut) {
            QVERIFY2(size > 0 && size % static_cast<qint64>(atomic_write_chunk) == 0,
                     qPrintable(QString("the cut temporary has %1 bytes").arg(size)));
            QVERIFY2(!hullIn(temporary), "the temporary cut mid-write reads as a whole project");
        } else {
            QVERIFY2(hullIn(temporary) == newHull,
                     "the temporary before the rename is not the whole new project");
        }
    }

    // A new editor in this process finds the autosave and brings back `expected`, unsaved.
    static void checkRecovered(const std::vector<Vec2>& expected)
    {
        MainWindow recovered;
        for (MeshPane* pane : recovered.panes()) pane->setAlgorithm(meshgen::Algorithm::cdt);
        recovered.setPrompter(
            [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Yes; });
        QVERIFY(recovered.recoverAutosave());
        QVERIFY(recovered.document()->points() == expected);
        QVERIFY(recovered.document()->isDirty());
        recovered.setPrompter(discard);
        QVERIFY(recovered.close());
        QCOMPARE(onlyAutosave(), QString()); // recovered, then gone with the clean exit
    }

    // Kills the child in `mode` at each point of its write, the file it writes holding the old hull
    // before each (in mode "save" written here at `path`; in mode "autosave" the child's own
    // autosave, found after the kill); then once from outside, at a random moment.
    void killAtEveryPoint(const QString& mode, QString path)
    {
        const bool autosave = mode == "autosave";
        const QString folder = autosave ? MainWindow::autosaveDirectory() : QFileInfo(path).absolutePath();
        for (const faults::KillPointInfo& point : faults::kill_points) {
            QDir().mkpath(folder);
            if (!autosave) writeProject(projectOf(oldHull), path);
            removeTemporaries(folder);
            runKilledChild(mode,
                           QString::fromUtf8(point.name.data(), static_cast<qsizetype>(point.name.size())));
            if (QTest::currentTestFailed()) return;
            if (autosave) path = onlyAutosave();
            QVERIFY2(!path.isEmpty(), "the killed child left no autosave, or more than one");
            checkLeft(path, point);
            if (QTest::currentTestFailed()) return;
            if (mode == "autosave") checkRecovered(point.replaced ? newHull : oldHull);
            if (QTest::currentTestFailed()) return;
        }
        if (!autosave) writeProject(projectOf(oldHull), path);
        runKilledChild(mode, QString());
        if (QTest::currentTestFailed()) return;
        // The kill may land while the child's Qt writes its settings (the recent files) and leave
        // their lock file empty: the editor's next start removes it (no other editor runs), or this
        // process's next settings write would wait 30 s for it.
        if (autosave) path = onlyAutosave();
        QVERIFY2(!path.isEmpty(), "the killed child left no autosave, or more than one");
        const auto hull = hullIn(path);
        QVERIFY2(hull && (*hull == oldHull || *hull == newHull), "an external kill left a cut project");
        if (mode == "autosave") checkRecovered(*hull);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(mDir.isValid());
        useTestPaths(mDir.path());
    }

    void killedSaveLeavesTheOldOrTheNewProject() { killAtEveryPoint("save", projectPath(mDir.path())); }

    void killedAutosaveIsWholeAndRecovered() { killAtEveryPoint("autosave", QString()); }

    // A kill point that is not one: meko-editor says so in one line and exits 2, before it opens.
    void badKillPointIsRefused()
    {
        QProcess child;
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert(faults::kill_point_variable, "mid-rename");
        child.setProcessEnvironment(environment);
        child.start(MEKO_EDITOR, {"--help"});
        QVERIFY(child.waitForFinished(-1));
        QCOMPARE(child.exitStatus(), QProcess::NormalExit);
        QCOMPARE(child.exitCode(), 2);
        const QString error = QString::fromUtf8(child.readAllStandardError());
        QVERIFY2(
            error.startsWith("meko-editor: MEKO_KILL_AT: 'mid-rename': expected one of before-temporary"),
            qPrintable(error));
        QCOMPARE(error.count('\n'), 1);
    }
};

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    if (argc == 5 && QString(argv[1]) == "--child") return runChild(argv[2], argv[3], argv[4]);
    KillTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "kill_test.moc"
