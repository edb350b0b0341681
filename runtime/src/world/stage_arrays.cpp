// The stages' per-body, per-particle and per-hull arrays, sized when a body is added and erased
// when one is destroyed, from the one list each stage keeps (its per_body, per_particle and
// per_hull): an array added to a stage's list is sized and erased with no other change.

#include "world/capacity.hpp"
#include "world/task_pool.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

// Grows each listed array of `stage` to the world's counts, new entries at their start value.
template <class Stage>
void size_stage(Stage& stage, std::size_t bodies, std::size_t particles, std::size_t hull)
{
    const auto grow_to = [](std::size_t n) { return [n](auto& v, auto start) { v.resize(n, start); }; };
    if constexpr (requires { stage.per_body(grow_to(0)); }) stage.per_body(grow_to(bodies));
    if constexpr (requires { stage.per_particle(grow_to(0)); }) stage.per_particle(grow_to(particles));
    if constexpr (requires { stage.per_hull(grow_to(0)); }) stage.per_hull(grow_to(hull));
}

// Erases a destroyed body's entries from each listed array of `stage`.
template <class Stage>
void erase_stage(Stage& stage, WorldState::Removed body, WorldState::Removed particles,
                 WorldState::Removed hull)
{
    const auto cut = [](WorldState::Removed range) {
        return [range](auto& v, auto) { erase_entries(v, range.first, range.count); };
    };
    if constexpr (requires { stage.per_body(cut(body)); }) stage.per_body(cut(body));
    if constexpr (requires { stage.per_particle(cut(particles)); }) stage.per_particle(cut(particles));
    if constexpr (requires { stage.per_hull(cut(hull)); }) stage.per_hull(cut(hull));
}

} // namespace

void WorldState::size_stage_arrays()
{
    const std::size_t bodies = mBodies.size(), particles = mX.size(), hull = mHull.size();
    size_stage(mStability, bodies, particles, hull);
    size_stage(mSleep, bodies, particles, hull);
    size_stage(mModels, bodies, particles, hull);
    size_stage(mObstacleContact, bodies, particles, hull);
    size_stage(mContacts, bodies, particles, hull);
    // What is not one entry per body, particle or hull entry: room reserved so stepping never allocates.
    mSleep.awake_ranges_stale = true;
    reserve_room(mSleep.awake_ranges, particles / 8192 + bodies + 1);
    mContacts.worker_contacts.resize(mPool->workers());
    for (auto& out : mContacts.worker_contacts)
        reserve_room(out, 2 * hull / mContacts.worker_contacts.size() + 16);
    reserve_room(mContacts.pairs, 8 * bodies);
    reserve_room(mContacts.chunks, 8 * bodies / 64 + 1);
    // Room for two contacts per hull particle; the buffer grows past that only in crowded steps.
    reserve_room(mContacts.contacts, 2 * hull);
}

void WorldState::erase_stage_arrays(Removed body, Removed particles, Removed hull)
{
    erase_stage(mStability, body, particles, hull);
    erase_stage(mSleep, body, particles, hull);
    erase_stage(mModels, body, particles, hull);
    erase_stage(mObstacleContact, body, particles, hull);
    erase_stage(mContacts, body, particles, hull);
}

} // namespace meko
