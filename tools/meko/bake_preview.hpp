#pragma once

#include <filesystem>

#include "meko/asset.hpp"

namespace meko::cli {

// Writes a PNG picture of a baked asset at rest (`meko bake --preview`): fill triangles, springs
// coloured by kind (hull dark, internal orange, external green), particles; 512 px on the long side.
void write_mesh_preview(const Asset& asset, const std::filesystem::path& png);

} // namespace meko::cli
