#pragma once

// Oracles for the importer's tests: polygon area and point-to-outline distance, computed here
// without the importer's code.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <span>
#include <string>

#include <unistd.h>

#include "meko/vec2.hpp"

namespace meko::import::test {

inline double polygon_area(std::span<const Vec2> p)
{
    double twice = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % p.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return 0.5 * twice;
}

inline double distance_to_outline(Vec2 q, std::span<const Vec2> p)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % p.size()];
        const Vec2 d = b - a;
        const double t =
            std::clamp(((q.x - a.x) * d.x + (q.y - a.y) * d.y) / (d.x * d.x + d.y * d.y), 0.0, 1.0);
        best = std::min(best, std::hypot(q.x - (a.x + t * d.x), q.y - (a.y + t * d.y)));
    }
    return best;
}

inline Vec2 centroid(std::span<const Vec2> p)
{
    double cx = 0.0, cy = 0.0, twice = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % p.size()];
        const double cross = a.x * b.y - b.x * a.y;
        twice += cross;
        cx += (a.x + b.x) * cross;
        cy += (a.y + b.y) * cross;
    }
    return {cx / (3.0 * twice), cy / (3.0 * twice)};
}

inline std::filesystem::path scratch_dir(const std::string& name)
{
    const auto dir =
        std::filesystem::temp_directory_path() / ("meko_import_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void write_text(const std::filesystem::path& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

} // namespace meko::import::test
