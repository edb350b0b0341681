#include "mesh_pane.hpp"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <string_view>
#include <type_traits>

#include "angle_histogram.hpp"
#include "changeoptions.hpp"
#include "document.hpp"
#include "edit_session.hpp"
#include "flow_layout.hpp"
#include "meko/internal/asset_fields.hpp"
#include "mesh_view.hpp"

namespace meko::editor {
namespace {

QDoubleSpinBox* angleBox(double low, double high)
{
    auto* box = new QDoubleSpinBox;
    box->setRange(low, high);
    box->setDecimals(1);
    box->setSingleStep(1.0);
    box->setSuffix(QStringLiteral("°"));
    box->setKeyboardTracking(true); // typing edits as it goes, one undo step per field edit
    return box;
}

QDoubleSpinBox* lengthBox()
{
    auto* box = new QDoubleSpinBox;
    box->setRange(0.0, 1e6);
    box->setDecimals(3);
    box->setSingleStep(0.05);
    box->setSpecialValueText(QObject::tr("off"));
    box->setKeyboardTracking(true); // typing edits as it goes, one undo step per field edit
    return box;
}

QLabel* caption(const QString& text)
{
    auto* label = new QLabel(text);
    label->setStyleSheet(QStringLiteral("color: #555"));
    return label;
}

// One metric's value for the table: a count, or a number with four significant digits and its unit
// ("45 deg"), or the field's text for 0 ("not recorded").
template <class T>
QString metricText(T value, std::string_view unit, std::string_view zeroText)
{
    if (value == 0 && !zeroText.empty())
        return QString::fromUtf8(zeroText.data(), qsizetype(zeroText.size()));
    if constexpr (!std::is_floating_point_v<T>) return QString::number(value);
    QString text = QString::number(double(value), 'g', 4);
    if (!unit.empty()) text += " " + QString::fromUtf8(unit.data(), qsizetype(unit.size()));
    return text;
}

} // namespace

MeshPane::MeshPane(Document* document, meshgen::Algorithm algorithm, QWidget* parent)
    : QFrame(parent), mDocument(document), mAlgorithm(algorithm), mJob(document)
{
    setFrameShape(QFrame::StyledPanel);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);

    // The controls flow onto more rows as the pane narrows: a pane never widens the window.
    auto* controls = new FlowLayout;
    mAlgorithmBox = new QComboBox;
    for (meshgen::Algorithm a : meshgen::all_algorithms())
        mAlgorithmBox->addItem(QString::fromUtf8(meshgen::to_string(a)), static_cast<int>(a));
    mAlgorithmBox->setCurrentIndex(mAlgorithmBox->findData(static_cast<int>(algorithm)));
    controls->addWidget(mAlgorithmBox);

    mMinAngle = angleBox(0.0, 60.0);
    mMinAngle->setToolTip(tr("greedy: stop when the best candidate's minimum angle is below this"));
    mRefineAngle = angleBox(0.0, 33.0);
    mRefineAngle->setToolTip(tr("refined: Delaunay refinement angle bound"));
    mMaxEdge = lengthBox();
    mMaxEdge->setToolTip(tr("refined: longest allowed edge"));
    mLloyd = new QSpinBox;
    mLloyd->setRange(0, 100);
    mLloyd->setKeyboardTracking(true);
    mLloyd->setToolTip(tr("refined: Lloyd smoothing iterations"));
    mSpacing = lengthBox();
    mSpacing->setToolTip(tr("resample the hull to this particle spacing first"));

    mFinishBox = new QComboBox;
    mFinishBox->setObjectName("greedyFinishBox");
    mFinishBox->setToolTip(tr("greedy: how faces left open at the stop angle are finished: each by its own "
                              "constrained Delaunay triangulation, by greedy without a stop angle, or not at "
                              "all (the paper's algorithm exactly, which may leave floppy modes)"));
    for (meshgen::GreedyFinish f :
         {meshgen::GreedyFinish::cdt, meshgen::GreedyFinish::greedy, meshgen::GreedyFinish::none})
        mFinishBox->addItem(f == meshgen::GreedyFinish::none
                                ? tr("paper (no finish)")
                                : tr("finish %1").arg(QString::fromUtf8(to_string(f))),
                            static_cast<int>(f));

    // Each caption flows with its field.
    mGreedyWidgets = {FlowLayout::group({caption(tr("min")), mMinAngle}), mFinishBox};
    mRefinedWidgets = {FlowLayout::group({caption(tr("angle")), mRefineAngle}),
                       FlowLayout::group({caption(tr("edge")), mMaxEdge}),
                       FlowLayout::group({caption(tr("lloyd")), mLloyd})};
    for (QWidget* w : mGreedyWidgets + mRefinedWidgets) controls->addWidget(w);
    controls->addWidget(FlowLayout::group({caption(tr("spacing")), mSpacing}));

    mKeepingBox = new QComboBox;
    mKeepingBox->setObjectName("keepingBox");
    mKeepingBox->setToolTip(tr("How the preview draws this pane's bodies: the hull polygon, or its springs "
                               "bent to keep the rest perimeter or area (the runtime's render geometry)"));
    for (ShapeKeeping k : {ShapeKeeping::none, ShapeKeeping::perimeter, ShapeKeeping::area})
        mKeepingBox->addItem(tr("keep %1").arg(QString::fromUtf8(to_string(k))), static_cast<int>(k));
    controls->addWidget(mKeepingBox);
    connect(mKeepingBox, &QComboBox::currentIndexChanged, this, &MeshPane::keepingChanged);

    mFloppyButton = new QToolButton;
    mFloppyButton->setText(tr("Floppy"));
    mFloppyButton->setToolTip(tr("Animate the mesh's zero-energy deformation (floppy mode)"));
    mFloppyButton->setCheckable(true);
    mFloppyButton->setEnabled(false);
    controls->addWidget(mFloppyButton);
    auto* exportButton = new QToolButton;
    exportButton->setText(tr("Export…"));
    exportButton->setToolTip(tr("Export this pane's mesh as a baked asset"));
    controls->addWidget(exportButton);
    layout->addLayout(controls);

    mStatus = new QLabel;
    mStatus->setStyleSheet(QStringLiteral("color: #555"));
    layout->addWidget(mStatus);

    auto* splitter = new QSplitter(Qt::Vertical);
    mView = new MeshView;
    splitter->addWidget(mView);

    // The metrics and the histogram side by side, in a splitter of their own, each narrow enough
    // that two panes and the canvas fit a laptop screen.
    auto* details = new QSplitter(Qt::Horizontal);
    details->setChildrenCollapsible(false);
    mMetrics = new QTableWidget(0, 2);
    mMetrics->horizontalHeader()->setVisible(false);
    mMetrics->verticalHeader()->setVisible(false);
    mMetrics->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    mMetrics->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    mMetrics->verticalHeader()->setDefaultSectionSize(18);
    mMetrics->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mMetrics->setSelectionMode(QAbstractItemView::NoSelection);
    mMetrics->setMinimumSize(140, 60);
    mMetrics->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded); // every row reachable in a short pane
    mMetrics->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    details->addWidget(mMetrics);

    mChart = new QChart;
    mChart->legend()->hide();
    mChart->setTitle(tr("triangle angles (degrees)"));
    mChart->setMargins(QMargins(2, 2, 2, 2));
    mBars = new QBarSet(tr("angles"));
    mBars->setColor(QColor(70, 120, 180));
    auto* series = new QBarSeries;
    series->append(mBars);
    series->setBarWidth(0.9);
    mChart->addSeries(series);
    // Bars sit on a hidden category axis; a value axis over the same width labels the degrees.
    auto* bins = new QBarCategoryAxis;
    for (int bin = 0; bin < angleBinCount; ++bin) bins->append(QString::number(bin * angleBinDegrees));
    bins->setVisible(false);
    mChart->addAxis(bins, Qt::AlignBottom);
    series->attachAxis(bins);
    auto* degrees = new QValueAxis;
    degrees->setRange(0, 180);
    degrees->setTickCount(4);
    degrees->setLabelFormat(QStringLiteral("%d"));
    degrees->setLabelsFont(QFont(font().family(), 7));
    degrees->setGridLineVisible(false);
    mChart->addAxis(degrees, Qt::AlignBottom);
    auto* counts = new QValueAxis;
    counts->setLabelFormat(QStringLiteral("%d"));
    counts->setLabelsFont(QFont(font().family(), 7));
    mChart->addAxis(counts, Qt::AlignLeft);
    series->attachAxis(counts);
    // An empty series keeps the degree axis attached (axes without a series are not laid out).
    auto* scale = new QLineSeries;
    mChart->addSeries(scale);
    scale->attachAxis(degrees);
    scale->attachAxis(counts);
    auto* chartView = new QChartView(mChart);
    chartView->setRenderHint(QPainter::Antialiasing);
    chartView->setMinimumSize(100, 60);
    details->addWidget(chartView);
    details->setSizes({3, 2});
    splitter->setChildrenCollapsible(false);
    splitter->addWidget(details);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 1);
    layout->addWidget(splitter, 1);

    connect(&mJob, &MeshJob::started, this, [this] { mStatus->setText(tr("generating…")); });
    connect(&mJob, &MeshJob::finished, this, &MeshPane::applyResult);
    connect(mAlgorithmBox, &QComboBox::currentIndexChanged, this,
            [this] { setAlgorithm(static_cast<meshgen::Algorithm>(mAlgorithmBox->currentData().toInt())); });
    using Options = meshgen::MeshOptions;
    connect(mMinAngle, &QDoubleSpinBox::valueChanged, this,
            [this, s = trackEditSessions(mMinAngle)](double v) {
                parameterEdited(tr("min angle"), s(), [v](Options& o) { o.min_angle_deg = v; });
            });
    connect(mFinishBox, &QComboBox::currentIndexChanged, this, [this] {
        const auto finish = static_cast<meshgen::GreedyFinish>(mFinishBox->currentData().toInt());
        // Each choice is its own undo step: a new session every time.
        parameterEdited(tr("greedy finish"), ++mFinishEdits,
                        [finish](Options& o) { o.greedy_finish = finish; });
    });
    connect(mRefineAngle, &QDoubleSpinBox::valueChanged, this,
            [this, s = trackEditSessions(mRefineAngle)](double v) {
                parameterEdited(tr("refine angle"), s(), [v](Options& o) { o.refine_min_angle_deg = v; });
            });
    connect(mMaxEdge, &QDoubleSpinBox::valueChanged, this, [this, s = trackEditSessions(mMaxEdge)](double v) {
        parameterEdited(tr("max edge"), s(), [v](Options& o) { o.refine_max_edge = v; });
    });
    connect(mLloyd, &QSpinBox::valueChanged, this, [this, s = trackEditSessions(mLloyd)](int v) {
        parameterEdited(tr("Lloyd iterations"), s(), [v](Options& o) { o.lloyd_iterations = v; });
    });
    connect(mSpacing, &QDoubleSpinBox::valueChanged, this, [this, s = trackEditSessions(mSpacing)](double v) {
        parameterEdited(tr("resample spacing"), s(), [v](Options& o) { o.resample_spacing = v; });
    });
    connect(mFloppyButton, &QToolButton::toggled, this, &MeshPane::setAnimateFloppy);
    connect(exportButton, &QToolButton::clicked, this, [this] { emit exportRequested(this); });
    connect(mDocument, &Document::hullChanged, this, &MeshPane::requestMesh);
    connect(mDocument, &Document::materialChanged, this, &MeshPane::requestMesh);
    connect(mDocument, &Document::optionsChanged, this, [this] {
        syncParameters();
        requestMesh();
    });

    syncParameters();
    updateParameterVisibility();
    showMetrics();
    requestMesh();
}

void MeshPane::setAlgorithm(meshgen::Algorithm algorithm)
{
    if (algorithm == mAlgorithm) return;
    mAlgorithm = algorithm;
    const QSignalBlocker blocker(mAlgorithmBox);
    mAlgorithmBox->setCurrentIndex(mAlgorithmBox->findData(static_cast<int>(algorithm)));
    updateParameterVisibility();
    requestMesh();
}

bool MeshPane::isGenerating() const
{
    return mJob.isBusy();
}

void MeshPane::requestMesh()
{
    mJob.request(mAlgorithm);
}

void MeshPane::applyResult(const MeshResult& result)
{
    mResult = result;
    const bool floppy = !mResult.floppyMode.empty();
    mView->setFloppyMode(mResult.floppyMode);
    mFloppyButton->setEnabled(floppy);
    if (!floppy) {
        const QSignalBlocker blocker(mFloppyButton);
        mFloppyButton->setChecked(false);
    }
    mView->setAnimating(floppy && mFloppyButton->isChecked());
    QString label;
    if (mResult.asset) {
        const QualityMetrics& m = mResult.asset->metrics;
        label = tr("%1: %2 particles, %3 springs, %4 floppy")
                    .arg(QString::fromUtf8(meshgen::to_string(mAlgorithm)))
                    .arg(mResult.asset->positions.size())
                    .arg(mResult.asset->springs.size())
                    .arg(m.floppy_modes);
        mStatus->setText(m.floppy_modes > 0
                             ? tr("%1 floppy mode(s): press Floppy to see one").arg(m.floppy_modes)
                             : tr("rigid"));
    } else {
        mStatus->setText(mResult.error);
    }
    mView->setAsset(mResult.asset, mResult.asset ? label : mResult.error);
    showMetrics();
    showHistogram();
    emit meshUpdated();
}

void MeshPane::setAnimateFloppy(bool animate)
{
    if (mFloppyButton->isChecked() != animate) {
        const QSignalBlocker blocker(mFloppyButton);
        mFloppyButton->setChecked(animate);
    }
    mView->setAnimating(animate);
}

void MeshPane::showMetrics()
{
    const QualityMetrics m = mResult.asset ? mResult.asset->metrics : QualityMetrics{};
    const bool have = mResult.asset.has_value();
    QList<QPair<QString, QString>> rows;
    fields::for_each_field(fields::quality_metrics_fields, [&](const auto& field) {
        rows.append({QString::fromUtf8(field.label.data(), qsizetype(field.label.size())),
                     have ? metricText(m.*field.member, field.unit, field.zero_text) : QStringLiteral("–")});
        // The sag at rest reads best next to the stable step (both say how the material behaves).
        if (field.name == std::string_view("stable_dt"))
            rows.append({tr("sag at rest"), have ? QString::fromStdString(meshgen::sag_text(mResult.sag))
                                                 : QStringLiteral("–")});
    });
    mMetrics->setRowCount(static_cast<int>(rows.size()));
    for (int r = 0; r < rows.size(); ++r) {
        mMetrics->setItem(r, 0, new QTableWidgetItem(rows[r].first));
        auto* value = new QTableWidgetItem(rows[r].second);
        value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        mMetrics->setItem(r, 1, value);
    }
}

void MeshPane::showHistogram()
{
    const auto bins = angleHistogram(mResult.triangleAngles);
    QList<qreal> values;
    for (int count : bins) values << count;
    mBars->remove(0, mBars->count());
    mBars->append(values);
    const int highest = *std::max_element(bins.begin(), bins.end());
    auto* counts = qobject_cast<QValueAxis*>(mChart->axes(Qt::Vertical).value(0));
    if (counts) {
        counts->setRange(0, std::max(1, highest));
        counts->setTickCount(std::min(6, std::max(2, highest + 1)));
    }
}

void MeshPane::syncParameters()
{
    const meshgen::MeshOptions& o = mDocument->options();
    const QSignalBlocker b1(mMinAngle), b2(mRefineAngle), b3(mMaxEdge), b4(mLloyd), b5(mSpacing),
        b6(mFinishBox);
    mMinAngle->setValue(o.min_angle_deg);
    mFinishBox->setCurrentIndex(mFinishBox->findData(static_cast<int>(o.greedy_finish)));
    mRefineAngle->setValue(o.refine_min_angle_deg);
    mMaxEdge->setValue(o.refine_max_edge);
    mLloyd->setValue(o.lloyd_iterations);
    mSpacing->setValue(o.resample_spacing);
}

void MeshPane::parameterEdited(const QString& field, int session,
                               const std::function<void(meshgen::MeshOptions&)>& edit)
{
    // Only the edited field changes: the other boxes show rounded values of the document's.
    meshgen::MeshOptions options = mDocument->options();
    edit(options);
    mDocument->undoStack()->push(new ChangeOptions(mDocument, options, field, session));
}

ShapeKeeping MeshPane::keeping() const
{
    return static_cast<ShapeKeeping>(mKeepingBox->currentData().toInt());
}

void MeshPane::setKeeping(ShapeKeeping keeping)
{
    mKeepingBox->setCurrentIndex(mKeepingBox->findData(static_cast<int>(keeping)));
}

void MeshPane::updateParameterVisibility()
{
    for (QWidget* w : mGreedyWidgets) w->setVisible(mAlgorithm == meshgen::Algorithm::greedy);
    for (QWidget* w : mRefinedWidgets) w->setVisible(mAlgorithm == meshgen::Algorithm::refined);
}

} // namespace meko::editor
