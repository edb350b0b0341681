#include "retracehull.hpp"

#include "document.hpp"

namespace meko::editor {

RetraceHull::RetraceHull(Document* document, std::vector<Vec2> hull, const QString& setting)
    : QUndoCommand(QObject::tr("Retrace (%1)").arg(setting)), mDocument(document),
      mBefore(document->points()), mBeforeClosed(document->isClosed()), mAfter(std::move(hull)),
      mSetting(setting)
{
    setObsolete(mBeforeClosed && mBefore == mAfter);
}

void RetraceHull::redo()
{
    mDocument->setHull(mAfter, true);
}

void RetraceHull::undo()
{
    mDocument->setHull(mBefore, mBeforeClosed);
}

int RetraceHull::id() const
{
    return 2;
}

bool RetraceHull::mergeWith(const QUndoCommand* other)
{
    const auto* retrace = static_cast<const RetraceHull*>(other);
    if (retrace->mDocument != mDocument || retrace->mSetting != mSetting) return false;
    mAfter = retrace->mAfter;
    setObsolete(mBeforeClosed && mBefore == mAfter);
    return true;
}

} // namespace meko::editor
