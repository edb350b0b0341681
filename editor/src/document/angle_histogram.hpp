#pragma once

#include <array>
#include <vector>

#include "meko/asset.hpp"

namespace meko::editor {

// Width of one histogram bin, degrees.
inline constexpr int angleBinDegrees = 10;
// Bins covering 0..180 degrees.
inline constexpr int angleBinCount = 180 / angleBinDegrees;

// Every interior angle of every fill triangle of `asset`, degrees.
std::vector<double> triangleAnglesDeg(const Asset& asset);

// How many angles fall in each 10-degree bin [10k, 10k + 10); 180 goes in the last bin.
std::array<int, angleBinCount> angleHistogram(const std::vector<double>& anglesDeg);

} // namespace meko::editor
