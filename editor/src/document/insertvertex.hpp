#pragma once

#include <QUndoCommand>

#include "meko/vec2.hpp"

namespace meko::editor {

class Document;

// Inserts a vertex at `index`, splitting the edge that ended there.
class InsertVertex : public QUndoCommand {
public:
    InsertVertex(Document* document, int index, Vec2 point);

    void redo() override;
    void undo() override;

private:
    Document* mDocument;
    int mIndex;
    Vec2 mPoint;
};

} // namespace meko::editor
