#include <algorithm>
#include <cmath>

#include "world/world_state.hpp"

namespace meko {

Vec2 WorldState::center_of_mass(std::uint32_t id) const
{
    const Body& b = body(id);
    Vec2 sum;
    for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p) {
        sum.x += mMass[p] * mX[p];
        sum.y += mMass[p] * mY[p];
    }
    return sum / b.mass;
}

double WorldState::hull_area(std::uint32_t id) const
{
    const auto loop = hull(id);
    // Relative to the first hull particle: far from the origin absolute coordinates make each
    // shoelace term huge and the small difference of two of them loses the body's area.
    const Vec2 origin = position(loop[0]);
    double twice = 0.0;
    for (std::size_t h = 0; h < loop.size(); ++h) {
        twice += cross(position(loop[h]) - origin, position(loop[h + 1 == loop.size() ? 0 : h + 1]) - origin);
    }
    return 0.5 * twice;
}

double WorldState::hull_perimeter(std::uint32_t id) const
{
    double sum = 0.0;
    const auto loop = hull(id);
    for (std::size_t h = 0; h < loop.size(); ++h) {
        sum += length(position(loop[(h + 1) % loop.size()]) - position(loop[h]));
    }
    return sum;
}

Vec2 WorldState::centroid(std::uint32_t id) const
{
    const auto loop = hull(id);
    // Relative to the first hull particle, so far-away bodies keep their precision.
    const Vec2 origin = position(loop[0]);
    double twice_area = 0.0;
    Vec2 moment;
    for (std::size_t h = 0; h < loop.size(); ++h) {
        const Vec2 a = position(loop[h]) - origin;
        const Vec2 b = position(loop[(h + 1) % loop.size()]) - origin;
        const double w = cross(a, b);
        twice_area += w;
        moment += (a + b) * w;
    }
    if (twice_area == 0.0) return center_of_mass(id);
    return origin + moment / (3.0 * twice_area);
}

Box WorldState::bounding_box(std::uint32_t id) const
{
    const Body& b = body(id);
    Box box{position(b.first_particle), position(b.first_particle)};
    for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p) {
        box.min = {std::min(box.min.x, mX[p]), std::min(box.min.y, mY[p])};
        box.max = {std::max(box.max.x, mX[p]), std::max(box.max.y, mY[p])};
    }
    return box;
}

} // namespace meko
