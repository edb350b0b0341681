#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <optional>
#include <vector>

#include "meko/asset.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "meko/vec2.hpp"

namespace meko::editor {

class Document;

// What a background mesh generation produced: the baked asset and what the pane shows of it,
// or the one-line reason it failed.
struct MeshResult {
    std::optional<Asset> asset;
    QString error;
    std::vector<Vec2> floppyMode;       // floppyModeToAnimate(); empty when the mesh is rigid
    std::vector<double> triangleAngles; // degrees, for the histogram
    meshgen::Sag sag;                   // how the body rests on a floor (meshgen::predicted_sag)
};

// Bakes `source` with `algorithm` and analyses the result; never throws. Runs on a worker thread.
MeshResult generateMesh(const meshgen::HullSource& source, meshgen::Algorithm algorithm);

// The floppy mode a pane animates: the first of meshgen's floppy motions, scaled so that its
// fastest particle moves at speed 1 (the view scales it by the body's size); empty when rigid.
// Computing the motions is cubic in the particle count, so it is only paid for when there is one.
std::vector<Vec2> floppyModeToAnimate(const Asset& asset);

// One pane's background mesh generation: at most one job runs; a request while it runs marks it
// pending, and when the job finishes its result is discarded as stale and a new job starts from
// the document's state then. Dragging a vertex therefore never queues more than one extra job.
class MeshJob : public QObject {
    Q_OBJECT

public:
    explicit MeshJob(const Document* document, QObject* parent = nullptr);
    // Waits for the running job: the worker holds its own copy of the hull, but the watcher must
    // not outlive its owner.
    ~MeshJob() override;

    // Asks for a mesh of the document's current state with `algorithm`.
    void request(meshgen::Algorithm algorithm);
    // True while a job is running or pending.
    bool isBusy() const { return mPending || mRunning; }

signals:
    // A worker started on the document's current state.
    void started();
    // The mesh of the document's current state, or why there is none (an unmeshable hull gives
    // its validation reason at once, without a worker).
    void finished(const MeshResult& result);

private:
    void start();

    const Document* mDocument;
    meshgen::Algorithm mAlgorithm = meshgen::Algorithm::greedy;
    QFutureWatcher<MeshResult> mWatcher;
    bool mPending = false; // a request came since the running job started
    bool mRunning = false; // a job was started and its finished signal has not arrived yet
};

} // namespace meko::editor
