#pragma once

#include <QRectF>
#include <QString>

#include "meko/meshgen/meshgen.hpp"

namespace meko::editor {

// The picture a document's hull was imported from, and where it is: its texture (the map from
// hull points to its pixels) with the image path relative to `folder`, an absolute folder: the
// saved project's, or, until an imported document is saved, the imported file's (or, for an SVG,
// the folder its rendering was written to).
struct TextureLink {
    meshgen::HullTexture texture;
    QString folder;
    bool rendered = false; // the picture is the editor's rendering of an SVG, not yet beside a project

    bool linked() const { return texture.textured(); }
    // The picture's absolute path; empty when there is none.
    QString picturePath() const;
    // The scene rectangle the picture covers (x left to right, y up from top() to bottom()).
    QRectF sceneRect() const;
};

// The link of a project read from `hullFile` (its image path relative to the file's folder).
TextureLink projectLink(const meshgen::HullTexture& texture, const QString& hullFile);
// The link as the project saved to `hullFile` records it: a rendered picture copied beside it as
// "<name>.png", the image path made relative to its folder. Throws meko::Error when the copy fails.
TextureLink savedLink(const TextureLink& link, const QString& hullFile, const QString& name);
// The folder the editor writes SVG renderings to until their project is saved (removed at exit).
QString renderingFolder();

} // namespace meko::editor
