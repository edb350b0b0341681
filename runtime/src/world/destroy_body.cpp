// World::destroy_body: the body's ranges leave every array, later bodies move down, and what is
// derived from the ranges (spring incidence, force blocks, spring runs) is rebuilt. Capacity stays,
// so adding a body no larger afterwards allocates nothing.

#include <algorithm>

#include "world/capacity.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

using Removed = WorldState::Removed;

template <class T>
void erase(std::vector<T>& v, Removed range)
{
    erase_entries(v, range.first, range.count);
}

template <class T>
void erase_at(std::vector<T>& v, std::uint32_t index)
{
    v.erase(v.begin() + index);
}

} // namespace

void WorldState::destroy_body(std::uint32_t index)
{
    wake_island(index); // what rested on it falls
    ++mLayoutVersion;
    const Body gone = mBodies[index];
    const Removed particles{gone.first_particle, gone.particle_count};
    const Removed springs{gone.first_spring, gone.spring_count};
    const Removed stretch{gone.first_stretch, gone.stretch_limit ? gone.spring_count : 0};
    const Removed hull{gone.first_hull, gone.hull_count};
    const Removed triangles{gone.first_triangle, gone.triangle_count};
    const Removed in_bodies{index, 1};
    erase_body_joints(index, particles, springs);
    drop_external_forces(particles);
    erase_particles(particles, springs);
    erase_springs(springs, stretch, particles);
    erase_hull(hull, springs, particles);
    erase(mTriangles, triangles);
    for (AssetTriangle& t : mTriangles)
        t = {particles.moved(t.a), particles.moved(t.b), particles.moved(t.c)};
    erase_body_models(index, particles);
    erase_stage_arrays(in_bodies, particles, hull);
    // What is not one entry per body: island roots and the sweep order name bodies.
    for (std::uint32_t& root : mSleep.island) root = in_bodies.moved(root); // the woken island held no other
    std::erase(mContacts.order, index);
    for (std::uint32_t& b : mContacts.order) b = in_bodies.moved(b);
    // Contacts, pairs and rooms are this step's, found again from the bodies left.
    mContacts.contacts.clear();
    for (auto& out : mContacts.worker_contacts) out.clear();
    mContacts.pairs.clear();
    mContacts.chunks.clear();
    mContacts.apart = false;
    mSleep.awake_ranges_stale = true;
    erase_at(mBodies, index);
    erase_at(mTextures, index);
    for (std::uint32_t k = index; k < mBodies.size(); ++k) {
        Body& body = mBodies[k];
        body.first_particle -= particles.count;
        body.first_spring -= springs.count;
        body.first_stretch -= stretch.count;
        body.first_hull -= hull.count;
        body.first_triangle -= triangles.count;
        mBodySlots.index[body.id.slot] = k;
    }
    mBodySlots.release(gone.id.slot);
    rebuild_spring_incidence();
    choose_substeps();
    mBodyContact = mDef.contact.bodies && (mBodies.size() >= 2 || mDef.contact.self);
    resize_scratch();
    refresh_events(); // its pairs end without an event
}

void WorldState::drop_external_forces(Removed particles)
{
    std::size_t kept = 0;
    for (const std::uint32_t p : mForcedParticles) {
        if (p >= particles.first && p < particles.end()) continue; // erased with the particle
        mForcedParticles[kept++] = particles.moved(p);
    }
    mForcedParticles.resize(kept);
}

void WorldState::erase_particles(Removed particles, Removed springs)
{
    for (auto* v : {&mX, &mY, &mVX, &mVY, &mInvMass, &mMass, &mFX, &mFY, &mExtFX, &mExtFY})
        erase(*v, particles);
    erase(mForced, particles);
    mScratch.erase(particles.first, particles.count, springs.first, springs.count);
}

void WorldState::erase_springs(Removed springs, Removed stretch, Removed particles)
{
    for (auto* v : {&mSpringI, &mSpringJ}) {
        erase(*v, springs);
        for (std::uint32_t& p : *v) p = particles.moved(p);
    }
    for (auto* v : {&mRest, &mStiffness, &mDamping, &mSpringFX, &mSpringFY}) erase(*v, springs);
    erase(mKind, springs);
    erase(mStretchStiffness, stretch);
    erase(mStretchDamping, stretch);
}

void WorldState::erase_hull(Removed hull, Removed springs, Removed particles)
{
    erase(mHull, hull);
    for (std::uint32_t& p : mHull) p = particles.moved(p);
    erase(mHullSprings, hull);
    for (std::uint32_t& s : mHullSprings)
        if (s != no_spring) s = springs.moved(s);
    erase(mHullRest, hull);
}

void WorldState::erase_body_models(std::uint32_t index, Removed particles)
{
    const Removed body{index, 1};
    std::erase(mModels.pressure_bodies, index);
    for (std::uint32_t& b : mModels.pressure_bodies) b = body.moved(b);
    const auto match = std::find_if(mModels.shape_matches.begin(), mModels.shape_matches.end(),
                                    [&](const ShapeMatch& m) { return m.body == index; });
    if (match != mModels.shape_matches.end()) {
        const Removed rest{match->first_rest, particles.count};
        erase(mModels.shape_rest_x, rest);
        erase(mModels.shape_rest_y, rest);
        mModels.shape_matches.erase(match);
        for (ShapeMatch& m : mModels.shape_matches) m.first_rest = rest.moved(m.first_rest);
    }
    for (ShapeMatch& m : mModels.shape_matches) m.body = body.moved(m.body);
}

void WorldState::rebuild_spring_incidence()
{
    for (auto* v : {&mAsIStart, &mAsI, &mAsJStart, &mAsJ}) v->clear();
    mForceBlocks.clear();
    mSpringRuns.clear();
    mLargeBody = false;
    for (std::uint32_t k = 0; k < mBodies.size(); ++k) add_spring_incidence(mBodies[k], k);
}

} // namespace meko
