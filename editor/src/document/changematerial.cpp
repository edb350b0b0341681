#include "changematerial.hpp"

#include "document.hpp"

namespace meko::editor {

bool sameMaterial(const meshgen::Material& a, const meshgen::Material& b)
{
    auto same = [](const meshgen::SpringCoefficients& x, const meshgen::SpringCoefficients& y) {
        return x.stiffness == y.stiffness && x.damping == y.damping;
    };
    return a.mode == b.mode && same(a.hull, b.hull) && same(a.internal, b.internal) &&
           a.particle_mass == b.particle_mass && a.stiffness == b.stiffness &&
           a.damping_ratio == b.damping_ratio && a.density == b.density &&
           a.external_factor == b.external_factor && a.stretch_limit == b.stretch_limit &&
           a.stretch_stiffness_factor == b.stretch_stiffness_factor &&
           a.stretch_damping_factor == b.stretch_damping_factor && a.pressure == b.pressure &&
           a.shape_stiffness == b.shape_stiffness && a.shape_linear == b.shape_linear;
}

ChangeMaterial::ChangeMaterial(Document* document, const meshgen::Material& material, const QString& field,
                               int session)
    : QUndoCommand(field.isEmpty() ? QObject::tr("Change material") : QObject::tr("Change %1").arg(field)),
      mDocument(document), mOld(document->material()), mNew(material), mField(field), mSession(session)
{
    setObsolete(sameMaterial(mOld, mNew));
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
    setObsolete(sameMaterial(mOld, mNew));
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
