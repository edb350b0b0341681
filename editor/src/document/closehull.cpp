#include "closehull.hpp"

#include "document.hpp"

namespace meko::editor {

CloseHull::CloseHull(Document* document, bool closed)
    : QUndoCommand(closed ? QObject::tr("Close hull") : QObject::tr("Open hull")), mDocument(document),
      mClosed(closed)
{
    setObsolete(document->isClosed() == closed);
}

void CloseHull::redo()
{
    mDocument->setClosed(mClosed);
}

void CloseHull::undo()
{
    mDocument->setClosed(!mClosed);
}

} // namespace meko::editor
