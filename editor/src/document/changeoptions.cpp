#include "changeoptions.hpp"

#include "document.hpp"

namespace meko::editor {

bool sameOptions(const meshgen::MeshOptions& a, const meshgen::MeshOptions& b)
{
    return a.min_angle_deg == b.min_angle_deg && a.greedy_finish == b.greedy_finish &&
           a.refine_min_angle_deg == b.refine_min_angle_deg && a.refine_max_edge == b.refine_max_edge &&
           a.lloyd_iterations == b.lloyd_iterations && a.resample_spacing == b.resample_spacing;
}

ChangeOptions::ChangeOptions(Document* document, const meshgen::MeshOptions& options, const QString& field,
                             int session)
    : QUndoCommand(field.isEmpty() ? QObject::tr("Change meshing options")
                                   : QObject::tr("Change %1").arg(field)),
      mDocument(document), mOld(document->options()), mNew(options), mField(field), mSession(session)
{
    setObsolete(sameOptions(mOld, mNew));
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
    setObsolete(sameOptions(mOld, mNew));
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
