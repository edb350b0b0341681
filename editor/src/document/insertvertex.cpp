#include "insertvertex.hpp"

#include "document.hpp"

namespace meko::editor {

InsertVertex::InsertVertex(Document* document, int index, Vec2 point)
    : QUndoCommand(QObject::tr("Insert vertex")), mDocument(document), mIndex(index), mPoint(point)
{
}

void InsertVertex::redo()
{
    mDocument->insertPoint(mIndex, mPoint);
}

void InsertVertex::undo()
{
    mDocument->removePoint(mIndex);
}

} // namespace meko::editor
