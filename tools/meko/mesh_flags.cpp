#include "mesh_flags.hpp"

#include <CLI/CLI.hpp>

namespace meko::cli {

void add_mesh_flags(CLI::App& command, MeshOverrides& o)
{
    command
        .add_option("--min-angle", o.min_angle_deg, "greedy: stop angle in degrees (overrides the hull file)")
        ->check(CLI::Range(0.0, 60.0));
    command
        .add_option("--greedy-finish", o.greedy_finish,
                    "greedy: how faces left open at the stop angle are finished: cdt (default), greedy "
                    "(no stop angle inside them) or none (the paper's algorithm exactly; may fold)")
        ->check(CLI::IsMember({"none", "greedy", "cdt"}));
    command
        .add_option("--refine-min-angle", o.refine_min_angle_deg, "refined: minimum angle bound in degrees")
        ->check(CLI::Range(1.0, 34.0));
    command.add_option("--max-edge", o.refine_max_edge, "refined: longest edge in scene units, 0 = no bound")
        ->check(CLI::Range(0.0, meshgen::max_mesh_length));
    command.add_option("--lloyd", o.lloyd_iterations, "refined: Lloyd smoothing iterations")
        ->check(CLI::Range(0, 1000));
    command.add_option("--resample", o.resample_spacing, "resample the hull to this spacing first, 0 = off")
        ->check(CLI::Range(0.0, meshgen::max_mesh_length));
    command
        .add_option("--coefficients", o.coefficients,
                    "coefficient mode: preset (the default: stiffness from a sag), calibrated (material "
                    "stiffness and density) or raw (the paper's per-kind values)")
        ->check(CLI::IsMember({"raw", "calibrated", "preset"}));
    command
        .add_option("--preset", o.preset,
                    "material preset by sag under its own weight on a floor: jelly (4%), rubber (2%, the "
                    "default) or firm (1%); implies --coefficients preset")
        ->check(CLI::IsMember({"jelly", "rubber", "firm"}));
    command
        .add_option("--sag", o.sag,
                    "sag under its own weight as a fraction of the body's height (0.02 = 2%), instead of "
                    "the preset's; implies --coefficients preset")
        ->check(CLI::Range(0.001, 0.3));
    command
        .add_option("--external-factor", o.external_factor,
                    "external springs' coefficients relative to internal")
        ->check(CLI::Range(0.0, 1.0));
    command.add_flag("--stretch-limit", o.stretch_limit, "bake the stretch-limit feature");
    command.add_option("--pressure", o.pressure, "bake gas pressure (N/m) as the bodies' default, 0 = none")
        ->check(CLI::Range(0.0, 1e12));
    command
        .add_option("--shape-stiffness", o.shape_stiffness,
                    "bake shape matching: pull toward the rest shape per 1/60 s, 0 = off, 1 = rigid")
        ->check(CLI::Range(0.0, 1.0));
    command
        .add_option("--shape-linear", o.shape_linear,
                    "shape matching: fraction of the goal that may squash and stretch, 0 = rigid goal")
        ->check(CLI::Range(0.0, 1.0));
}

void apply(const MeshOverrides& o, meshgen::HullSource& source)
{
    meshgen::MeshOptions& options = source.options;
    meshgen::Material& material = source.material;
    if (o.min_angle_deg) options.min_angle_deg = *o.min_angle_deg;
    if (o.greedy_finish) options.greedy_finish = *meshgen::parse_greedy_finish(*o.greedy_finish);
    if (o.refine_min_angle_deg) options.refine_min_angle_deg = *o.refine_min_angle_deg;
    if (o.refine_max_edge) options.refine_max_edge = *o.refine_max_edge;
    if (o.lloyd_iterations) options.lloyd_iterations = *o.lloyd_iterations;
    if (o.resample_spacing) options.resample_spacing = *o.resample_spacing;
    if (o.coefficients) material.mode = *meshgen::parse_coefficient_mode(*o.coefficients);
    if (o.preset) {
        material.mode = meshgen::CoefficientMode::preset;
        material.preset = *meshgen::parse_material_preset(*o.preset);
        material.sag = 0.0;
    }
    if (o.sag) {
        material.mode = meshgen::CoefficientMode::preset;
        material.sag = *o.sag;
    }
    if (o.external_factor) material.external_factor = *o.external_factor;
    if (o.stretch_limit) material.stretch_limit = true;
    if (o.pressure) material.pressure = *o.pressure;
    if (o.shape_stiffness) material.shape_stiffness = *o.shape_stiffness;
    if (o.shape_linear) material.shape_linear = *o.shape_linear;
}

} // namespace meko::cli
