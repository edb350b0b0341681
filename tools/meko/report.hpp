#pragma once

// The bake report: one result per input and algorithm, written as JSON, CSV or Markdown.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "meko/asset.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace meko::cli {

// The outcome of baking one input with one algorithm.
struct BakeResult {
    std::string input;     // hull file path as given
    std::string algorithm; // algorithm name
    bool ok = false;
    std::string error;                // one-line reason when !ok
    std::vector<std::string> outputs; // files written
    QualityMetrics metrics;           // when ok
    meshgen::Sag sag;                 // when ok: how the body rests on a floor (predicted_sag)
    std::string sag_warning;          // a preset the mesh could not carry: what it sags instead
};

// Writes the report atomically; the format follows the extension (.json, .csv or .md).
// Throws meko::Error for any other extension.
void write_report(const std::filesystem::path& path, const std::vector<BakeResult>& results);

// {"fraction": 0.02, "rests": true}, the fraction null for a body that does not rest (reports, inspect).
nlohmann::json sag_json(const meshgen::Sag& sag);

// Whether `path` has an extension write_report understands.
bool is_report_path(const std::filesystem::path& path);

} // namespace meko::cli
