#pragma once

// The quality metrics as labelled table rows, shared by compare and inspect.

#include <functional>
#include <string>
#include <vector>

#include "meko/asset.hpp"

namespace meko::cli {

// One metric: its label (with unit) and how to print it.
struct MetricRow {
    std::string label;
    std::function<std::string(const QualityMetrics&)> value;
};

// Every QualityMetrics field, in the order tables show them.
const std::vector<MetricRow>& metric_rows();

} // namespace meko::cli
