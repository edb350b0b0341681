#include <cmath>
#include <string>

#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen {

std::vector<Vec2> resampled_hull(std::span<const Vec2> ccw_hull, double spacing, std::string_view source)
{
    if (!(spacing > 0.0) || !std::isfinite(spacing))
        throw Error(std::string(source), "meshing.resample_spacing", "must be a positive number");
    std::vector<Vec2> out;
    for (std::size_t k = 0; k < ccw_hull.size(); ++k) {
        const Vec2 a = ccw_hull[k];
        const Vec2 b = ccw_hull[(k + 1) % ccw_hull.size()];
        const double parts = std::ceil(length(b - a) / spacing);
        if (static_cast<double>(out.size()) + parts > static_cast<double>(max_hull_vertices))
            throw Error(std::string(source), "meshing.resample_spacing",
                        "spacing " + std::to_string(spacing) + " would give more than " +
                            std::to_string(max_hull_vertices) + " hull vertices");
        const int count = std::max(1, static_cast<int>(parts));
        // Equal parts keep every original corner and spread the new particles evenly per edge.
        for (int s = 0; s < count; ++s) out.push_back(a + (b - a) * (static_cast<double>(s) / count));
    }
    return out;
}

} // namespace meko::meshgen
