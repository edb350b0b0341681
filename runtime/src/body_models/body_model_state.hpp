#pragma once

// What the body models keep: gas pressure (body_pressure.cpp) on the bodies listed, shape matching
// (body_shape_matching.cpp) with each matched body's rest offsets.

#include <cstdint>
#include <vector>

namespace meko {

struct ShapeMatch {
    std::uint32_t body = 0;
    std::uint32_t first_rest = 0; // the body's rest offsets in shape_rest_x/y, one per particle
    double aqq_xx = 0.0, aqq_xy = 0.0, aqq_yy = 0.0; // (sum m q q^T)^-1, symmetric
};

struct BodyModelState {
    std::vector<std::uint32_t> pressure_bodies;   // bodies with gas, in body order
    std::vector<double> gas_stiffness;            // per body: implicit-euler's h^2 dp/dA (0 without gas)
    std::vector<double> area_grad_x, area_grad_y; // per hull entry: dA/dx of its body's area (xpbd, implicit)
    std::vector<ShapeMatch> shape_matches;        // in body order
    std::vector<double> shape_rest_x, shape_rest_y; // rest positions relative to the centre of mass (m)

    template <class Visit>
    void per_body(Visit&& visit)
    {
        visit(gas_stiffness, 0.0);
    }
    template <class Visit>
    void per_hull(Visit&& visit)
    {
        visit(area_grad_x, 0.0);
        visit(area_grad_y, 0.0);
    }
};

} // namespace meko
