#pragma once

#include <QImage>
#include <QObject>
#include <QString>
#include <QUndoStack>

#include <vector>

#include "hull_validation.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "meko/vec2.hpp"
#include "texture_link.hpp"

namespace meko::editor {

// The edited project: hull points, closed flag, material, meshing options, file path and dirty
// state. It owns the undo stack; commands change it through the setters below, views listen to
// its change signals.
class Document : public QObject {
    Q_OBJECT

public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    // Replaces the whole content (new / open / recover) and clears the undo history.
    void reset(const meshgen::HullSource& source, bool closed, const QString& filePath);
    // The hull source to save or mesh: points as drawn, material, options and name.
    meshgen::HullSource toSource() const;

    // Hull vertices in scene units, in drawing order.
    const std::vector<Vec2>& points() const { return mPoints; }
    // Whether the last vertex is joined to the first.
    bool isClosed() const { return mClosed; }
    const meshgen::Material& material() const { return mMaterial; }
    const meshgen::MeshOptions& options() const { return mOptions; }
    // Project name stored in the hull file.
    const QString& name() const { return mName; }
    // Where the project was last opened from or saved to; empty for a new project.
    const QString& filePath() const { return mFilePath; }
    // True when there are changes not saved to filePath().
    bool isDirty() const;
    // The picture the hull was imported from (none for a drawn hull), and that picture decoded (null
    // when there is none or it cannot be read).
    const TextureLink& textureLink() const { return mLink; }
    const QImage& texturePicture() const { return mPicture; }
    // Live validation of the current hull.
    const HullCheck& validation() const { return mValidation; }
    // True when the hull is closed and passes validation, so it can be meshed and saved.
    bool isMeshable() const { return mClosed && mValidation.ok(); }

    QUndoStack* undoStack() { return &mUndoStack; }

    // Setters used by the commands; each emits the matching change signal.
    void setPoint(int index, Vec2 point);
    void insertPoint(int index, Vec2 point);
    void removePoint(int index);
    void setClosed(bool closed);
    // Replaces every point and the closed flag at once (a retrace of an imported image).
    void setHull(const std::vector<Vec2>& points, bool closed);
    void setOptions(const meshgen::MeshOptions& options);
    void setMaterial(const meshgen::Material& material);

    // Links the hull to its picture (an import, or a save that moved the picture's reference). Not
    // an undoable edit: undo and redo keep it.
    void setTextureLink(const TextureLink& link);
    // Records that the content now matches `path` on disk.
    void markSaved(const QString& path);
    // Marks recovered content as unsaved although the undo history is empty.
    void markRecovered();

signals:
    // Points or the closed flag changed.
    void hullChanged();
    void optionsChanged();
    void materialChanged();
    // The content was replaced (new / open / recover).
    void documentReset();
    void filePathChanged(const QString& path);
    void dirtyChanged(bool dirty);
    void textureChanged();

private:
    void revalidate();
    void emitDirty();

    std::vector<Vec2> mPoints;
    bool mClosed = false;
    meshgen::Material mMaterial;
    meshgen::MeshOptions mOptions;
    QString mName;
    QString mFilePath;
    TextureLink mLink;
    QImage mPicture;
    bool mRecovered = false;
    bool mLastDirty = false;
    HullCheck mValidation;
    QUndoStack mUndoStack;
};

} // namespace meko::editor
