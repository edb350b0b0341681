#pragma once

// Shared test helpers: the sample hulls and hand-made assets.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen::test {

// Every samples/hulls/*.hull.json, read and validated, sorted by file name.
inline std::vector<HullSource> sample_hulls()
{
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(MEKO_SAMPLES_DIR) + "/hulls"))
        if (entry.path().string().ends_with(".hull.json")) paths.push_back(entry.path());
    std::sort(paths.begin(), paths.end());
    std::vector<HullSource> hulls;
    for (const auto& p : paths) hulls.push_back(read_hull_file(p));
    return hulls;
}

// A hull source with default material and options.
inline HullSource hull_of(std::string name, std::vector<Vec2> polygon)
{
    HullSource source;
    source.name = std::move(name);
    source.hull = std::move(polygon);
    return source;
}

// An asset with unit masses and unit-stiffness springs over `positions`.
inline Asset asset_of(std::vector<Vec2> positions,
                      const std::vector<std::pair<std::uint32_t, std::uint32_t>>& springs,
                      std::vector<AssetTriangle> triangles = {})
{
    Asset asset;
    asset.name = "hand-made";
    asset.positions = std::move(positions);
    asset.masses.assign(asset.positions.size(), 1.0);
    for (auto [i, j] : springs) {
        AssetSpring s;
        s.i = i;
        s.j = j;
        s.rest_length = length(asset.positions[i] - asset.positions[j]);
        s.stiffness = 1.0;
        asset.springs.push_back(s);
    }
    asset.triangles = std::move(triangles);
    return asset;
}

} // namespace meko::meshgen::test
