// Importing artists' files in the editor: File > Import and drag and drop of a PNG sprite and an
// SVG file; the sprite shows faded behind the traced hull, which stays editable with undo; the
// Import dock's tolerance retraces at once, typing merging into one undo step.
#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMimeData>
#include <QPainter>
#include <QPainterPath>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include <cmath>

#include "canvas.hpp"
#include "document.hpp"
#include "import_panel.hpp"
#include "main_window.hpp"
#include "movevertex.hpp"
#include "project_file.hpp"

using namespace meko;
using namespace meko::editor;

namespace {

double shoelaceArea(const std::vector<Vec2>& loop)
{
    double twice = 0.0;
    for (std::size_t k = 0; k < loop.size(); ++k) twice += cross(loop[k], loop[(k + 1) % loop.size()]);
    return twice / 2.0;
}

// A sprite drawn with Qt (not with meko's rasteriser): a "P"-like body, a rectangle and a half
// disc, on a transparent 200 x 160 canvas. Its area in pixels is 60 * 120 + 60 * 60 + pi 30^2 / 2.
constexpr int spriteWidth = 200;
constexpr int spriteHeight = 160;
const double spriteArea = 60.0 * 120.0 + 60.0 * 60.0 + M_PI * 900.0 / 2.0;

void drawSprite(const QString& path)
{
    QImage image(spriteWidth, spriteHeight, QImage::Format_ARGB32);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    QPainterPath body;
    body.addRect(20, 20, 60, 120); // the stem
    body.addRect(80, 20, 60, 60);  // the bowl's square part
    body.moveTo(140, 20);          // the bowl's round end: a half disc of radius 30
    body.arcTo(110, 20, 60, 60, 90, -180);
    body.closeSubpath();
    body.setFillRule(Qt::WindingFill);
    painter.fillPath(body.simplified(), QColor(200, 80, 40));
    painter.end();
    QVERIFY(image.save(path));
}

} // namespace

class ImportTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir mDir;
    std::unique_ptr<MainWindow> mWindow;
    QStringList mMessages;

    QString file(const QString& name) const { return mDir.filePath(name); }

    void drop(const QString& path)
    {
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(path)});
        QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(mWindow.get(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent dropped(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(mWindow.get(), &dropped);
    }

    double scale() const
    {
        // The underlay covers the sprite's pixels: its width in scene units over its pixel width.
        return mWindow->canvas()->underlayRect().width() / spriteWidth;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(mDir.isValid());
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, mDir.filePath("settings"));
        QCoreApplication::setOrganizationName("meko-test");
        QCoreApplication::setApplicationName("meko-editor-import-test");
        drawSprite(file("letter.png"));
    }

    void init()
    {
        mWindow = std::make_unique<MainWindow>();
        mMessages.clear();
        mWindow->setPrompter(
            [this](const QString&, const QString& text, QMessageBox::StandardButtons buttons) {
                mMessages << text;
                return buttons & QMessageBox::Discard ? QMessageBox::Discard : QMessageBox::Ok;
            });
        mWindow->show();
    }

    void cleanup() { mWindow.reset(); }

    void importedSpriteBecomesAnEditableHullOverItsImage()
    {
        QVERIFY(mWindow->findChild<QAction*>("importAction"));
        QVERIFY(mWindow->importFile(file("letter.png")));
        Document* doc = mWindow->document();
        QVERIFY(doc->isClosed());
        QVERIFY2(doc->isMeshable(), qPrintable(doc->validation().reason));
        QCOMPARE(doc->name(), QString("letter"));
        QVERIFY(doc->isDirty()); // a new, unsaved project
        QVERIFY(doc->filePath().isEmpty());

        // The underlay is the sprite, in the hull's frame: the shape is 1 m across (140 pixels).
        Canvas* canvas = mWindow->canvas();
        QVERIFY(canvas->underlayShown());
        QCOMPARE(canvas->underlayRect().left(), 0.0);
        QCOMPARE(canvas->underlayRect().top(), 0.0);
        QVERIFY2(std::abs(scale() * 150.0 - 1.0) < 0.01,
                 qPrintable(QString::number(1.0 / scale()))); // 20..170: 150 px
        const double area = shoelaceArea(doc->points()) / (scale() * scale());
        QVERIFY2(std::abs(area - spriteArea) < 0.01 * spriteArea, qPrintable(QString::number(area)));
        // Not mirrored: the stem (x 20..80) reaches down to image row 140, i.e. y = 20 pixels.
        double lowest = 1e9;
        for (Vec2 p : doc->points()) lowest = std::min(lowest, p.y / scale());
        QVERIFY(std::abs(lowest - 20.0) < 1.5);

        // The hull stays editable, with undo.
        const std::vector<Vec2> traced = doc->points();
        const Vec2 to = traced[0] + Vec2{0.05, 0.0};
        doc->undoStack()->push(new MoveVertex(doc, 0, traced[0], to, 1));
        QVERIFY(doc->points()[0] == to);
        doc->undoStack()->undo();
        QVERIFY(doc->points() == traced);
    }

    void toleranceRetracesLiveAndTypingIsOneUndoStep()
    {
        QVERIFY(mWindow->importFile(file("letter.png")));
        Document* doc = mWindow->document();
        const std::vector<Vec2> fine = doc->points();
        QDoubleSpinBox* tolerance = mWindow->importPanel()->toleranceBox();
        QVERIFY(tolerance->isEnabled());
        QCOMPARE(doc->undoStack()->count(), 0);
        tolerance->setValue(4.0);
        tolerance->setValue(6.0);
        tolerance->setValue(8.0);
        QVERIFY2(doc->points().size() < fine.size(),
                 qPrintable(QString("%1 vs %2").arg(doc->points().size()).arg(fine.size())));
        QVERIFY(doc->isMeshable());
        QCOMPARE(doc->undoStack()->count(), 1);
        doc->undoStack()->undo();
        QVERIFY(doc->points() == fine);
        doc->undoStack()->redo();
        QVERIFY(doc->points().size() < fine.size());
    }

    void droppedSpriteAndSvgAreImported()
    {
        drop(file("letter.png"));
        QCOMPARE(mWindow->document()->name(), QString("letter"));
        QVERIFY(mWindow->canvas()->hasUnderlay());

        QFile svg(file("disc.svg"));
        QVERIFY(svg.open(QIODevice::WriteOnly));
        svg.write(
            "<svg xmlns=\"http://www.w3.org/2000/svg\"><circle cx=\"500\" cy=\"500\" r=\"400\"/></svg>");
        svg.close();
        drop(file("disc.svg")); // the prompt about the unsaved sprite is answered Discard
        Document* doc = mWindow->document();
        QCOMPARE(doc->name(), QString("disc"));
        QVERIFY(doc->isMeshable());
        // 1 m across: a disc of radius 0.5 m, flattened within the tolerance.
        QVERIFY(std::abs(shoelaceArea(doc->points()) - M_PI * 0.25) < 0.02 * M_PI * 0.25);
        QVERIFY(mWindow->importPanel()->thresholdBox()->isEnabled()); // the rendering's alpha
        QVERIFY(mWindow->canvas()->hasUnderlay());
    }

    void badFileSaysWhyAndChangesNothing()
    {
        QFile notes(file("notes.png"));
        QVERIFY(notes.open(QIODevice::WriteOnly));
        notes.write("not pixels");
        notes.close();
        QVERIFY(!mWindow->importFile(file("notes.png")));
        QCOMPARE(mMessages.size(), 1);
        QVERIFY2(mMessages.front().contains("notes.png") && mMessages.front().contains("not an image"),
                 qPrintable(mMessages.front()));
        QVERIFY(mWindow->document()->points().empty());
        QVERIFY(!mWindow->canvas()->hasUnderlay());
    }

    void importedSpriteKeepsItsPictureAcrossUndoSaveAndReload()
    {
        QVERIFY(mWindow->importFile(file("letter.png")));
        Document* doc = mWindow->document();
        const TextureLink imported = doc->textureLink();
        QVERIFY(imported.linked());
        QCOMPARE(imported.texture.width, std::uint32_t(spriteWidth));
        QCOMPARE(imported.texture.height, std::uint32_t(spriteHeight));
        QCOMPARE(QFileInfo(imported.picturePath()), QFileInfo(file("letter.png"))); // not saved: absolute
        QVERIFY(!doc->texturePicture().isNull());
        QCOMPARE(mWindow->canvas()->underlayRect(), imported.sceneRect());
        auto* label = mWindow->findChild<QLabel*>("textureLabel");
        QVERIFY(label && label->text().contains("letter.png") && label->text().contains("200 x 160"));

        // An edit, its undo and redo leave the link alone.
        doc->undoStack()->push(
            new MoveVertex(doc, 0, doc->points()[0], doc->points()[0] + Vec2{0.01, 0.0}, 1));
        doc->undoStack()->undo();
        doc->undoStack()->redo();
        QCOMPARE(doc->textureLink().texture, imported.texture);

        // Saved one folder down, the project points back up at the sprite.
        QVERIFY(QDir(mDir.path()).mkpath("projects"));
        const QString project = file("projects/letter.hull.json");
        QVERIFY(mWindow->saveTo(project));
        const meshgen::HullSource saved = readProject(project);
        QCOMPARE(QString::fromStdString(saved.texture.image), QString("../letter.png"));
        QCOMPARE(saved.texture.width, std::uint32_t(spriteWidth));
        QCOMPARE(saved.texture.origin.y, imported.texture.origin.y);

        QVERIFY(mWindow->openFile(project));
        QCOMPARE(QString::fromStdString(mWindow->document()->textureLink().texture.image),
                 QString("../letter.png"));
        QCOMPARE(QFileInfo(mWindow->document()->textureLink().picturePath()), QFileInfo(file("letter.png")));
        QVERIFY(!mWindow->document()->texturePicture().isNull());
        QVERIFY(mWindow->canvas()->underlayShown());
        QCOMPARE(mWindow->canvas()->underlayRect(), imported.sceneRect());
    }

    void importedSvgPictureIsCopiedBesideTheSavedProject()
    {
        QFile svg(file("tile.svg"));
        QVERIFY(svg.open(QIODevice::WriteOnly));
        svg.write("<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"40\" height=\"20\" "
                  "fill=\"#2080c0\"/></svg>");
        svg.close();
        QVERIFY(mWindow->importFile(file("tile.svg")));
        QVERIFY(mWindow->document()->textureLink().rendered);
        QCOMPARE(std::max(mWindow->document()->textureLink().texture.width,
                          mWindow->document()->textureLink().texture.height),
                 std::uint32_t(1024));
        QVERIFY(mWindow->saveTo(file("tile.hull.json")));
        QCOMPARE(QString::fromStdString(readProject(file("tile.hull.json")).texture.image),
                 QString("tile.png"));
        QVERIFY(QImage(file("tile.png")).width() > 0);
        QVERIFY(!mWindow->document()->textureLink().rendered);
    }

    void openingAProjectEndsTheImport()
    {
        QVERIFY(mWindow->importFile(file("letter.png")));
        QVERIFY(mWindow->saveTo(file("letter.hull.json")));
        mWindow->newProject();
        QVERIFY(!mWindow->canvas()->hasUnderlay());
        QVERIFY(!mWindow->importPanel()->toleranceBox()->isEnabled());
    }
};

QTEST_MAIN(ImportTest)
#include "import_test.moc"
