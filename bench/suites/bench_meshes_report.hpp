#pragma once

// The mesh-quality study of the meshes suite as a Markdown table and an SVG plot (no plotting
// library needed, so the committed figure is made by `meko bench --only meshes` itself).

#include <filesystem>

#include <nlohmann/json.hpp>

namespace meko::bench {

// One row per record (hull, mesh): angles, radius-edge ratio, floppy modes, predicted and measured
// stable step, drop-test errors. Written atomically.
void write_mesh_quality_table(const std::filesystem::path& path, const nlohmann::json& records);

// Two panels against the minimum triangle angle: the measured stable step relative to the cdt mesh
// of the same hull, and the drop test's largest spring strain; one colour per mesh. Written atomically.
void write_mesh_quality_plot(const std::filesystem::path& path, const nlohmann::json& records);

} // namespace meko::bench
