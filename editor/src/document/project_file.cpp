#include "project_file.hpp"

#include <QFileInfo>

#include <filesystem>

#include "meko/internal/file_io.hpp"

namespace meko::editor {
namespace {

const QString hullSuffix = QStringLiteral(".hull.json");

std::filesystem::path toPath(const QString& path)
{
    return std::filesystem::path(path.toStdString());
}

} // namespace

QString projectNameFromPath(const QString& path)
{
    QString name = QFileInfo(path).fileName();
    if (name.endsWith(hullSuffix, Qt::CaseInsensitive)) return name.chopped(hullSuffix.size());
    return QFileInfo(path).completeBaseName();
}

meshgen::HullSource readProject(const QString& path)
{
    return meshgen::read_hull_file(toPath(path));
}

void writeProject(const meshgen::HullSource& source, const QString& path)
{
    write_file_atomically(toPath(path), meshgen::encode_hull_json(source));
}

AssetFormat assetFormatForPath(const QString& path)
{
    return path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive) ? AssetFormat::json
                                                                       : AssetFormat::binary;
}

void exportAsset(const Asset& asset, const QString& path, const TextureLink& link)
{
    Asset written = asset;
    written.metrics.build_ms = 0.0; // as meko bake writes it: the bytes depend only on the hull
    if (written.texture.textured() && link.linked()) {
        // The mesh may have been baked before a save moved the picture's reference.
        written.texture.image = link.texture.image;
        meshgen::place_texture(written, toPath(link.folder), toPath(path));
    }
    write_asset(written, toPath(path), assetFormatForPath(path));
}

bool isProjectFile(const QString& path)
{
    return path.endsWith(hullSuffix, Qt::CaseInsensitive);
}

} // namespace meko::editor
