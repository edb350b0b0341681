#include "autosave_session.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QUuid>

namespace meko::editor {
namespace {

const QString autosaveSuffix = QStringLiteral(".hull.json");
const QString lockSuffix = QStringLiteral(".lock");
const QString originalSuffix = QStringLiteral(".original");

// Qt's own stale time: a lock file without contents older than this is a writer killed between
// creating and filling it (QLockFile writes them one after the other).
constexpr qint64 emptyLockStaleMs = 30000;

// "dir/autosave-<id>" of "dir/autosave-<id>.hull.json" (also the single autosave.hull.json of
// earlier editors, which has no lock).
QString stemOf(const QString& autosave)
{
    return autosave.left(autosave.size() - autosaveSuffix.size());
}

// Takes the lock at `path` when no live process holds it: free, or stale because the process that
// holds it is dead (QLockFile compares its process id, and on Linux its program). A lock's age
// alone never makes it stale: a session may live for days.
std::unique_ptr<QLockFile> claim(const QString& path)
{
    auto lock = std::make_unique<QLockFile>(path);
    lock->setStaleLockTime(0);
    if (lock->tryLock(0)) return lock;
    if (lock->error() != QLockFile::LockFailedError) return nullptr;
    qint64 pid = 0;
    QString host;
    QString program;
    const QFileInfo info(path);
    if (!lock->getLockInfo(&pid, &host, &program) && info.size() == 0 &&
        info.lastModified().msecsTo(QDateTime::currentDateTime()) > emptyLockStaleMs) {
        lock->removeStaleLockFile();
        if (lock->tryLock(0)) return lock;
    }
    return nullptr;
}

QString readOriginal(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(file.readAll());
}

} // namespace

AutosaveSession::AutosaveSession(const QString& directory) : mDirectory(directory)
{
    QDir().mkpath(mDirectory);
    const QString stem =
        QDir(mDirectory).filePath("autosave-" + QUuid::createUuid().toString(QUuid::WithoutBraces));
    mPath = stem + autosaveSuffix;
    mOriginalPath = stem + originalSuffix;
    mLock = std::make_unique<QLockFile>(stem + lockSuffix);
    mLock->setStaleLockTime(0);
    mLock->tryLock(0); // a fresh name: free unless the directory is not writable
}

AutosaveSession::~AutosaveSession() = default;

void AutosaveSession::setOriginal(const QString& original)
{
    if (mOriginalWritten && original == mOriginal) return;
    QSaveFile file(mOriginalPath);
    if (!file.open(QIODevice::WriteOnly)) return;
    file.write(original.toUtf8());
    if (!file.commit()) return;
    mOriginal = original;
    mOriginalWritten = true;
}

void AutosaveSession::removeAutosave()
{
    QFile::remove(mPath);
    QFile::remove(mOriginalPath);
    mOriginalWritten = false;
}

std::vector<OrphanedAutosave> AutosaveSession::orphans() const
{
    const QDir dir(mDirectory);
    // Stale locks of sessions that never autosaved (or whose autosave went): nothing to offer.
    for (const QString& name : dir.entryList({"autosave*" + lockSuffix}, QDir::Files | QDir::Hidden)) {
        const QString lockPath = dir.filePath(name);
        if (lockPath == mLock->fileName()) continue;
        const QString stem = lockPath.left(lockPath.size() - lockSuffix.size());
        if (QFileInfo::exists(stem + autosaveSuffix)) continue;
        if (std::unique_ptr<QLockFile> lock = claim(lockPath)) {
            QFile::remove(stem + originalSuffix);
            lock->unlock(); // removes it
        }
    }
    std::vector<OrphanedAutosave> found;
    for (const QFileInfo& file : dir.entryInfoList({"autosave*" + autosaveSuffix}, QDir::Files, QDir::Time)) {
        const QString path = file.absoluteFilePath();
        if (path == QFileInfo(mPath).absoluteFilePath()) continue;
        std::unique_ptr<QLockFile> lock = claim(stemOf(path) + lockSuffix);
        if (!lock) continue; // its editor is still running
        found.push_back(
            {path, readOriginal(stemOf(path) + originalSuffix), file.lastModified(), std::move(lock)});
    }
    return found;
}

bool AutosaveSession::adopt(OrphanedAutosave& orphan)
{
    QFile::remove(mPath);
    if (!QFile::rename(orphan.path, mPath)) return false;
    setOriginal(orphan.original);
    QFile::remove(stemOf(orphan.path) + originalSuffix);
    orphan.lock.reset(); // unlocks: removes the orphan's lock file
    return true;
}

void AutosaveSession::discard(OrphanedAutosave& orphan)
{
    QFile::remove(orphan.path);
    QFile::remove(stemOf(orphan.path) + originalSuffix);
    orphan.lock.reset();
}

bool AutosaveSession::othersRunning() const
{
    const QDir dir(mDirectory);
    for (const QString& name : dir.entryList({"autosave*" + lockSuffix}, QDir::Files | QDir::Hidden)) {
        const QString lockPath = dir.filePath(name);
        if (lockPath == mLock->fileName()) continue;
        if (!claim(lockPath)) return true;
        // Claimed: its session was gone. The claim is dropped here, which removes the stale lock;
        // an autosave it left stays an orphan (an autosave without a lock is free).
    }
    return false;
}

} // namespace meko::editor
