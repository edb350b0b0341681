#pragma once

// Each body's largest stable step and what auto substeps keep below (world_stability.cpp).

#include <vector>

namespace meko {

struct StabilityState {
    std::vector<double> stable_step;     // per body (s), with the world's integrator
    std::vector<double> auto_step;       // per body: the step auto keeps below (s), see choose_substeps
    std::vector<double> omega2, damping; // per body: its limiting mode alone (1/s^2, 1/s)
    std::vector<double> joint_omega2, joint_damping; // per body: what its attachments add
    double shortest_stable_step = 0.0;               // over bodies (s), +infinity when none limits
    double shortest_auto_step = 0.0;

    // Sized and erased from this list; add_body then sets the new body's values (from its asset).
    template <class Visit>
    void per_body(Visit&& visit)
    {
        visit(stable_step, 0.0);
        visit(auto_step, 0.0);
        visit(omega2, 0.0);
        visit(damping, 0.0);
        visit(joint_omega2, 0.0);
        visit(joint_damping, 0.0);
    }
};

} // namespace meko
