#pragma once

#include <QUndoCommand>

#include "meko/meshgen/meshgen.hpp"

namespace meko::editor {

class Document;

// Replaces the project's material (spring coefficients, masses, stretch limit); obsolete when
// nothing changes.
class ChangeMaterial : public QUndoCommand {
public:
    ChangeMaterial(Document* document, const meshgen::Material& material);

    void redo() override;
    void undo() override;

private:
    Document* mDocument;
    meshgen::Material mOld;
    meshgen::Material mNew;
};

// Field-by-field equality of materials.
bool sameMaterial(const meshgen::Material& a, const meshgen::Material& b);

} // namespace meko::editor
