#include "addvertex.hpp"

#include "document.hpp"

namespace meko::editor {

AddVertex::AddVertex(Document* document, Vec2 point)
    : QUndoCommand(QObject::tr("Add vertex")), mDocument(document), mPoint(point)
{
}

void AddVertex::redo()
{
    mDocument->insertPoint(static_cast<int>(mDocument->points().size()), mPoint);
}

void AddVertex::undo()
{
    mDocument->removePoint(static_cast<int>(mDocument->points().size()) - 1);
}

} // namespace meko::editor
