#pragma once

#include <QUndoCommand>

#include "meko/meshgen/meshgen.hpp"

namespace meko::editor {

class Document;

// Replaces the project's meshing options; obsolete when nothing changes. Changes of the same
// `field` in one editing session (typing or stepping in one spin box until it loses focus) merge
// into one undo step.
class ChangeOptions : public QUndoCommand {
public:
    ChangeOptions(Document* document, const meshgen::MeshOptions& options, const QString& field = QString(),
                  int session = 0);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* mDocument;
    meshgen::MeshOptions mOld;
    meshgen::MeshOptions mNew;
    QString mField;
    int mSession;
};

} // namespace meko::editor
