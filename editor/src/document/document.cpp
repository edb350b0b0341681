#include "document.hpp"

#include "project_file.hpp"

namespace meko::editor {

Document::Document(QObject* parent) : QObject(parent)
{
    connect(&mUndoStack, &QUndoStack::cleanChanged, this, [this] { emitDirty(); });
    revalidate();
}

Document::~Document()
{
    // The undo stack emits cleanChanged while it is destroyed; nobody may hear it any more.
    mUndoStack.disconnect(this);
    blockSignals(true);
}

void Document::reset(const meshgen::HullSource& source, bool closed, const QString& filePath)
{
    mUndoStack.clear();
    mPoints = source.hull;
    mClosed = closed;
    mMaterial = source.material;
    mOptions = source.options;
    mName = QString::fromStdString(source.name);
    setTextureLink(projectLink(source.texture, filePath));
    mRecovered = false;
    mUndoStack.setClean();
    revalidate();
    if (mFilePath != filePath) {
        mFilePath = filePath;
        emit filePathChanged(mFilePath);
    }
    emit documentReset();
    emit hullChanged();
    emit optionsChanged();
    emit materialChanged();
    emitDirty();
}

meshgen::HullSource Document::toSource() const
{
    meshgen::HullSource source;
    source.name = mName.toStdString();
    source.hull = mPoints;
    source.material = mMaterial;
    source.options = mOptions;
    source.texture = mLink.texture;
    return source;
}

bool Document::isDirty() const
{
    return mRecovered || !mUndoStack.isClean();
}

void Document::setPoint(int index, Vec2 point)
{
    mPoints.at(static_cast<std::size_t>(index)) = point;
    revalidate();
    emit hullChanged();
}

void Document::insertPoint(int index, Vec2 point)
{
    mPoints.insert(mPoints.begin() + index, point);
    revalidate();
    emit hullChanged();
}

void Document::removePoint(int index)
{
    mPoints.erase(mPoints.begin() + index);
    revalidate();
    emit hullChanged();
}

void Document::setClosed(bool closed)
{
    mClosed = closed;
    revalidate();
    emit hullChanged();
}

void Document::setHull(const std::vector<Vec2>& points, bool closed)
{
    mPoints = points;
    mClosed = closed;
    revalidate();
    emit hullChanged();
}

void Document::setOptions(const meshgen::MeshOptions& options)
{
    mOptions = options;
    emit optionsChanged();
}

void Document::setMaterial(const meshgen::Material& material)
{
    mMaterial = material;
    emit materialChanged();
}

void Document::setTextureLink(const TextureLink& link)
{
    mLink = link;
    mPicture = mLink.linked() ? QImage(mLink.picturePath()) : QImage();
    emit textureChanged();
}

void Document::markSaved(const QString& path)
{
    mRecovered = false;
    if (mName.isEmpty()) mName = projectNameFromPath(path);
    mUndoStack.setClean();
    if (mFilePath != path) {
        mFilePath = path;
        emit filePathChanged(mFilePath);
    }
    emitDirty();
}

void Document::markRecovered()
{
    mRecovered = true;
    emitDirty();
}

void Document::revalidate()
{
    mValidation = checkHull(mPoints, mClosed);
}

void Document::emitDirty()
{
    const bool dirty = isDirty();
    if (dirty == mLastDirty) return;
    mLastDirty = dirty;
    emit dirtyChanged(dirty);
}

} // namespace meko::editor
