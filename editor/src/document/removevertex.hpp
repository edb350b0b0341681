#pragma once

#include <QUndoCommand>

#include "meko/vec2.hpp"

namespace meko::editor {

class Document;

// Deletes the vertex at `index`; undo puts it back in place.
class RemoveVertex : public QUndoCommand {
public:
    RemoveVertex(Document* document, int index);

    void redo() override;
    void undo() override;

private:
    Document* mDocument;
    int mIndex;
    Vec2 mPoint;
};

} // namespace meko::editor
