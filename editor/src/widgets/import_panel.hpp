#pragma once

#include <QWidget>

#include "meko/import/import.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace meko::editor {

// The settings of the image or SVG being imported: threshold (images), tolerance, smoothness
// (images) and whether the underlay shows. Every change asks for a retrace at once (the hull on the
// canvas is the live outline); keyboard tracking is on, so typing retraces as it goes.
class ImportPanel : public QWidget {
    Q_OBJECT

public:
    explicit ImportPanel(QWidget* parent = nullptr);

    // Shows a new import: its file, its unit (pixel or SVG unit) and the settings it was traced
    // with, without asking for a retrace.
    void showImport(const QString& path, const char* unit, const import::TraceOptions& options);
    // Back to "nothing imported".
    void clear();
    // One line under the settings: what the last trace gave, or why it failed (in red).
    void showResult(const QString& text, bool failed);
    import::TraceOptions options() const;

    QDoubleSpinBox* thresholdBox() const { return mThreshold; }
    QDoubleSpinBox* toleranceBox() const { return mTolerance; }
    QDoubleSpinBox* smoothnessBox() const { return mSmoothness; }

signals:
    // `setting` names the changed field ("threshold", "tolerance", "smoothness").
    void retraceRequested(const meko::import::TraceOptions& options, const QString& setting);
    void underlayToggled(bool shown);

private:
    QDoubleSpinBox* addBox(const QString& setting, double low, double high, double step, int decimals);

    QLabel* mFile = nullptr;
    QDoubleSpinBox* mThreshold = nullptr;
    QDoubleSpinBox* mTolerance = nullptr;
    QDoubleSpinBox* mSmoothness = nullptr;
    QCheckBox* mUnderlay = nullptr;
    QLabel* mResult = nullptr;
};

} // namespace meko::editor
