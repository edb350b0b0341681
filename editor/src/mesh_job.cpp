#include "mesh_job.hpp"

#include <exception>

#include "angle_histogram.hpp"

namespace meko::editor {

MeshResult generateMesh(const meshgen::HullSource& source, meshgen::Algorithm algorithm)
{
    MeshResult result;
    try {
        Asset asset = meshgen::bake(source, algorithm);
        result.triangleAngles = triangleAnglesDeg(asset);
        // The eigen decomposition is cubic in the particle count: only pay for it when there is a mode.
        if (asset.metrics.floppy_modes > 0) result.rigidity = analyseRigidity(asset.positions, asset.springs);
        result.asset = std::move(asset);
    } catch (const std::exception& error) {
        result.error = QString::fromStdString(error.what());
    }
    return result;
}

} // namespace meko::editor
