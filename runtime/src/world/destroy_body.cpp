// World::destroy_body: the body's ranges leave every array, later bodies move down, and what is
// derived from the ranges (spring incidence, force blocks, spring runs) is rebuilt. Capacity stays,
// so adding a body no larger afterwards allocates nothing.

#include <algorithm>

#include "world/world_state.hpp"

namespace meko {
namespace {

using Removed = WorldState::Removed;

// Erases `per` entries per element of `range` from v; a vector left empty (an array the integrator
// does not use) stays empty.
template <class T>
void erase(std::vector<T>& v, Removed range, std::size_t per = 1)
{
    if (v.empty()) return;
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(per * range.first),
            v.begin() + static_cast<std::ptrdiff_t>(per * range.end()));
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
    const Body gone = mBodies[index];
    const Removed particles{gone.first_particle, gone.particle_count};
    const Removed springs{gone.first_spring, gone.spring_count};
    const Removed stretch{gone.first_stretch, gone.stretch_limit ? gone.spring_count : 0};
    const Removed hull{gone.first_hull, gone.hull_count};
    const Removed triangles{gone.first_triangle, gone.triangle_count};
    drop_external_forces(particles);
    erase_particles(particles);
    erase_springs(springs, stretch, particles);
    erase_hull(hull, springs, particles);
    erase(mTriangles, triangles);
    for (AssetTriangle& t : mTriangles) t = {particles.moved(t.a), particles.moved(t.b), particles.moved(t.c)};
    erase_body_models(index, particles);
    erase_per_body(index);
    for (std::uint32_t k = index; k < mBodies.size(); ++k) {
        Body& body = mBodies[k];
        body.first_particle -= particles.count;
        body.first_spring -= springs.count;
        body.first_stretch -= stretch.count;
        body.first_hull -= hull.count;
        body.first_triangle -= triangles.count;
        mSlotIndex[body.id.slot] = k;
    }
    free_body_id(gone.id);
    rebuild_spring_incidence();
    choose_substeps();
    mBodyContact = mDef.contact.bodies && (mBodies.size() >= 2 || mDef.contact.self);
    resize_scratch();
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

void WorldState::erase_particles(Removed particles)
{
    for (auto* v : {&mX, &mY, &mVX, &mVY, &mInvMass, &mMass, &mFX, &mFY, &mExtFX, &mExtFY, &mX0, &mY0, &mAX,
                    &mAY, &mSX, &mSY, &mSVX, &mSVY, &mKX, &mKY, &mKVX, &mKVY, &mDVX, &mDVY})
        erase(*v, particles);
    erase(mForced, particles);
    erase(mPinned, particles);
    erase(mCG, particles, 6);
    erase(mCGDiagonal, particles, 3);
}

void WorldState::erase_springs(Removed springs, Removed stretch, Removed particles)
{
    for (auto* v : {&mSpringI, &mSpringJ}) {
        erase(*v, springs);
        for (std::uint32_t& p : *v) p = particles.moved(p);
    }
    for (auto* v : {&mRest, &mStiffness, &mDamping, &mSpringFX, &mSpringFY}) erase(*v, springs);
    erase(mKind, springs);
    erase(mSpringBlocks, springs, 4);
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
    for (auto* v : {&mHullRest, &mAreaGradX, &mAreaGradY}) erase(*v, hull);
    erase(mHullEdges, hull);
    mHullEdgeArrays.resize(mHull.size()); // this step's scratch
}

void WorldState::erase_body_models(std::uint32_t index, Removed particles)
{
    const Removed body{index, 1};
    std::erase(mPressureBodies, index);
    for (std::uint32_t& b : mPressureBodies) b = body.moved(b);
    const auto match = std::find_if(mShapeMatches.begin(), mShapeMatches.end(),
                                    [&](const ShapeMatch& m) { return m.body == index; });
    if (match != mShapeMatches.end()) {
        const Removed rest{match->first_rest, particles.count};
        erase(mShapeRestX, rest);
        erase(mShapeRestY, rest);
        mShapeMatches.erase(match);
        for (ShapeMatch& m : mShapeMatches) m.first_rest = rest.moved(m.first_rest);
    }
    for (ShapeMatch& m : mShapeMatches) m.body = body.moved(m.body);
    erase_at(mGasStiffness, index);
}

void WorldState::erase_per_body(std::uint32_t index)
{
    const Removed body{index, 1};
    for (auto* v : {&mBodyStableStep, &mBodyAutoStep, &mSleepTimer, &mObstacleClearance, &mBodyRoomSlack})
        erase_at(*v, index);
    for (auto* v : {&mBodyBoxes, &mBodyEndBoxes, &mBodySwept, &mBodyEnd, &mBodyRoom}) erase_at(*v, index);
    for (auto* v : {&mBodyBoundsStep, &mBodyClearStep}) erase_at(*v, index);
    erase_at(mAsleep, index);
    erase_at(mBodyNeedsEdges, index);
    erase_at(mBodyTurn, index);
    erase_at(mBodyStartCentres, index);
    erase_at(mBodyObstacles, index);
    erase_at(mIsland, index);
    for (std::uint32_t& root : mIsland) root = body.moved(root); // the woken island held no other
    std::erase(mBodyOrder, index);
    for (std::uint32_t& b : mBodyOrder) b = body.moved(b);
    erase_at(mBodies, index);
    // Contacts, pairs and rooms are this step's, found again from the bodies left.
    mEdgeContacts.clear();
    for (auto& out : mWorkerContacts) out.clear();
    mBodyPairs.clear();
    mContactChunks.clear();
    mBodiesApart = false;
    mAwakeRangesStale = true;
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
