#include "removevertex.hpp"

#include "document.hpp"

namespace meko::editor {

RemoveVertex::RemoveVertex(Document* document, int index)
    : QUndoCommand(QObject::tr("Delete vertex")), mDocument(document), mIndex(index),
      mPoint(document->points().at(static_cast<std::size_t>(index)))
{
}

void RemoveVertex::redo()
{
    mDocument->removePoint(mIndex);
}

void RemoveVertex::undo()
{
    mDocument->insertPoint(mIndex, mPoint);
}

} // namespace meko::editor
