#pragma once

#include <QString>

#include "meko/asset.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "texture_link.hpp"

namespace meko::editor {

// The project name for a file: its file name without ".hull.json" (or its last suffix).
QString projectNameFromPath(const QString& path);

// Reads a .hull.json project; throws meko::Error naming the file and the field.
meshgen::HullSource readProject(const QString& path);
// Writes a .hull.json project atomically; throws meko::Error when it cannot.
void writeProject(const meshgen::HullSource& source, const QString& path);

// The asset format a file name asks for: ".meko.json" is JSON, anything else binary.
AssetFormat assetFormatForPath(const QString& path);
// Writes a baked asset atomically in the format its name asks for. A textured asset's picture (the
// document's, `link`) is copied beside it first (meshgen::place_texture), named after the hull.
void exportAsset(const Asset& asset, const QString& path, const TextureLink& link = {});

// True for file names the editor opens as projects (".hull.json").
bool isProjectFile(const QString& path);

} // namespace meko::editor
