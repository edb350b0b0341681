#pragma once

#include <QUndoCommand>

#include "meko/meshgen/meshgen.hpp"

namespace meko::editor {

class Document;

// Replaces the project's meshing options; obsolete when nothing changes.
class ChangeOptions : public QUndoCommand {
public:
    ChangeOptions(Document* document, const meshgen::MeshOptions& options);

    void redo() override;
    void undo() override;

private:
    Document* mDocument;
    meshgen::MeshOptions mOld;
    meshgen::MeshOptions mNew;
};

// Field-by-field equality of meshing options.
bool sameOptions(const meshgen::MeshOptions& a, const meshgen::MeshOptions& b);

} // namespace meko::editor
