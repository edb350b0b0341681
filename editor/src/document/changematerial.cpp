#include "changematerial.hpp"

#include "document.hpp"

namespace meko::editor {

ChangeMaterial::ChangeMaterial(Document* document, const meshgen::Material& material, const QString& field,
                               int session)
    : QUndoCommand(field.isEmpty() ? QObject::tr("Change material") : QObject::tr("Change %1").arg(field)),
      mDocument(document), mOld(document->material()), mNew(material), mField(field), mSession(session)
{
    setObsolete(mOld == mNew);
}

int ChangeMaterial::id() const
{
    return mField.isEmpty() ? -1 : 3;
}

bool ChangeMaterial::mergeWith(const QUndoCommand* other)
{
    const auto* change = static_cast<const ChangeMaterial*>(other);
    if (change->mDocument != mDocument || change->mField != mField || change->mSession != mSession)
        return false;
    mNew = change->mNew;
    setObsolete(mOld == mNew);
    return true;
}

void ChangeMaterial::redo()
{
    mDocument->setMaterial(mNew);
}

void ChangeMaterial::undo()
{
    mDocument->setMaterial(mOld);
}

} // namespace meko::editor
