#include "changeoptions.hpp"

#include "document.hpp"

namespace meko::editor {

ChangeOptions::ChangeOptions(Document* document, const meshgen::MeshOptions& options, const QString& field,
                             int session)
    : QUndoCommand(field.isEmpty() ? QObject::tr("Change meshing options")
                                   : QObject::tr("Change %1").arg(field)),
      mDocument(document), mOld(document->options()), mNew(options), mField(field), mSession(session)
{
    setObsolete(mOld == mNew);
}

int ChangeOptions::id() const
{
    return mField.isEmpty() ? -1 : 4;
}

bool ChangeOptions::mergeWith(const QUndoCommand* other)
{
    const auto* change = static_cast<const ChangeOptions*>(other);
    if (change->mDocument != mDocument || change->mField != mField || change->mSession != mSession)
        return false;
    mNew = change->mNew;
    setObsolete(mOld == mNew);
    return true;
}

void ChangeOptions::redo()
{
    mDocument->setOptions(mNew);
}

void ChangeOptions::undo()
{
    mDocument->setOptions(mOld);
}

} // namespace meko::editor
