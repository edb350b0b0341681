#pragma once

#include <QString>

#include <optional>
#include <vector>

#include "meko/asset.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "rigidity.hpp"

namespace meko::editor {

// What a background mesh generation produced: the baked asset and what the pane shows of it,
// or the one-line reason it failed.
struct MeshResult {
    std::optional<Asset> asset;
    QString error;
    RigidityAnalysis rigidity;          // computed only when meshgen reports floppy modes
    std::vector<double> triangleAngles; // degrees, for the histogram
};

// Bakes `source` with `algorithm` and analyses the result; never throws. Runs on a worker thread.
MeshResult generateMesh(const meshgen::HullSource& source, meshgen::Algorithm algorithm);

} // namespace meko::editor
