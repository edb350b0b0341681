#pragma once

#include <QWidget>

#include <functional>
#include <vector>

#include "meko/meshgen/meshgen.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;

namespace meko::editor {

class Document;

// Edits the project's material: coefficient mode, spring stiffness and damping per kind,
// masses or density, the external-spring factor and the stretch limit. Every edit is an undoable
// ChangeMaterial on the document; the fields follow the document (undo, open).
class MaterialPanel : public QWidget {
    Q_OBJECT

public:
    explicit MaterialPanel(Document* document, QWidget* parent = nullptr);

private:
    struct Field {
        QDoubleSpinBox* box;
        std::function<double&(meshgen::Material&)> value;
    };
    void addField(QFormLayout* form, const QString& label, double low, double high, int decimals,
                  std::function<double&(meshgen::Material&)> value);
    void sync();
    void push(const meshgen::Material& material);

    Document* mDocument;
    QComboBox* mMode = nullptr;
    QComboBox* mPreset = nullptr; // preset mode: jelly, rubber or firm
    QCheckBox* mStretch = nullptr;
    std::vector<Field> mFields;
};

} // namespace meko::editor
