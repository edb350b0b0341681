#pragma once

// The field tables of a hull's settings: Material, its SpringCoefficients and MeshOptions, one row
// per field with its .hull.json key and valid range, in the order the structs declare them. The
// hull reader and writer (hull_json.cpp) and validate_settings read these; docs/formats.md ("Hull
// source") lists the same keys and ranges. To add a setting: the member in meshgen.hpp, its row
// here (the build fails while a member has no row), and its line in docs/formats.md.

#include <tuple>

#include "meko/internal/asset_fields.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen::settings {

using fields::Field;
using fields::Range;

inline constexpr double max_coefficient = 1e12;
inline constexpr Range coefficient{0.0, max_coefficient};

inline constexpr auto spring_coefficients_fields = std::tuple{
    Field<SpringCoefficients, double>{"stiffness", &SpringCoefficients::stiffness, "stiffness", "N/m",
                                      coefficient},
    Field<SpringCoefficients, double>{"damping", &SpringCoefficients::damping, "damping", "N*s/m",
                                      coefficient},
};

inline constexpr auto material_fields = std::tuple{
    Field<Material, CoefficientMode>{"mode", &Material::mode, "mode"},
    Field<Material, MaterialPreset>{"preset", &Material::preset, "preset"},
    Field<Material, double>{"sag", &Material::sag, "sag", "", {0.0, 0.3}},
    Field<Material, SpringCoefficients>{"hull", &Material::hull, "hull springs"},
    Field<Material, SpringCoefficients>{"internal", &Material::internal, "internal springs"},
    Field<Material, double>{"particle_mass", &Material::particle_mass, "particle mass", "kg", {1e-9, 1e9}},
    Field<Material, double>{"stiffness", &Material::stiffness, "stiffness", "N/m", coefficient},
    Field<Material, double>{"damping_ratio", &Material::damping_ratio, "damping ratio", "", {0.0, 10.0}},
    Field<Material, double>{"density", &Material::density, "density", "kg/m^2", {1e-9, 1e9}},
    Field<Material, double>{"external_factor", &Material::external_factor, "external factor", "", {0.0, 1.0}},
    Field<Material, bool>{"stretch_limit", &Material::stretch_limit, "stretch limit"},
    Field<Material, double>{"stretch_stiffness_factor",
                            &Material::stretch_stiffness_factor,
                            "stretch stiffness factor",
                            "",
                            {1.0, 1e6}},
    Field<Material, double>{"stretch_damping_factor",
                            &Material::stretch_damping_factor,
                            "stretch damping factor",
                            "",
                            {1.0, 1e6}},
    Field<Material, double>{"pressure", &Material::pressure, "pressure", "N/m", coefficient},
    Field<Material, double>{"shape_stiffness", &Material::shape_stiffness, "shape stiffness", "", {0.0, 1.0}},
    Field<Material, double>{"shape_linear", &Material::shape_linear, "shape linear", "", {0.0, 1.0}},
};

inline constexpr auto mesh_options_fields = std::tuple{
    Field<MeshOptions, double>{"min_angle_deg", &MeshOptions::min_angle_deg, "min angle", "deg", {0.0, 60.0}},
    Field<MeshOptions, GreedyFinish>{"greedy_finish", &MeshOptions::greedy_finish, "greedy finish"},
    Field<MeshOptions, double>{
        "refine_min_angle_deg", &MeshOptions::refine_min_angle_deg, "refine angle", "deg", {1.0, 34.0}},
    Field<MeshOptions, double>{
        "refine_max_edge", &MeshOptions::refine_max_edge, "max edge", "m", {0.0, max_mesh_length}},
    Field<MeshOptions, int>{
        "lloyd_iterations", &MeshOptions::lloyd_iterations, "Lloyd iterations", "", {0.0, 1000.0}},
    Field<MeshOptions, double>{
        "resample_spacing", &MeshOptions::resample_spacing, "resample spacing", "m", {0.0, max_mesh_length}},
};

static_assert(std::tuple_size_v<decltype(spring_coefficients_fields)> ==
                  fields::member_count<SpringCoefficients>,
              "every SpringCoefficients member needs its row in spring_coefficients_fields");
static_assert(std::tuple_size_v<decltype(material_fields)> == fields::member_count<Material>,
              "every Material member needs its row in material_fields");
static_assert(std::tuple_size_v<decltype(mesh_options_fields)> == fields::member_count<MeshOptions>,
              "every MeshOptions member needs its row in mesh_options_fields");

} // namespace meko::meshgen::settings
