#include "import_panel.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>

#include <initializer_list>
#include <utility>

namespace meko::editor {

ImportPanel::ImportPanel(QWidget* parent) : QWidget(parent)
{
    auto* form = new QFormLayout(this);
    form->setContentsMargins(6, 6, 6, 6);
    mFile = new QLabel;
    mFile->setWordWrap(true);
    form->addRow(tr("file"), mFile);
    mThreshold = addBox(QStringLiteral("threshold"), 0.01, 1.0, 0.05, 2);
    form->addRow(tr("threshold (alpha)"), mThreshold);
    mTolerance = addBox(QStringLiteral("tolerance"), 0.0, 1000.0, 0.5, 2);
    // 0, the importer's default, is a tolerance relative to the picture (1/500 of its longer side).
    mTolerance->setSpecialValueText(tr("auto (1/500 of the picture)"));
    form->addRow(tr("tolerance"), mTolerance);
    mSmoothness = addBox(QStringLiteral("smoothness"), 0.0, 1.33, 0.1, 2);
    form->addRow(tr("smoothness"), mSmoothness);
    mUnderlay = new QCheckBox(tr("show the image behind the hull"));
    mUnderlay->setChecked(true);
    form->addRow(QString(), mUnderlay);
    connect(mUnderlay, &QCheckBox::toggled, this, &ImportPanel::underlayToggled);
    mResult = new QLabel;
    mResult->setWordWrap(true);
    form->addRow(mResult);
    clear();
}

QDoubleSpinBox* ImportPanel::addBox(const QString& setting, double low, double high, double step,
                                    int decimals)
{
    auto* box = new QDoubleSpinBox;
    box->setRange(low, high);
    box->setSingleStep(step);
    box->setDecimals(decimals);
    box->setKeyboardTracking(true);
    box->setObjectName(setting);
    connect(box, &QDoubleSpinBox::valueChanged, this,
            [this, setting] { emit retraceRequested(options(), setting); });
    return box;
}

void ImportPanel::showImport(const QString& path, const char* unit, const import::TraceOptions& options)
{
    mFile->setText(QFileInfo(path).fileName());
    mFile->setToolTip(path);
    for (auto [box, value] :
         {std::pair{mThreshold, options.threshold}, std::pair{mTolerance, options.tolerance},
          std::pair{mSmoothness, options.smoothness}}) {
        const QSignalBlocker blocker(box);
        box->setValue(value);
    }
    mTolerance->setSuffix(QStringLiteral(" ") + QString::fromUtf8(unit));
    // An SVG file is rendered and traced as an image is: every setting applies to both.
    mThreshold->setEnabled(true);
    mSmoothness->setEnabled(true);
    mTolerance->setEnabled(true);
    mUnderlay->setEnabled(true);
    showResult(QString(), false);
}

void ImportPanel::clear()
{
    mFile->setText(tr("nothing imported (File → Import Image/SVG…)"));
    mFile->setToolTip(QString());
    for (QWidget* w : std::initializer_list<QWidget*>{mThreshold, mTolerance, mSmoothness, mUnderlay})
        w->setEnabled(false);
    showResult(QString(), false);
}

void ImportPanel::showResult(const QString& text, bool failed)
{
    mResult->setStyleSheet(failed ? QStringLiteral("color: #c02020") : QString());
    mResult->setText(text);
}

import::TraceOptions ImportPanel::options() const {import::TraceOptions options;
options.threshold = mThreshold->value();
options.tolerance = mTolerance->value();
options.smoothness = mSmoothness->value();
return options;
} // namespace meko::editor

} // namespace meko::editor
