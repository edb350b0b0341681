// Tearing: after each integrator step, a tearing body loses every internal spring whose strain
// (length - rest) / rest exceeds its tear_strain, with the fill triangles on that spring's edge.
// Hull springs are kept, so the body stays one closed loop (docs/runtime.md says what tearing a
// hull would need). Removing springs is what destroy_body does for a whole body, for a few.

#include <algorithm>
#include <cmath>

#include "world/capacity.hpp"
#include "world/world_state.hpp"

namespace meko {

void WorldState::tear_body(std::uint32_t index)
{
    const Body& body = mBodies[index];
    std::vector<std::uint8_t>& on_hull = mJoints.hull_spring_scratch;
    on_hull.assign(body.spring_count, 0);
    for (std::uint32_t h = body.first_hull; h < body.first_hull + body.hull_count; ++h) {
        if (mHullSprings[h] != no_spring) on_hull[mHullSprings[h] - body.first_spring] = 1;
    }
    std::vector<std::uint32_t>& torn = mJoints.torn_scratch;
    torn.clear();
    for (std::uint32_t s = body.first_spring; s < body.first_spring + body.spring_count; ++s) {
        if (on_hull[s - body.first_spring] || !(mRest[s] > 0.0)) continue;
        const double strain = (spring_length(s) - mRest[s]) / mRest[s];
        if (!(strain > body.tear_strain)) continue;
        mJoints.torn.push_back(
            {body.id, mSpringI[s] - body.first_particle, mSpringJ[s] - body.first_particle, strain});
        torn.push_back(s);
    }
    if (!torn.empty()) remove_springs(index, torn);
}

// Removes a body's springs (world indices, ascending) and the fill triangles on their edges.
void WorldState::remove_springs(std::uint32_t index, std::span<const std::uint32_t> springs)
{
    Body& body = mBodies[index];
    const auto on_torn_edge = [&](const AssetTriangle& t) {
        for (const std::uint32_t s : springs) {
            const std::uint32_t i = mSpringI[s], j = mSpringJ[s];
            const auto edge = [&](std::uint32_t p, std::uint32_t q) {
                return (p == i && q == j) || (p == j && q == i);
            };
            if (edge(t.a, t.b) || edge(t.b, t.c) || edge(t.c, t.a)) return true;
        }
        return false;
    };
    const auto first_triangle = mTriangles.begin() + body.first_triangle;
    const auto end_triangle = first_triangle + body.triangle_count;
    const auto kept_end = std::remove_if(first_triangle, end_triangle, on_torn_edge);
    const auto triangles_gone = static_cast<std::uint32_t>(end_triangle - kept_end);
    mTriangles.erase(kept_end, end_triangle);
    body.triangle_count -= triangles_gone;

    const PlasticBody* plastic = nullptr;
    for (const PlasticBody& p : mJoints.plastic_bodies) {
        if (p.body == index) plastic = &p;
    }
    for (auto s = springs.rbegin(); s != springs.rend(); ++s) {
        const Removed spring{*s, 1};
        const std::uint32_t local = *s - body.first_spring;
        for (auto* v : {&mSpringI, &mSpringJ}) erase_entries(*v, *s, 1);
        for (auto* v : {&mRest, &mStiffness, &mDamping, &mSpringFX, &mSpringFY}) erase_entries(*v, *s, 1);
        erase_entries(mKind, *s, 1);
        if (body.stretch_limit) {
            erase_entries(mStretchStiffness, body.first_stretch + local, 1);
            erase_entries(mStretchDamping, body.first_stretch + local, 1);
        }
        if (plastic) erase_entries(mJoints.original_rest, plastic->first_rest + local, 1);
        mScratch.erase(0, 0, *s, 1);
        for (std::uint32_t& h : mHullSprings)
            if (h != no_spring) h = spring.moved(h);
    }
    const auto count = static_cast<std::uint32_t>(springs.size());
    body.spring_count -= count;
    for (std::uint32_t k = index + 1; k < mBodies.size(); ++k) {
        mBodies[k].first_spring -= count;
        if (body.stretch_limit) mBodies[k].first_stretch -= count;
        mBodies[k].first_triangle -= triangles_gone;
    }
    if (plastic) {
        for (PlasticBody& p : mJoints.plastic_bodies)
            if (p.body > index) p.first_rest -= count;
    }
    rebuild_spring_incidence();
    ++mJoints.topology_version;
}

} // namespace meko
