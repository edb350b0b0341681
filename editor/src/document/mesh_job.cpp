#include "mesh_job.hpp"

#include <QtConcurrent>

#include <algorithm>
#include <exception>

#include "angle_histogram.hpp"
#include "document.hpp"
#include "meko/meshgen/floppy_modes.hpp"

namespace meko::editor {

MeshResult generateMesh(const meshgen::HullSource& source, meshgen::Algorithm algorithm)
{
    MeshResult result;
    try {
        Asset asset = meshgen::bake(source, algorithm);
        result.triangleAngles = triangleAnglesDeg(asset);
        if (asset.metrics.floppy_modes > 0) result.floppyMode = floppyModeToAnimate(asset);
        result.sag = meshgen::predicted_sag(asset);
        result.asset = std::move(asset);
    } catch (const std::exception& error) {
        result.error = QString::fromStdString(error.what());
    }
    return result;
}

std::vector<Vec2> floppyModeToAnimate(const Asset& asset)
{
    const meshgen::FloppyModes modes = meshgen::analyse_floppy_modes(asset, meshgen::FloppyMotions::compute);
    if (modes.motions.empty()) return {};
    std::vector<Vec2> mode = modes.motions.front();
    double fastest = 0.0;
    for (Vec2 v : mode) fastest = std::max(fastest, length(v));
    for (Vec2& v : mode) v = v / fastest;
    return mode;
}

MeshJob::MeshJob(const Document* document, QObject* parent) : QObject(parent), mDocument(document)
{
    connect(&mWatcher, &QFutureWatcher<MeshResult>::finished, this, [this] {
        mRunning = false;
        if (mPending) {
            // Something changed while this ran: the result is stale, start over.
            start();
            return;
        }
        emit finished(mWatcher.result());
    });
}

MeshJob::~MeshJob()
{
    mWatcher.waitForFinished();
}

void MeshJob::request(meshgen::Algorithm algorithm)
{
    mAlgorithm = algorithm;
    mPending = true;
    if (!mRunning) start();
}

void MeshJob::start()
{
    mPending = false;
    if (!mDocument->isMeshable()) {
        MeshResult result;
        result.error = mDocument->validation().reason;
        emit finished(result);
        return;
    }
    mRunning = true;
    emit started();
    mWatcher.setFuture(QtConcurrent::run(generateMesh, mDocument->toSource(), mAlgorithm));
}

} // namespace meko::editor
