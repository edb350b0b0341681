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

SpringFans::Neighbours SpringFans::neighbours(std::uint32_t at, std::uint32_t towards) const
{
    const Vec2 centre = mPositions[at];
    const auto& fan = mFans[at];
    const auto next =
        std::upper_bound(fan.begin(), fan.end(), towards, [&](std::uint32_t a, std::uint32_t b) {
            return angle_less(centre, mPositions[a], mPositions[b]);
        });
    const std::uint32_t after = next == fan.end() ? fan.front() : *next;
    const std::uint32_t before = next == fan.begin() ? fan.back() : *(next - 1);
    return {before, after};
}

double SpringFans::min_pseudo_angle(std::uint32_t at, std::uint32_t towards) const
{
    const auto [before, after] = neighbours(at, towards);
    const Vec2 centre = mPositions[at];
    const Vec2 direction = mPositions[towards] - centre;
    return std::min(pseudo_angle(direction, mPositions[before] - centre),
                    pseudo_angle(direction, mPositions[after] - centre));
}

double SpringFans::farther_part_deg(std::uint32_t at, std::uint32_t towards) const
{
    const auto [before, after] = neighbours(at, towards);
    const Vec2 centre = mPositions[at];
    const Vec2 target = mPositions[towards];
    const Vec2 direction = target - centre;
    const double to_before = angle_between_deg(direction, mPositions[before] - centre);
    const double to_after = angle_between_deg(direction, mPositions[after] - centre);
    return std::max(sweep_deg(to_before, orientation(centre, mPositions[before], target)),
                    sweep_deg(to_after, orientation(centre, target, mPositions[after])));
}

} // namespace meko::meshgen::greedy
