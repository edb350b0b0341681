#pragma once

#include <QMainWindow>
#include <QMessageBox>
#include <QTimer>

#include <functional>
#include <memory>

#include "meko/import/import.hpp"
#include "meko/meshgen/meshgen.hpp"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QSplitter;
class QUndoView;

namespace meko::editor {

class AutosaveSession;
class Canvas;
class Document;
class ImportPanel;
class ImportSession;
class MeshPane;
class Preview;

// The editor's main window: the hull canvas, the mesh comparison panes, the undo history, the
// material, the live preview, and the file handling (projects, export, recent files, drag and
// drop, autosave and recovery, unsaved-changes prompts, window state).
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    // Asks the user a question: returns the button chosen among `buttons`. Replaceable for tests.
    using Prompter = std::function<QMessageBox::StandardButton(const QString& title, const QString& text,
                                                               QMessageBox::StandardButtons buttons)>;

    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Document* document() const { return mDocument; }
    Canvas* canvas() const { return mCanvas; }
    Preview* preview() const { return mPreview; }
    ImportPanel* importPanel() const { return mImportPanel; }
    const QList<MeshPane*>& panes() const { return mPanes; }
    void setPrompter(Prompter prompter) { mPrompter = std::move(prompter); }

    // Opens a .hull.json project (after asking about unsaved changes); false on error or cancel.
    bool openFile(const QString& path);
    // Imports an image (traced) or SVG file as a new, unsaved project (after asking about unsaved
    // changes): its largest shape becomes the hull, the file shows faded behind it, and the Import
    // dock retraces it; false with a message on bad input or cancel.
    bool importFile(const QString& path);
    // Saves to `path` (and remembers it); false with a message when the hull cannot be saved.
    bool saveTo(const QString& path);
    // Exports pane `index`'s mesh to `path` (.meko or .meko.json); false with a message on error.
    bool exportPane(int index, const QString& path);
    // Adds a comparison pane with `algorithm`; removes the last one (at least one stays).
    MeshPane* addPane(meshgen::Algorithm algorithm);
    void removeLastPane();
    // True when no pane has a mesh generation running or queued.
    bool meshesReady() const;
    // Asks whether to save unsaved changes; false when the user cancels.
    bool maybeSave();

    // The folder of every window's autosave copy and lock (the application data folder).
    static QString autosaveDirectory();
    // This window's autosave copy (its own: each window is an autosave session with a lock), and
    // how often it is written.
    QString autosavePath() const;
    void setAutosaveInterval(int milliseconds);
    // Writes the autosave copy now when there are unsaved, savable changes.
    void writeAutosave();
    // Offers to recover an autosave copy left by an editor that is no longer running (killed or
    // crashed: its lock is free or stale), newest first; true when one was loaded. An autosave
    // of an editor still running is never offered.
    bool recoverAutosave();
    // Restores the window geometry (unless it would not fit on a current screen), dock layout,
    // splitter sizes and view options saved on the last exit.
    void restoreWindowState();
    // Sizes the window to its default (at most 1600 x 1000, never larger than the screen's
    // available geometry) and centres it there.
    void fitToScreen();

public slots:
    void newProject();
    bool save();
    bool saveAs();
    void openDialog();
    void importDialog();
    void exportDialog(MeshPane* pane);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createDocks();
    void updateTitle();
    void updateStatus();
    // Shows the document's picture under the hull and its name and size in the status bar.
    void showTexture();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void refreshPreview();
    void saveWindowState();
    void removeDeadSettingsLock();
    void error(const QString& text);
    void retrace(const import::TraceOptions& options, const QString& setting);
    void endImport();

    Document* mDocument = nullptr;
    Canvas* mCanvas = nullptr;
    QSplitter* mCentralSplitter = nullptr;
    QSplitter* mPaneSplitter = nullptr;
    QList<MeshPane*> mPanes;
    Preview* mPreview = nullptr;
    QUndoView* mHistory = nullptr;
    ImportPanel* mImportPanel = nullptr;
    QDockWidget* mImportDock = nullptr;
    std::unique_ptr<ImportSession> mImport;
    QMenu* mRecentMenu = nullptr;
    QMenu* mViewMenu = nullptr;
    QLabel* mValidationLabel = nullptr;
    QLabel* mTextureLabel = nullptr;
    QLabel* mCursorLabel = nullptr;
    QTimer mAutosaveTimer;
    std::unique_ptr<AutosaveSession> mAutosave;
    Prompter mPrompter;
};

} // namespace meko::editor
