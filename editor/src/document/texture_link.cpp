#include "texture_link.hpp"

#include <QDir>
#include <QFileInfo>
#include <QRectF>
#include <QTemporaryDir>

#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"

namespace meko::editor {
namespace {

std::filesystem::path toPath(const QString& path)
{
    return std::filesystem::path(path.toStdString());
}

QString absoluteFolderOf(const QString& file)
{
    return QFileInfo(file.isEmpty() ? QStringLiteral(".") : file).absolutePath();
}

} // namespace

QString TextureLink::picturePath() const
{
    if (!linked()) return {};
    return QDir(folder).absoluteFilePath(QString::fromStdString(texture.image));
}

QRectF TextureLink::sceneRect() const
{
    const double w = texture.width * texture.metres_per_pixel;
    const double h = texture.height * texture.metres_per_pixel;
    return QRectF(texture.origin.x, texture.origin.y - h, w, h);
}

TextureLink projectLink(const meshgen::HullTexture& texture, const QString& hullFile)
{
    return {texture, absoluteFolderOf(hullFile), false};
}

TextureLink savedLink(const TextureLink& link, const QString& hullFile, const QString& name)
{
    if (!link.linked()) return link;
    TextureLink saved = link;
    saved.folder = absoluteFolderOf(hullFile);
    saved.rendered = false;
    if (link.rendered) {
        const QString copy = name + QStringLiteral(".png");
        write_file_atomically(toPath(QDir(saved.folder).filePath(copy)),
                              read_file_bytes(toPath(link.picturePath())));
        saved.texture.image = copy.toStdString();
    } else {
        saved.texture.image = QDir(saved.folder).relativeFilePath(link.picturePath()).toStdString();
    }
    return saved;
}

QString renderingFolder()
{
    static QTemporaryDir folder;
    return folder.path();
}

} // namespace meko::editor
