#include "material_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>

#include "changematerial.hpp"
#include "document.hpp"
#include "edit_session.hpp"

namespace meko::editor {

MaterialPanel::MaterialPanel(Document* document, QWidget* parent) : QWidget(parent), mDocument(document)
{
    auto* form = new QFormLayout(this);
    form->setContentsMargins(6, 6, 6, 6);
    mMode = new QComboBox;
    mMode->addItem(tr("preset"), static_cast<int>(meshgen::CoefficientMode::preset));
    mMode->addItem(tr("calibrated"), static_cast<int>(meshgen::CoefficientMode::calibrated));
    mMode->addItem(tr("raw"), static_cast<int>(meshgen::CoefficientMode::raw));
    form->addRow(tr("coefficients"), mMode);
    mPreset = new QComboBox;
    mPreset->setToolTip(tr("How far the body sags under its own weight resting on a floor"));
    for (meshgen::MaterialPreset preset : meshgen::all_material_presets())
        mPreset->addItem(tr("%1 (sags %2%)")
                             .arg(QString::fromUtf8(meshgen::to_string(preset)))
                             .arg(100.0 * meshgen::preset_sag(preset)),
                         static_cast<int>(preset));
    form->addRow(tr("preset"), mPreset);
    using M = meshgen::Material;
    addField(form, tr("sag (0 = preset's)"), 0.0, 0.3, 3, [](M& m) -> double& { return m.sag; });
    addField(form, tr("hull stiffness (N/m)"), 0.0, 1e9, 1, [](M& m) -> double& { return m.hull.stiffness; });
    addField(form, tr("hull damping (N·s/m)"), 0.0, 1e9, 2, [](M& m) -> double& { return m.hull.damping; });
    addField(form, tr("internal stiffness"), 0.0, 1e9, 1,
             [](M& m) -> double& { return m.internal.stiffness; });
    addField(form, tr("internal damping"), 0.0, 1e9, 2, [](M& m) -> double& { return m.internal.damping; });
    addField(form, tr("particle mass (kg)"), 1e-6, 1e6, 3, [](M& m) -> double& { return m.particle_mass; });
    addField(form, tr("material stiffness"), 0.0, 1e9, 1, [](M& m) -> double& { return m.stiffness; });
    addField(form, tr("damping ratio"), 0.0, 10.0, 3, [](M& m) -> double& { return m.damping_ratio; });
    addField(form, tr("density (kg/m²)"), 1e-6, 1e6, 3, [](M& m) -> double& { return m.density; });
    addField(form, tr("external factor"), 0.0, 10.0, 3, [](M& m) -> double& { return m.external_factor; });
    mStretch = new QCheckBox(tr("stretch limit"));
    form->addRow(QString(), mStretch);
    addField(form, tr("stretch stiffness ×"), 0.0, 1e6, 2,
             [](M& m) -> double& { return m.stretch_stiffness_factor; });
    addField(form, tr("stretch damping ×"), 0.0, 1e6, 2,
             [](M& m) -> double& { return m.stretch_damping_factor; });
    // Body models on top of the springs: the preview's bodies start with them (the asset's model).
    addField(form, tr("gas pressure (N/m)"), 0.0, 1e9, 1, [](M& m) -> double& { return m.pressure; });
    addField(form, tr("shape matching"), 0.0, 1.0, 3, [](M& m) -> double& { return m.shape_stiffness; });
    addField(form, tr("shape squash"), 0.0, 1.0, 3, [](M& m) -> double& { return m.shape_linear; });

    connect(mMode, &QComboBox::currentIndexChanged, this, [this] {
        meshgen::Material m = mDocument->material();
        m.mode = static_cast<meshgen::CoefficientMode>(mMode->currentData().toInt());
        push(m);
    });
    connect(mPreset, &QComboBox::currentIndexChanged, this, [this] {
        meshgen::Material m = mDocument->material();
        m.preset = static_cast<meshgen::MaterialPreset>(mPreset->currentData().toInt());
        push(m);
    });
    connect(mStretch, &QCheckBox::toggled, this, [this](bool on) {
        meshgen::Material m = mDocument->material();
        m.stretch_limit = on;
        push(m);
    });
    connect(mDocument, &Document::materialChanged, this, &MaterialPanel::sync);
    sync();
}

void MaterialPanel::addField(QFormLayout* form, const QString& label, double low, double high, int decimals,
                             std::function<double&(meshgen::Material&)> value)
{
    auto* box = new QDoubleSpinBox;
    box->setRange(low, high);
    box->setDecimals(decimals);
    // Typing changes the material as it goes; one field's edit until it loses focus is one undo step.
    box->setKeyboardTracking(true);
    form->addRow(label, box);
    mFields.push_back({box, value});
    connect(box, &QDoubleSpinBox::valueChanged, this,
            [this, value, label, session = trackEditSessions(box)](double v) {
                meshgen::Material m = mDocument->material();
                value(m) = v;
                mDocument->undoStack()->push(new ChangeMaterial(mDocument, m, label, session()));
            });
}

void MaterialPanel::sync()
{
    meshgen::Material m = mDocument->material();
    {
        const QSignalBlocker blocker(mMode);
        mMode->setCurrentIndex(mMode->findData(static_cast<int>(m.mode)));
    }
    {
        const QSignalBlocker blocker(mPreset);
        mPreset->setCurrentIndex(mPreset->findData(static_cast<int>(m.preset)));
        mPreset->setEnabled(m.mode == meshgen::CoefficientMode::preset);
    }
    {
        const QSignalBlocker blocker(mStretch);
        mStretch->setChecked(m.stretch_limit);
    }
    for (const Field& field : mFields) {
        const QSignalBlocker blocker(field.box);
        field.box->setValue(field.value(m));
    }
}

void MaterialPanel::push(const meshgen::Material& material)
{
    mDocument->undoStack()->push(new ChangeMaterial(mDocument, material));
}

} // namespace meko::editor
