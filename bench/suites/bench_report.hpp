#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace meko::bench {

// How much work a `meko bench` run does: a seconds-long check of the harness (tests), the quick
// subset (under two minutes), or the full run that regenerates the committed results.
enum class Scale { smoke, quick, full };

// "smoke", "quick" or "full".
const char* to_string(Scale scale);

// One row of the summary table printed at the end of a run.
struct SummaryRow {
    std::string suite;  // suite name, e.g. "peers"
    std::string metric; // what was measured, in words
    std::string value;  // the number with its unit
};

// The facts that make a timing reproducible: machine, build and source revision.
nlohmann::json machine_facts();

// Wraps a suite's records in the result envelope shared by every result file:
// {"format": "meko-bench", "version": 1, "suite", "scale", "machine", "parameters", "records"}.
nlohmann::json result_document(const std::string& suite, Scale scale, nlohmann::json parameters,
                               nlohmann::json records);

// Writes a result document as <dir>/<suite>.json, atomically; returns the path.
std::filesystem::path write_result(const std::filesystem::path& dir, const nlohmann::json& document);

// Formats a number with `digits` significant digits.
std::string format_number(double value, int digits = 3);

} // namespace meko::bench
