#pragma once

// Command-line flags that override a hull file's material and meshing options (bake, compare).

#include <optional>
#include <string>

#include "meko/meshgen/meshgen.hpp"

namespace CLI {
class App;
}

namespace meko::cli {

// Values given on the command line; unset ones keep the hull file's value.
struct MeshOverrides {
    std::optional<double> min_angle_deg;
    std::optional<std::string> greedy_finish; // "none", "greedy" or "cdt"
    std::optional<double> refine_min_angle_deg;
    std::optional<double> refine_max_edge;
    std::optional<int> lloyd_iterations;
    std::optional<double> resample_spacing;
    std::optional<std::string> coefficients; // "raw", "calibrated" or "preset"
    std::optional<std::string> preset;       // "jelly", "rubber" or "firm"; implies preset mode
    std::optional<double> sag;               // preset mode's sag fraction; implies preset mode
    std::optional<double> external_factor;
    bool stretch_limit = false;
    std::optional<double> pressure;        // N/m
    std::optional<double> shape_stiffness; // [0, 1]
    std::optional<double> shape_linear;    // [0, 1]
};

// Registers --min-angle, --greedy-finish, --refine-min-angle, --max-edge, --lloyd, --resample,
// --coefficients, --preset, --sag, --external-factor, --stretch-limit, --pressure, --shape-stiffness
// and --shape-linear on `command`.
void add_mesh_flags(CLI::App& command, MeshOverrides& overrides);

// Applies the overrides to a hull source read from a file.
void apply(const MeshOverrides& overrides, meshgen::HullSource& source);

} // namespace meko::cli
