#include "changeoptions.hpp"

#include "document.hpp"

namespace meko::editor {

bool sameOptions(const meshgen::MeshOptions& a, const meshgen::MeshOptions& b)
{
    return a.min_angle_deg == b.min_angle_deg && a.refine_min_angle_deg == b.refine_min_angle_deg &&
           a.refine_max_edge == b.refine_max_edge && a.lloyd_iterations == b.lloyd_iterations &&
           a.resample_spacing == b.resample_spacing;
}

ChangeOptions::ChangeOptions(Document* document, const meshgen::MeshOptions& options)
    : QUndoCommand(QObject::tr("Change meshing options")), mDocument(document), mOld(document->options()),
      mNew(options)
{
    setObsolete(sameOptions(mOld, mNew));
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
