#pragma once

// Each body's largest stable step and what auto substeps keep below (world_stability.cpp).

#include <vector>

namespace meko {

struct StabilityState {
    std::vector<double> stable_step;   // per body (s), with the world's integrator
    std::vector<double> auto_step;     // per body: the step auto keeps below (s), see choose_substeps
    double shortest_stable_step = 0.0; // over bodies (s), +infinity when none limits
    double shortest_auto_step = 0.0;

    // Sized and erased from this list; add_body then sets the new body's values (from its asset).
    template <class Visit>
    void per_body(Visit&& visit)
    {
        visit(stable_step, 0.0);
        visit(auto_step, 0.0);
    }
};

} // namespace meko
