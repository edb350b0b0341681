#pragma once

// Shared test helpers: the sample hulls and hand-made assets.

#include <algorithm>
#include <filesystem>
#include <random>
#include <set>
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

// `count` distinct random springs between `particles` particles at random positions.
inline Asset random_framework(std::mt19937& rng, std::uint32_t particles, std::size_t count)
{
    std::uniform_real_distribution<double> coord(-1.0, 1.0);
    std::uniform_int_distribution<std::uint32_t> pick(0, particles - 1);
    std::vector<Vec2> positions;
    for (std::uint32_t k = 0; k < particles; ++k) positions.push_back({coord(rng), coord(rng)});
    std::set<std::pair<std::uint32_t, std::uint32_t>> chosen;
    const std::size_t possible = std::size_t{particles} * (particles - 1) / 2;
    while (chosen.size() < std::min(count, possible)) {
        const std::uint32_t a = pick(rng);
        const std::uint32_t b = pick(rng);
        if (a != b) chosen.insert({std::min(a, b), std::max(a, b)});
    }
    return asset_of(positions, {chosen.begin(), chosen.end()});
}

} // namespace meko::meshgen::test
