#include "greedy_spring_fan.hpp"

#include <algorithm>

#include "greedy_geometry.hpp"

namespace meko::meshgen::greedy {

SpringFans::SpringFans(std::span<const Vec2> positions) : mPositions(positions), mFans(positions.size()) {}

void SpringFans::add_spring(std::uint32_t i, std::uint32_t j)
{
    const auto insert = [this](std::uint32_t at, std::uint32_t other) {
        const Vec2 centre = mPositions[at];
        auto& fan = mFans[at];
        const auto pos =
            std::lower_bound(fan.begin(), fan.end(), other, [&](std::uint32_t a, std::uint32_t b) {
                return angle_less(centre, mPositions[a], mPositions[b]);
            });
        fan.insert(pos, other);
    };
    insert(i, j);
    insert(j, i);
}

double SpringFans::min_angle_deg(std::uint32_t at, std::uint32_t towards) const
{
    const Vec2 centre = mPositions[at];
    const auto& fan = mFans[at];
    const auto next =
        std::upper_bound(fan.begin(), fan.end(), towards, [&](std::uint32_t a, std::uint32_t b) {
            return angle_less(centre, mPositions[a], mPositions[b]);
        });
    const std::uint32_t after = next == fan.end() ? fan.front() : *next;
    const std::uint32_t before = next == fan.begin() ? fan.back() : *(next - 1);
    const Vec2 direction = mPositions[towards] - centre;
    return std::min(angle_between_deg(direction, mPositions[before] - centre),
                    angle_between_deg(direction, mPositions[after] - centre));
}

} // namespace meko::meshgen::greedy
