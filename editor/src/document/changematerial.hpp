#pragma once

#include <QUndoCommand>

#include "meko/meshgen/meshgen.hpp"

namespace meko::editor {

class Document;

// Replaces the project's material (spring coefficients, masses, stretch limit); obsolete when
// nothing changes. Changes of the same `field` in one editing session (typing or stepping in one
// spin box until it loses focus) merge into one undo step.
class ChangeMaterial : public QUndoCommand {
public:
    ChangeMaterial(Document* document, const meshgen::Material& material, const QString& field = QString(),
                   int session = 0);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* mDocument;
    meshgen::Material mOld;
    meshgen::Material mNew;
    QString mField;
    int mSession;
};

} // namespace meko::editor
