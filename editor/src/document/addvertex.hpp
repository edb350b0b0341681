#pragma once

#include <QUndoCommand>

#include "meko/vec2.hpp"

namespace meko::editor {

class Document;

// Appends a vertex to the end of the (open) hull.
class AddVertex : public QUndoCommand {
public:
    AddVertex(Document* document, Vec2 point);

    void redo() override;
    void undo() override;

private:
    Document* mDocument;
    Vec2 mPoint;
};

} // namespace meko::editor
