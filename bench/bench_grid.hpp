#pragma once

// The synthetic grid body of the runtime benchmarks (runtime_bench.cpp, step_cost.cpp). It uses only
// Asset fields every runtime version has, so step_cost.cpp still builds against an older one.

#include <cstdint>

#include "meko/asset.hpp"

namespace meko::bench {

// An n x n grid body of unit-mass particles 0.1 m apart: structural springs (hull kind on the
// border), one diagonal per cell, two fill triangles per cell, the border as the hull loop.
inline meko::Asset grid_asset(std::uint32_t n, bool with_springs)
{
    meko::Asset asset;
    asset.name = "grid";
    asset.generator = "bench-grid";
    const double spacing = 0.1;
    const double centre = 0.5 * spacing * (n - 1);
    const auto id = [n](std::uint32_t x, std::uint32_t y) { return y * n + x; };
    for (std::uint32_t y = 0; y < n; ++y) {
        for (std::uint32_t x = 0; x < n; ++x) {
            asset.positions.push_back({spacing * x - centre, spacing * y - centre});
            asset.masses.push_back(1.0);
        }
    }
    const auto spring = [&](std::uint32_t i, std::uint32_t j, meko::SpringKind kind) {
        const double rest = meko::length(asset.positions[i] - asset.positions[j]);
        asset.springs.push_back({i, j, rest, 2000.0, 10.0, 20000.0, 100.0, kind});
    };
    for (std::uint32_t y = 0; y < n; ++y) {
        for (std::uint32_t x = 0; x < n; ++x) {
            const bool border_row = y == 0 || y == n - 1;
            const bool border_column = x == 0 || x == n - 1;
            if (with_springs && x + 1 < n) {
                spring(id(x, y), id(x + 1, y),
                       border_row ? meko::SpringKind::hull : meko::SpringKind::internal);
            }
            if (with_springs && y + 1 < n) {
                spring(id(x, y), id(x, y + 1),
                       border_column ? meko::SpringKind::hull : meko::SpringKind::internal);
            }
            if (x + 1 < n && y + 1 < n) {
                if (with_springs) spring(id(x, y), id(x + 1, y + 1), meko::SpringKind::internal);
                asset.triangles.push_back({id(x, y), id(x + 1, y), id(x + 1, y + 1)});
                asset.triangles.push_back({id(x, y), id(x + 1, y + 1), id(x, y + 1)});
            }
        }
    }
    for (std::uint32_t x = 0; x + 1 < n; ++x) asset.hull.push_back(id(x, 0));
    for (std::uint32_t y = 0; y + 1 < n; ++y) asset.hull.push_back(id(n - 1, y));
    for (std::uint32_t x = n - 1; x > 0; --x) asset.hull.push_back(id(x, n - 1));
    for (std::uint32_t y = n - 1; y > 0; --y) asset.hull.push_back(id(0, y));
    asset.metrics.hull_particles = static_cast<std::uint32_t>(asset.hull.size());
    asset.metrics.added_particles = n * n - asset.metrics.hull_particles;
    return asset;
}

} // namespace meko::bench
