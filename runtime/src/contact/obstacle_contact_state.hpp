#pragma once

// What the obstacle pass keeps per body (world_obstacle_contacts.cpp): the particle boxes it found,
// for body contact to reuse, and far-field skipping's clearances.

#include <cstdint>
#include <vector>

#include "meko/world.hpp"

namespace meko {

struct ObstacleContactState {
    // Each body's particle boxes (swept, end) as the obstacle pass found them, valid when
    // bounds_step equals the world's step count (the pass moved nothing of the body this step).
    std::vector<Box> swept, end;
    std::vector<std::uint64_t> bounds_step;
    // Far-field skipping: per body, how much farther (m) its particles may drift before its swept
    // box, grown by the contact reach, can touch an obstacle segment's box (0 when unknown), and the
    // step the pass last skipped the body on that account.
    std::vector<double> clearance;
    std::vector<std::uint64_t> clear_step;
    std::vector<Vec2> start_centres; // centre at the step's start, for bodies near obstacles

    template <class Visit>
    void per_body(Visit&& visit)
    {
        visit(swept, Box{});
        visit(end, Box{});
        visit(bounds_step, ~std::uint64_t{0});
        visit(clearance, 0.0);
        visit(clear_step, ~std::uint64_t{0});
        visit(start_centres, Vec2{});
    }
};

} // namespace meko
