// Plasticity (joint.hpp): after each integrator step, a plastic body's springs strained beyond the
// yield move their rest lengths toward the length at which they would be strained exactly at the
// yield, at the creep rate, never further than the limit from where they started. What remembers
// the rest shape follows: the drawn outline's rest lengths (hull springs), the gas's rest area (the
// same rule on the area's strain) and shape matching's rest offsets (body_shape_matching.cpp).

#include <algorithm>
#include <cmath>

#include "world/world_state.hpp"

namespace meko {
namespace {

// The rule on one rest value: toward the value whose strain would be the yield, clamped.
double yielded(double rest, double now, double original, const Plasticity& rule, double rate)
{
    const double strain = (now - rest) / rest;
    if (!(std::abs(strain) > rule.yield_strain)) return rest;
    const double at_yield = now / (1.0 + std::copysign(rule.yield_strain, strain));
    const double moved = rest + rate * (at_yield - rest);
    return std::clamp(moved, original * (1.0 - rule.limit), original * (1.0 + rule.limit));
}

} // namespace

void WorldState::yield_body(const PlasticBody& plastic, double h)
{
    Body& body = mBodies[plastic.body];
    const Plasticity& rule = body.plasticity;
    const double rate = std::min(1.0, rule.creep * h);
    bool changed = false;
    for (std::uint32_t k = 0; k < body.spring_count; ++k) {
        const std::uint32_t s = body.first_spring + k;
        if (!(mRest[s] > 0.0)) continue;
        const double rest =
            yielded(mRest[s], spring_length(s), mJoints.original_rest[plastic.first_rest + k], rule, rate);
        changed |= rest != mRest[s];
        mRest[s] = rest;
    }
    if (body.model.pressure > 0.0 && body.rest_area > 0.0) {
        const double area =
            yielded(body.rest_area, hull_area(plastic.body), plastic.original_area, rule, rate);
        changed |= area != body.rest_area;
        body.rest_area = area;
    }
    if (!changed) return;
    for (std::uint32_t e = body.first_hull; e < body.first_hull + body.hull_count; ++e) {
        if (mHullSprings[e] != no_spring) mHullRest[e] = mRest[mHullSprings[e]];
    }
    if (body.model.shape_stiffness > 0.0) yield_shape(plastic, h);
    ++mJoints.rest_version;
}

} // namespace meko
