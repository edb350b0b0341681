#include "movevertex.hpp"

#include "document.hpp"

namespace meko::editor {

MoveVertex::MoveVertex(Document* document, int index, Vec2 from, Vec2 to, int drag)
    : QUndoCommand(QObject::tr("Move vertex %1").arg(index)), mDocument(document), mIndex(index), mFrom(from),
      mTo(to), mDrag(drag)
{
    setObsolete(from == to);
}

void MoveVertex::redo()
{
    mDocument->setPoint(mIndex, mTo);
}

void MoveVertex::undo()
{
    mDocument->setPoint(mIndex, mFrom);
}

int MoveVertex::id() const
{
    return 1; // the only mergeable command
}

bool MoveVertex::mergeWith(const QUndoCommand* other)
{
    const auto* move = static_cast<const MoveVertex*>(other);
    if (move->mDocument != mDocument || move->mIndex != mIndex || move->mDrag != mDrag) return false;
    mTo = move->mTo;
    setObsolete(mFrom == mTo);
    return true;
}

} // namespace meko::editor
