#pragma once

// The quality metrics as labelled rows, one per row of the runtime's QualityMetrics field table
// (meko/internal/asset_fields.hpp), shared by compare, inspect and the bake reports.

#include <functional>
#include <string>
#include <vector>

#include "meko/asset.hpp"

namespace meko::cli {

// One metric: its names and how to print it.
struct MetricRow {
    std::string name;                                        // as the asset's .meko.json spells it
    std::string label;                                       // for people, with its unit
    std::function<std::string(const QualityMetrics&)> value; // rounded, or the field's text for 0
    std::function<std::string(const QualityMetrics&)> exact; // every digit, in JSON number syntax
};

// Every QualityMetrics field, in table order.
const std::vector<MetricRow>& metric_rows();

} // namespace meko::cli
