#pragma once

#include <QFrame>

#include <functional>

#include "meko/meshgen/meshgen.hpp"
#include "meko/scene.hpp"
#include "mesh_job.hpp"

class QChart;
class QBarSet;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTableWidget;
class QToolButton;

namespace meko::editor {

class Document;
class MeshView;

// One mesh comparison pane: an algorithm and its parameters, the mesh drawn with springs by kind,
// the metrics of `meko compare` and a histogram of fill-triangle angles. The mesh is regenerated
// by a MeshJob (on a worker thread) whenever the hull, the material or a parameter changes.
class MeshPane : public QFrame {
    Q_OBJECT

public:
    MeshPane(Document* document, meshgen::Algorithm algorithm, QWidget* parent = nullptr);

    meshgen::Algorithm algorithm() const { return mAlgorithm; }
    void setAlgorithm(meshgen::Algorithm algorithm);
    // True while a generation is running or queued.
    bool isGenerating() const;
    // The latest applied result (no asset when the hull is not meshable or baking failed).
    const MeshResult& result() const { return mResult; }
    MeshView* view() const { return mView; }
    // How the preview draws this pane's bodies' outlines (perimeter or area keeping, or none).
    ShapeKeeping keeping() const;
    void setKeeping(ShapeKeeping keeping);
    QTableWidget* metricsTable() const { return mMetrics; }

public slots:
    // Queues a regeneration from the document's current state.
    void requestMesh();
    // Starts or stops animating the mesh's floppy mode.
    void setAnimateFloppy(bool animate);

signals:
    // A new result was applied.
    void meshUpdated();
    // The user asked to export this pane's mesh.
    void exportRequested(MeshPane* pane);
    // The keeping choice changed.
    void keepingChanged();

private:
    void applyResult(const MeshResult& result);
    void showMetrics();
    void showHistogram();
    void syncParameters();
    // Applies an edit of one meshing option as an undoable change; edits of `field` in one spin-box
    // session merge.
    void parameterEdited(const QString& field, int session,
                         const std::function<void(meshgen::MeshOptions&)>& edit);
    void updateParameterVisibility();

    Document* mDocument;
    meshgen::Algorithm mAlgorithm;
    MeshJob mJob;
    MeshResult mResult;

    QComboBox* mAlgorithmBox = nullptr;
    QComboBox* mKeepingBox = nullptr;
    QComboBox* mFinishBox = nullptr; // greedy finish (cdt, greedy, none)
    int mFinishEdits = 0;            // undo session of each greedy finish choice
    QDoubleSpinBox* mMinAngle = nullptr;
    QDoubleSpinBox* mRefineAngle = nullptr;
    QDoubleSpinBox* mMaxEdge = nullptr;
    QSpinBox* mLloyd = nullptr;
    QDoubleSpinBox* mSpacing = nullptr;
    QList<QWidget*> mGreedyWidgets;
    QList<QWidget*> mRefinedWidgets;
    QToolButton* mFloppyButton = nullptr;
    QLabel* mStatus = nullptr;
    MeshView* mView = nullptr;
    QTableWidget* mMetrics = nullptr;
    QChart* mChart = nullptr;
    QBarSet* mBars = nullptr;
};

} // namespace meko::editor
