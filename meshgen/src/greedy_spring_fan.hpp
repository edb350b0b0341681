#pragma once

// The springs at every particle in angular order: the greedy mesh's angle bookkeeping.

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "meko/vec2.hpp"

namespace meko::meshgen::greedy {

// For each particle, the particles it is joined to by a spring, sorted counter-clockwise by
// direction (exact comparisons), so that the springs nearest in angle to a direction are found by
// binary search.
class SpringFans {
public:
    // No springs yet between the given particles (positions in scene units).
    explicit SpringFans(std::span<const Vec2> positions);

    // Records the spring {i, j} at both of its particles.
    void add_spring(std::uint32_t i, std::uint32_t j);

    // The smallest angle, as pseudo_angle(), between the direction from particle `at` to particle
    // `towards` and the springs at `at`, measured in the plane: the angle to the nearest spring in
    // either rotational direction, which is the smaller of the two parts into which the direction
    // splits the angular sector between consecutive springs it lies in. Needs one spring at `at`.
    double min_pseudo_angle(std::uint32_t at, std::uint32_t towards) const;

    // The larger of the two parts, in degrees, into which the direction from `at` to `towards`
    // splits the sector between its neighbouring springs (above 180 in a reflex sector).
    double farther_part_deg(std::uint32_t at, std::uint32_t towards) const;

    // Number of springs at a particle: changes exactly when its angles can.
    std::size_t spring_count(std::uint32_t at) const { return mFans[at].size(); }

    // Whether a spring joins `at` and `other` (a scan of the springs at `at`).
    bool joined(std::uint32_t at, std::uint32_t other) const
    {
        return std::find(mFans[at].begin(), mFans[at].end(), other) != mFans[at].end();
    }

private:
    // The springs at `at` clockwise and counter-clockwise next to the direction towards `towards`.
    struct Neighbours {
        std::uint32_t before;
        std::uint32_t after;
    };
    Neighbours neighbours(std::uint32_t at, std::uint32_t towards) const;

    std::span<const Vec2> mPositions;
    std::vector<std::vector<std::uint32_t>> mFans;
};

} // namespace meko::meshgen::greedy
