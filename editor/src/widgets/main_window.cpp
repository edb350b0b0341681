#include "main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoView>

#include <algorithm>
#include <exception>

#include "autosave_session.hpp"
#include "canvas.hpp"
#include "document.hpp"
#include "import_panel.hpp"
#include "import_session.hpp"
#include "material_panel.hpp"
#include "mesh_pane.hpp"
#include "mesh_view.hpp"
#include "preview.hpp"
#include "project_file.hpp"
#include "retracehull.hpp"

namespace meko::editor {
namespace {

constexpr int maxRecentFiles = 8;
constexpr int defaultAutosaveMs = 30000;
// The window's size when the screen has room for it.
constexpr QSize preferredSize(1600, 1000);
// Room left around the window for its frame, which is not known before it is shown.
constexpr QSize frameRoom(16, 48);
// The version of the saved dock layout: a layout saved by an older editor is not restored.
constexpr int layoutVersion = 1;

// A panel in a scroll area: a dock may be shorter than the panel, and never makes the window taller.
QScrollArea* scrolled(QWidget* panel)
{
    auto* area = new QScrollArea;
    area->setWidget(panel);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    return area;
}

// True when `rect` lies inside the available geometry of one of the screens.
bool fitsOnAScreen(const QRect& rect)
{
    for (const QScreen* screen : QGuiApplication::screens())
        if (screen->availableGeometry().contains(rect)) return true;
    return false;
}

QMessageBox::StandardButton askWithDialog(QWidget* parent, const QString& title, const QString& text,
                                          QMessageBox::StandardButtons buttons)
{
    return QMessageBox::question(parent, title, text, buttons);
}

QString localFile(const QMimeData* mime)
{
    for (const QUrl& url : mime->urls())
        if (url.isLocalFile() && (isProjectFile(url.toLocalFile()) || isImportFile(url.toLocalFile())))
            return url.toLocalFile();
    return {};
}

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    mPrompter = [this](const QString& title, const QString& text, QMessageBox::StandardButtons buttons) {
        return askWithDialog(this, title, text, buttons);
    };
    setObjectName("MainWindow");
    setAcceptDrops(true);
    mDocument = new Document(this);
    mCanvas = new Canvas(mDocument);

    // The canvas and the panes share the centre in splitters: the canvas 40 %, the panes the rest
    // evenly, so with two panes the canvas is the widest.
    mPaneSplitter = new QSplitter(Qt::Horizontal);
    mPaneSplitter->setObjectName("paneSplitter");
    mPaneSplitter->setChildrenCollapsible(false);
    mCentralSplitter = new QSplitter(Qt::Horizontal);
    mCentralSplitter->setObjectName("centralSplitter");
    mCentralSplitter->setChildrenCollapsible(false);
    mCentralSplitter->addWidget(mCanvas);
    mCentralSplitter->addWidget(mPaneSplitter);
    mCentralSplitter->setStretchFactor(0, 2);
    mCentralSplitter->setStretchFactor(1, 3);
    mCentralSplitter->setSizes({400, 600});
    setCentralWidget(mCentralSplitter);

    createDocks();
    createActions();
    addPane(meshgen::Algorithm::greedy);
    addPane(meshgen::Algorithm::cdt);

    mValidationLabel = new QLabel;
    mCursorLabel = new QLabel;
    statusBar()->addWidget(mValidationLabel, 1);
    mTextureLabel = new QLabel;
    mTextureLabel->setObjectName("textureLabel");
    statusBar()->addPermanentWidget(mTextureLabel);
    statusBar()->addPermanentWidget(mCursorLabel);
    connect(mCanvas, &Canvas::cursorMoved, this, [this](double x, double y) {
        mCursorLabel->setText(QStringLiteral("x %1  y %2").arg(x, 0, 'f', 3).arg(y, 0, 'f', 3));
    });
    connect(mDocument, &Document::hullChanged, this, &MainWindow::updateStatus);
    connect(mDocument, &Document::textureChanged, this, &MainWindow::showTexture);
    connect(mDocument, &Document::dirtyChanged, this, &MainWindow::updateTitle);
    connect(mDocument, &Document::filePathChanged, this, &MainWindow::updateTitle);

    mAutosave = std::make_unique<AutosaveSession>(autosaveDirectory());
    mAutosaveTimer.setInterval(defaultAutosaveMs);
    connect(&mAutosaveTimer, &QTimer::timeout, this, &MainWindow::writeAutosave);
    mAutosaveTimer.start();

    fitToScreen();
    updateTitle();
    updateStatus();
}

MainWindow::~MainWindow()
{
    // Child widgets outlive this body; the document must not signal into a half-destroyed window.
    mDocument->blockSignals(true);
}

void MainWindow::createDocks()
{
    auto* historyDock = new QDockWidget(tr("History"), this);
    historyDock->setObjectName("HistoryDock");
    mHistory = new QUndoView(mDocument->undoStack());
    mHistory->setEmptyLabel(tr("<empty>"));
    historyDock->setWidget(mHistory);
    addDockWidget(Qt::LeftDockWidgetArea, historyDock);

    auto* materialDock = new QDockWidget(tr("Material"), this);
    materialDock->setObjectName("MaterialDock");
    materialDock->setWidget(scrolled(new MaterialPanel(mDocument)));
    addDockWidget(Qt::LeftDockWidgetArea, materialDock);

    mImportDock = new QDockWidget(tr("Import"), this);
    mImportDock->setObjectName("ImportDock");
    mImportPanel = new ImportPanel;
    mImportDock->setWidget(scrolled(mImportPanel));
    addDockWidget(Qt::LeftDockWidgetArea, mImportDock);
    tabifyDockWidget(materialDock, mImportDock);
    materialDock->raise();
    connect(mImportPanel, &ImportPanel::retraceRequested, this, &MainWindow::retrace);
    connect(mImportPanel, &ImportPanel::underlayToggled, mCanvas, &Canvas::setUnderlayShown);

    auto* previewDock = new QDockWidget(tr("Preview"), this);
    previewDock->setObjectName("PreviewDock");
    mPreview = new Preview;
    previewDock->setWidget(mPreview);
    // The left docks take the whole height; the preview spans the canvas and the panes only.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    addDockWidget(Qt::BottomDockWidgetArea, previewDock);
    resizeDocks({previewDock}, {230}, Qt::Vertical);
    resizeDocks({historyDock}, {275}, Qt::Horizontal);
    resizeDocks({historyDock, materialDock}, {150, 350}, Qt::Vertical);
}

void MainWindow::createActions()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newProject);
    file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::openDialog);
    mRecentMenu = file->addMenu(tr("Open &Recent"));
    file->addAction(tr("&Import Image/SVG…"), QKeySequence(tr("Ctrl+I")), this, &MainWindow::importDialog)
        ->setObjectName("importAction");
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
    file->addAction(tr("&Export First Pane…"), QKeySequence(tr("Ctrl+E")), this, [this] {
        if (!mPanes.isEmpty()) exportDialog(mPanes.front());
    });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    rebuildRecentMenu();

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = mDocument->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = mDocument->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence::Redo});
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("&Delete Vertex"), mCanvas, &Canvas::deleteSelectedVertex);
    edit->addAction(tr("&Close / Open Hull"), mCanvas, &Canvas::toggleClosed);

    mViewMenu = menuBar()->addMenu(tr("&View"));
    mViewMenu->addAction(tr("&Fit to View"), QKeySequence(tr("Ctrl+0")), mCanvas, &Canvas::fitToView);
    QAction* snap = mViewMenu->addAction(tr("&Snap to Grid"));
    snap->setCheckable(true);
    snap->setChecked(mCanvas->snapToGrid());
    snap->setObjectName("snapAction");
    connect(snap, &QAction::toggled, mCanvas, &Canvas::setSnapToGrid);
    QAction* grid = mViewMenu->addAction(tr("Show &Grid"));
    grid->setCheckable(true);
    grid->setChecked(mCanvas->showGrid());
    grid->setObjectName("gridAction");
    connect(grid, &QAction::toggled, mCanvas, &Canvas::setShowGrid);
    mViewMenu->addSeparator();
    mViewMenu->addAction(tr("&Add Pane"), this, [this] { addPane(meshgen::Algorithm::refined); });
    mViewMenu->addAction(tr("&Remove Pane"), this, &MainWindow::removeLastPane);
    mViewMenu->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>()) mViewMenu->addAction(dock->toggleViewAction());

    QMenu* simulate = menuBar()->addMenu(tr("&Simulate"));
    simulate->addAction(tr("&Play"), QKeySequence(tr("Ctrl+P")), mPreview, &Preview::play);
    simulate->addAction(tr("P&ause"), mPreview, &Preview::pause);
    simulate->addAction(tr("&Step"), mPreview, &Preview::stepOnce);
    simulate->addAction(tr("&Reset"), mPreview, &Preview::reset);
    simulate->addAction(tr("&Drop Another"), QKeySequence(tr("Ctrl+D")), mPreview, &Preview::dropAnother)
        ->setObjectName("dropAnotherAction");

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName("MainToolBar");
    tools->addAction(undo);
    tools->addAction(redo);
    tools->addSeparator();
    tools->addAction(snap);
    tools->addAction(grid);
}

MeshPane* MainWindow::addPane(meshgen::Algorithm algorithm)
{
    auto* pane = new MeshPane(mDocument, algorithm);
    mPanes.append(pane);
    mPaneSplitter->addWidget(pane);
    mPaneSplitter->setSizes(QList<int>(mPanes.size(), 1)); // evenly
    connect(pane, &MeshPane::meshUpdated, this, &MainWindow::refreshPreview);
    connect(pane, &MeshPane::exportRequested, this, &MainWindow::exportDialog);
    connect(pane, &MeshPane::keepingChanged, this, &MainWindow::refreshPreview);
    return pane;
}

void MainWindow::removeLastPane()
{
    if (mPanes.size() <= 1) return;
    MeshPane* pane = mPanes.takeLast();
    delete pane;
    refreshPreview();
}

bool MainWindow::meshesReady() const
{
    for (const MeshPane* pane : mPanes)
        if (pane->isGenerating()) return false;
    return true;
}

void MainWindow::refreshPreview()
{
    std::vector<Asset> assets;
    std::vector<ShapeKeeping> keeping;
    std::vector<QImage> pictures;
    for (const MeshPane* pane : mPanes)
        if (pane->result().asset) {
            assets.push_back(*pane->result().asset);
            keeping.push_back(pane->keeping());
            pictures.push_back(mDocument->texturePicture());
        }
    mPreview->setBodies(std::move(assets), std::move(keeping), std::move(pictures));
}

void MainWindow::showTexture()
{
    const TextureLink& link = mDocument->textureLink();
    const QImage& picture = mDocument->texturePicture();
    if (!picture.isNull())
        mCanvas->setUnderlay(picture, link.sceneRect());
    else if (mImport)
        mCanvas->setUnderlay(mImport->underlay(), mImport->underlayRect());
    else
        mCanvas->setUnderlay(QImage(), QRectF());
    QString text;
    if (link.linked())
        text = tr("picture: %1, %2 x %3 px%4")
                   .arg(QFileInfo(QString::fromStdString(link.texture.image)).fileName())
                   .arg(link.texture.width)
                   .arg(link.texture.height)
                   .arg(picture.isNull() ? tr(" (missing)") : QString());
    mTextureLabel->setText(text);
    mTextureLabel->setToolTip(link.picturePath());
    refreshPreview();
}

void MainWindow::updateTitle()
{
    const QString path = mDocument->filePath();
    const QString name = path.isEmpty() ? tr("untitled") : QFileInfo(path).fileName();
    setWindowTitle(QStringLiteral("%1[*] — meko editor").arg(name));
    setWindowModified(mDocument->isDirty());
}

void MainWindow::updateStatus()
{
    const HullCheck& check = mDocument->validation();
    if (check.ok()) {
        mValidationLabel->setStyleSheet(QString());
        mValidationLabel->setText(tr("hull: %1 vertices, valid").arg(mDocument->points().size()));
    } else {
        const bool problem = !check.badEdges.empty() || mDocument->isClosed();
        mValidationLabel->setStyleSheet(problem ? QStringLiteral("color: #c02020") : QString());
        mValidationLabel->setText(check.reason);
    }
}

void MainWindow::error(const QString& text)
{
    mPrompter(tr("meko editor"), text, QMessageBox::Ok);
}

bool MainWindow::maybeSave()
{
    if (!mDocument->isDirty()) return true;
    const auto answer = mPrompter(tr("Unsaved changes"), tr("The project has unsaved changes. Save them?"),
                                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newProject()
{
    if (!maybeSave()) return;
    meshgen::HullSource empty;
    endImport();
    mDocument->reset(empty, false, QString());
}

bool MainWindow::openFile(const QString& path)
{
    if (!maybeSave()) return false;
    try {
        const meshgen::HullSource source = readProject(path);
        endImport();
        mDocument->reset(source, true, path);
    } catch (const std::exception& e) {
        error(QString::fromStdString(e.what()));
        return false;
    }
    addRecentFile(path);
    return true;
}

bool MainWindow::importFile(const QString& path)
{
    if (!maybeSave()) return false;
    const import::TraceOptions options; // the CLI's defaults; the Import dock changes them
    std::unique_ptr<ImportSession> session;
    meshgen::HullSource source;
    try {
        session = ImportSession::open(path, options);
        source = session->trace(options);
    } catch (const std::exception& e) {
        error(QString::fromStdString(e.what()));
        return false;
    }
    mImport = std::move(session);
    source.texture = mImport->textureLink().texture; // baked into the meshes the reset starts
    mDocument->reset(source, true, QString());
    mDocument->setTextureLink(mImport->textureLink());
    mDocument->markRecovered(); // unsaved: a new project made from the file
    mImportPanel->showImport(path, mImport->unit(), options);
    mImportDock->show();
    mImportDock->raise();
    const QString holes = mImport->holesDropped()
                              ? tr(", %1 hole(s) dropped (hulls have none)").arg(mImport->holesDropped())
                              : QString();
    mImportPanel->showResult(tr("%1 vertices, %2 m per %3%4")
                                 .arg(source.hull.size())
                                 .arg(mImport->scale(), 0, 'g', 4)
                                 .arg(QString::fromUtf8(mImport->unit()), holes),
                             false);
    return true;
}

void MainWindow::importDialog()
{
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Import image or SVG"), QString(),
                                     tr("Images and SVG (*.png *.jpg *.jpeg *.bmp *.tga *.gif *.svg)"));
    if (!path.isEmpty()) importFile(path);
}

void MainWindow::retrace(const import::TraceOptions& options, const QString& setting)
{
    if (!mImport) return;
    try {
        meshgen::HullSource source = mImport->trace(options);
        const std::size_t vertices = source.hull.size();
        mDocument->undoStack()->push(new RetraceHull(mDocument, std::move(source.hull), setting));
        mImportPanel->showResult(tr("%1 vertices").arg(vertices), false);
    } catch (const std::exception& e) {
        // The hull stays as it was; the panel says why this setting gives none.
        mImportPanel->showResult(QString::fromStdString(e.what()), true);
    }
}

void MainWindow::endImport()
{
    mImport.reset();
    showTexture(); // the document's picture, if it has one
    mImportPanel->clear();
}

void MainWindow::openDialog()
{
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open hull"), QString(), tr("Hull files (*.hull.json)"));
    if (!path.isEmpty()) openFile(path);
}

bool MainWindow::saveTo(const QString& path)
{
    if (!mDocument->isMeshable()) {
        error(tr("%1: cannot save: %2").arg(path, mDocument->validation().reason));
        return false;
    }
    meshgen::HullSource source = mDocument->toSource();
    if (source.name.empty()) source.name = projectNameFromPath(path).toStdString();
    TextureLink link;
    try {
        // The picture's reference becomes relative to the saved file (a rendering is copied there).
        link = savedLink(mDocument->textureLink(), path, QString::fromStdString(source.name));
        source.texture = link.texture;
        writeProject(source, path);
    } catch (const std::exception& e) {
        error(QString::fromStdString(e.what()));
        return false;
    }
    mDocument->setTextureLink(link);
    mDocument->markSaved(path);
    mAutosave->removeAutosave();
    addRecentFile(path);
    return true;
}

bool MainWindow::save()
{
    if (mDocument->filePath().isEmpty()) return saveAs();
    return saveTo(mDocument->filePath());
}

bool MainWindow::saveAs()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save hull"), mDocument->filePath(),
                                                tr("Hull files (*.hull.json)"));
    if (path.isEmpty()) return false;
    if (!isProjectFile(path)) path += QStringLiteral(".hull.json");
    return saveTo(path);
}

bool MainWindow::exportPane(int index, const QString& path)
{
    if (index < 0 || index >= mPanes.size() || !mPanes[index]->result().asset) {
        error(tr("%1: nothing to export: pane %2 has no mesh").arg(path).arg(index + 1));
        return false;
    }
    try {
        exportAsset(*mPanes[index]->result().asset, path, mDocument->textureLink());
    } catch (const std::exception& e) {
        error(QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

void MainWindow::exportDialog(MeshPane* pane)
{
    const int index = static_cast<int>(mPanes.indexOf(pane));
    const QString base = mDocument->filePath().isEmpty() ? QStringLiteral("untitled")
                                                         : projectNameFromPath(mDocument->filePath());
    const QString suggestion =
        QStringLiteral("%1-%2.meko").arg(base, QString::fromUtf8(meshgen::to_string(pane->algorithm())));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export baked asset"), suggestion,
                                                      tr("Baked assets (*.meko *.meko.json)"));
    if (!path.isEmpty()) exportPane(index, path);
}

void MainWindow::addRecentFile(const QString& path)
{
    QSettings settings;
    QStringList recent = settings.value("recentFiles").toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > maxRecentFiles) recent.removeLast();
    settings.setValue("recentFiles", recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    mRecentMenu->clear();
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    for (const QString& path : recent)
        mRecentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] { openFile(path); })
            ->setToolTip(path);
    mRecentMenu->setEnabled(!recent.isEmpty());
}

QString MainWindow::autosaveDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
}

QString MainWindow::autosavePath() const
{
    return mAutosave->path();
}

void MainWindow::setAutosaveInterval(int milliseconds)
{
    mAutosaveTimer.setInterval(milliseconds);
}

void MainWindow::writeAutosave()
{
    // Only a meshable hull can be written as a hull file: while it is broken the last good copy stays.
    if (!mDocument->isDirty() || !mDocument->isMeshable()) return;
    try {
        meshgen::HullSource source = mDocument->toSource();
        if (source.name.empty()) source.name = "untitled";
        mAutosave->setOriginal(mDocument->filePath());
        writeProject(source, mAutosave->path());
    } catch (const std::exception& e) {
        mValidationLabel->setText(tr("autosave failed: %1").arg(QString::fromStdString(e.what())));
    }
}

bool MainWindow::recoverAutosave()
{
    removeDeadSettingsLock();
    for (OrphanedAutosave& orphan : mAutosave->orphans()) {
        const QString project =
            orphan.original.isEmpty() ? tr("an untitled project") : QFileInfo(orphan.original).fileName();
        const auto answer =
            mPrompter(tr("Recover"),
                      tr("A meko editor that did not exit cleanly left unsaved changes to %1 (autosaved %2). "
                         "Recover them?")
                          .arg(project, QLocale().toString(orphan.written, QLocale::ShortFormat)),
                      QMessageBox::Yes | QMessageBox::No);
        if (answer != QMessageBox::Yes) {
            AutosaveSession::discard(orphan);
            continue;
        }
        try {
            const meshgen::HullSource source = readProject(orphan.path);
            mDocument->reset(source, true, orphan.original);
            mDocument->markRecovered();
        } catch (const std::exception& e) {
            error(QString::fromStdString(e.what()));
            return false;
        }
        // This window's autosave from now on: a crash before the next autosave loses nothing.
        mAutosave->adopt(orphan);
        return true;
    }
    return false;
}

// Qt's settings lock is a QLockFile too: an editor killed between creating it and writing its
// process id into it leaves it empty, and Qt takes an empty lock over only once it is 30 s old,
// so the next editor's first settings write would wait that long. When no other editor session
// is running, nobody is writing the settings: such a lock is dead and is removed.
void MainWindow::removeDeadSettingsLock()
{
    const QFileInfo lock(QSettings().fileName() + ".lock");
    if (!lock.exists() || lock.size() != 0 || mAutosave->othersRunning()) return;
    QFile::remove(lock.filePath());
}

void MainWindow::fitToScreen()
{
    const QRect available = screen()->availableGeometry();
    const QSize size = preferredSize.boundedTo(available.size() - frameRoom).expandedTo(minimumSizeHint());
    resize(size);
    move(available.x() + std::max(0, (available.width() - size.width() - frameRoom.width()) / 2),
         available.y() + std::max(0, (available.height() - size.height() - frameRoom.height()) / 2));
}

void MainWindow::restoreWindowState()
{
    QSettings settings;
    const QByteArray geometry = settings.value("window/geometry").toByteArray();
    // A geometry saved on a screen that is gone, or larger than this one, is ignored (Qt would move
    // it partly onto this screen).
    const QRect frame = settings.value("window/frame").toRect();
    if (!geometry.isEmpty() &&
        (!fitsOnAScreen(frame) || !restoreGeometry(geometry) || !fitsOnAScreen(frameGeometry()))) {
        setWindowState(Qt::WindowNoState);
        fitToScreen();
    }
    restoreState(settings.value("window/state").toByteArray(), layoutVersion);
    mCentralSplitter->restoreState(settings.value("window/centralSplitter").toByteArray());
    const QByteArray panes = settings.value("window/paneSplitter").toByteArray();
    if (settings.value("window/paneCount").toInt() == mPanes.size()) mPaneSplitter->restoreState(panes);
    if (auto* snap = findChild<QAction*>("snapAction"))
        snap->setChecked(settings.value("view/snap", true).toBool());
    if (auto* grid = findChild<QAction*>("gridAction"))
        grid->setChecked(settings.value("view/grid", true).toBool());
    mPreview->setSpritesShown(settings.value("view/sprites", true).toBool());
}

void MainWindow::saveWindowState()
{
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/frame", frameGeometry());
    settings.setValue("window/state", saveState(layoutVersion));
    settings.setValue("window/centralSplitter", mCentralSplitter->saveState());
    settings.setValue("window/paneSplitter", mPaneSplitter->saveState());
    settings.setValue("window/paneCount", static_cast<int>(mPanes.size()));
    settings.setValue("view/snap", mCanvas->snapToGrid());
    settings.setValue("view/grid", mCanvas->showGrid());
    settings.setValue("view/sprites", mPreview->spritesShown());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveWindowState();
    // A clean exit: nothing to recover next time.
    mAutosave->removeAutosave();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (!localFile(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QString path = localFile(event->mimeData());
    if (path.isEmpty()) return;
    event->acceptProposedAction();
    if (isImportFile(path))
        importFile(path);
    else
        openFile(path);
}

} // namespace meko::editor
