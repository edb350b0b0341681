#include "angle_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace meko::editor {
namespace {

double angleAt(Vec2 apex, Vec2 a, Vec2 b)
{
    const Vec2 u = a - apex;
    const Vec2 v = b - apex;
    return std::atan2(std::abs(cross(u, v)), dot(u, v)) * 180.0 / std::numbers::pi;
}

} // namespace

std::vector<double> triangleAnglesDeg(const Asset& asset)
{
    std::vector<double> angles;
    angles.reserve(asset.triangles.size() * 3);
    for (const AssetTriangle& t : asset.triangles) {
        const Vec2 a = asset.positions.at(t.a);
        const Vec2 b = asset.positions.at(t.b);
        const Vec2 c = asset.positions.at(t.c);
        angles.push_back(angleAt(a, b, c));
        angles.push_back(angleAt(b, c, a));
        angles.push_back(angleAt(c, a, b));
    }
    return angles;
}

std::array<int, angleBinCount> angleHistogram(const std::vector<double>& anglesDeg)
{
    std::array<int, angleBinCount> bins{};
    for (double angle : anglesDeg) {
        const int bin =
            std::clamp(static_cast<int>(std::floor(angle / angleBinDegrees)), 0, angleBinCount - 1);
        ++bins[static_cast<std::size_t>(bin)];
    }
    return bins;
}

} // namespace meko::editor
