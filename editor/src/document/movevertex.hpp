#pragma once

#include <QUndoCommand>

#include "meko/vec2.hpp"

namespace meko::editor {

class Document;

// Moves one vertex. Moves of the same vertex within one drag (same `drag` number) merge into a
// single undo step; a drag that ends where it started becomes obsolete.
class MoveVertex : public QUndoCommand {
public:
    MoveVertex(Document* document, int index, Vec2 from, Vec2 to, int drag);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* mDocument;
    int mIndex;
    Vec2 mFrom;
    Vec2 mTo;
    int mDrag;
};

} // namespace meko::editor
