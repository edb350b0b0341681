// The names of the coefficient modes and the material presets, and the sag that defines each
// preset (docs/meshgen.md, "Presets").

#include <array>
#include <cstdio>

#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen {
namespace {

constexpr std::array coefficient_modes{CoefficientMode::raw, CoefficientMode::calibrated,
                                       CoefficientMode::preset};
constexpr std::array material_presets{MaterialPreset::jelly, MaterialPreset::rubber, MaterialPreset::firm};

} // namespace

const char* to_string(CoefficientMode mode)
{
    switch (mode) {
    case CoefficientMode::raw: return "raw";
    case CoefficientMode::calibrated: return "calibrated";
    case CoefficientMode::preset: return "preset";
    }
    return "unknown";
}

std::optional<CoefficientMode> parse_coefficient_mode(std::string_view name)
{
    for (CoefficientMode m : coefficient_modes)
        if (name == to_string(m)) return m;
    return std::nullopt;
}

const char* to_string(MaterialPreset preset)
{
    switch (preset) {
    case MaterialPreset::jelly: return "jelly";
    case MaterialPreset::rubber: return "rubber";
    case MaterialPreset::firm: return "firm";
    }
    return "unknown";
}

std::optional<MaterialPreset> parse_material_preset(std::string_view name)
{
    for (MaterialPreset p : material_presets)
        if (name == to_string(p)) return p;
    return std::nullopt;
}

std::span<const MaterialPreset> all_material_presets()
{
    return material_presets;
}

double preset_sag(MaterialPreset preset)
{
    switch (preset) {
    case MaterialPreset::jelly: return 0.04;
    case MaterialPreset::rubber: return 0.02;
    case MaterialPreset::firm: return 0.01;
    }
    return 0.03;
}

std::string sag_text(const Sag& sag)
{
    if (!sag.rests) return "collapses";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f%%", 100.0 * sag.fraction);
    return text;
}

} // namespace meko::meshgen
