#pragma once

#include <QDateTime>
#include <QLockFile>
#include <QString>

#include <memory>
#include <vector>

namespace meko::editor {

// An autosave left by an editor session that is gone (it was killed or crashed), held locked by
// whoever found it until it is adopted or discarded, so that no other editor offers it meanwhile.
struct OrphanedAutosave {
    QString path;     // the autosaved project
    QString original; // the file the project was last opened from or saved to; empty when none
    QDateTime written;
    std::unique_ptr<QLockFile> lock;
};

// One editor window's autosave: a file of its own, `autosave-<id>.hull.json` in the directory, and
// a lock, `autosave-<id>.lock` (QLockFile: the process id, host and program), held while the
// session lives. Another editor's start offers only autosaves whose lock is free or stale (its
// process is dead), so an editor still running is never offered for recovery.
class AutosaveSession {
public:
    // Starts a session in `directory` (made when missing) and takes its lock.
    explicit AutosaveSession(const QString& directory);
    // Releases the lock; the autosave stays (only a save or a clean exit removes it).
    ~AutosaveSession();
    AutosaveSession(const AutosaveSession&) = delete;
    AutosaveSession& operator=(const AutosaveSession&) = delete;

    const QString& directory() const { return mDirectory; }
    const QString& path() const { return mPath; }
    bool isLocked() const { return mLock->isLocked(); }
    // Records beside the autosave which file the project belongs to (written only when it changes).
    void setOriginal(const QString& original);
    // Removes this session's autosave and its record (a save, a clean exit).
    void removeAutosave();

    // The autosaves in the directory whose session is gone, newest first, each locked by the
    // caller while it holds it. Also removes the stale locks of sessions that left no autosave.
    std::vector<OrphanedAutosave> orphans() const;
    // Makes `orphan` this session's autosave (moved, so a crash of this session keeps it too) and
    // releases its lock; false when it cannot be moved.
    bool adopt(OrphanedAutosave& orphan);
    // Removes an orphan's autosave, its record and its lock.
    static void discard(OrphanedAutosave& orphan);
    // True when a session other than this one (in this process or another) holds its lock.
    bool othersRunning() const;

private:
    QString mDirectory;
    QString mPath;
    QString mOriginalPath; // where setOriginal records the project's file
    std::unique_ptr<QLockFile> mLock;
    QString mOriginal;
    bool mOriginalWritten = false;
};

} // namespace meko::editor
