#include <algorithm>
#include <atomic>
#include <cmath>

#include "meko/internal/collision.hpp"
#include "world/particle_bounds.hpp"
#include "world/task_pool.hpp"
#include "world/world_state.hpp"

namespace meko {
namespace {

constexpr std::size_t body_grain = 16; // bodies per chunk of the obstacle pass

// The segments whose boxes come near one body this step. Beyond `capacity` (a body lying across
// very many segments) every particle of the body is simply resolved.
struct NearbySegments {
    static constexpr int capacity = 48;
    double box[capacity][4];
    int count = 0;
    bool overflow = false;

    // Whether the box [lo, hi] overlaps one of the segments' boxes (always true on overflow).
    bool touch(Vec2 lo, Vec2 hi) const
    {
        if (overflow) return true;
        for (int k = 0; k < count; ++k) {
            if (box[k][0] <= hi.x && box[k][2] >= lo.x && box[k][1] <= hi.y && box[k][3] >= lo.y) return true;
        }
        return false;
    }
};

// The segments whose boxes overlap `swept` grown by `reach`, into `nearby`; returns the
// body's clearance when there is none: how far (m, in x or y) the box may grow before, grown by
// the reach, it touches a segment's box, at most the box's own size (a larger margin would visit
// segments for nothing). One query, over the box grown by that margin too.
double gather_nearby(const Obstacles& obstacles, double reach, const Box& swept, NearbySegments& nearby)
{
    const double margin = std::max(swept.max.x - swept.min.x, swept.max.y - swept.min.y);
    const Vec2 lo{swept.min.x - reach, swept.min.y - reach};
    const Vec2 hi{swept.max.x + reach, swept.max.y + reach};
    double gap = margin;
    const auto boxes = obstacles.boxes();
    obstacles.visit_near(
        {lo.x - margin, lo.y - margin}, {hi.x + margin, hi.y + margin}, [&](std::uint32_t k) {
            const double* s = &boxes[4 * static_cast<std::size_t>(k)];
            if (s[0] > hi.x || s[2] < lo.x || s[1] > hi.y || s[3] < lo.y) { // not near: how far
                gap = std::min(gap, std::max({s[0] - swept.max.x, swept.min.x - s[2], s[1] - swept.max.y,
                                              swept.min.y - s[3]}) -
                                        reach);
                return true;
            }
            if (nearby.count == NearbySegments::capacity) {
                nearby.overflow = true;
                return false;
            }
            std::copy_n(s, 4, nearby.box[nearby.count++]);
            return true;
        });
    // Rounding of the coordinates themselves: a few units in the last place of the largest.
    const double scale = std::max(
        {std::abs(swept.min.x), std::abs(swept.min.y), std::abs(swept.max.x), std::abs(swept.max.y)});
    return std::max(0.0, gap * (1.0 - 1e-9) - 1e-14 * scale);
}

} // namespace

// Contacts use the straight displacement of the whole step, from the start position to the
// integrator's result, whatever the integrator (the paper's model). A body whose particles' start
// and end positions (grown by the resting distance) touch no obstacle's box is skipped, and so is
// each particle of a body near obstacles whose own path is far from them: contact resolution would
// leave them as they are. Bodies are independent here, so they are split over the workers.
std::size_t WorldState::resolve_obstacle_contacts(double drift)
{
    mLastContacts = 0;
    if (mObstacles.empty()) return 0;
    if (!mKinematic.empty()) return resolve_kinematic_contacts(drift); // world_kinematic_contacts.cpp
    std::atomic<std::uint32_t> contacts{0};
    std::atomic<std::size_t> clear{0};
    mPool->parallel_for(mBodies.size(), mPool->grain_for(mBodies.size(), body_grain),
                        [&](std::size_t begin, std::size_t end, unsigned) {
                            std::uint32_t found = 0;
                            std::size_t skipped = 0;
                            for (std::size_t index = begin; index < end; ++index) {
                                found += resolve_body_obstacle_contacts(index, drift);
                                skipped += mObstacleContact.clear_step[index] == mStepCount;
                            }
                            contacts.fetch_add(found);
                            clear.fetch_add(skipped);
                        });
    mLastContacts = contacts.load();
    return clear.load();
}

// Far-field skipping: a body found clear of every obstacle keeps, as its clearance, how far its
// particles may drift (in x or in y) before its swept box, grown by the contact reach, can touch a
// segment's box. While the drift of the steps since then (the integrator's bound, plus rounding)
// stays below it, the box test would find nothing again, and the body costs one comparison.
// Anything else that moves its particles (body contact, a new obstacle) zeroes the clearance.
bool WorldState::still_clear(std::size_t index, double drift)
{
    const double used = drift * (1.0 + 1e-9) + 1e-12;
    if (!(mObstacleContact.clearance[index] > used)) return false;
    mObstacleContact.clearance[index] -= used;
    mObstacleContact.clear_step[index] = mStepCount;
    return true;
}

std::uint32_t WorldState::resolve_body_obstacle_contacts(std::size_t index, double drift)
{
    const double reach = mDef.contact.resting_distance;
    if (mSleep.asleep[index]) return 0; // still, and it was clear of obstacles when it fell asleep
    if (still_clear(index, drift)) return 0;
    const Body& body = mBodies[index];
    const std::uint32_t first = body.first_particle;
    const std::uint32_t end = first + body.particle_count;
    const ParticleBounds bounds = particle_bounds(&mScratch.x0[first], &mScratch.y0[first], &mX[first],
                                                  &mY[first], body.particle_count);
    const bool finite = all_finite(&mX[first], &mY[first], &mVX[first], &mVY[first], body.particle_count);
    NearbySegments nearby;
    // Grown by body contact's reach (never less than the resting distance): a body found clear then
    // has no obstacle corner in the box body contact grows by that reach.
    const double clear = gather_nearby(mObstacles, mContacts.reach, bounds.swept, nearby);
    if (finite && nearby.count == 0) {
        // Nothing here moves the body: body contact can take its boxes as they are.
        mObstacleContact.swept[index] = bounds.swept;
        mObstacleContact.end[index] = bounds.end;
        mObstacleContact.bounds_step[index] = mStepCount;
        mObstacleContact.clearance[index] = clear;
        return 0;
    }
    mObstacleContact.clearance[index] = 0.0;
    // The side a particle starting exactly on a segment keeps: its body's centre at the start.
    Vec2 weighted;
    double mass = 0.0;
    for (std::uint32_t p = first; p < end; ++p) {
        weighted += Vec2{mScratch.x0[p], mScratch.y0[p]} * mMass[p];
        mass += mMass[p];
    }
    const Vec2 reference = mass > 0.0 ? weighted / mass : Vec2{mScratch.x0[first], mScratch.y0[first]};
    mObstacleContact.start_centres[index] = reference; // body contact judges its moves from the same side
    std::uint32_t contacts = 0;
    for (std::uint32_t p = first; p < end; ++p) {
        if (finite &&
            !nearby.touch({std::min(mScratch.x0[p], mX[p]) - reach, std::min(mScratch.y0[p], mY[p]) - reach},
                          {std::max(mScratch.x0[p], mX[p]) + reach, std::max(mScratch.y0[p], mY[p]) + reach}))
            continue;
        const ParticleMove move =
            resolve_particle_move(mObstacles, mDef.contact, {mScratch.x0[p], mScratch.y0[p]}, {mX[p], mY[p]},
                                  {mVX[p], mVY[p]}, reference);
        mX[p] = move.position.x;
        mY[p] = move.position.y;
        mVX[p] = move.velocity.x;
        mVY[p] = move.velocity.y;
        if (move.bounces > 0) ++contacts;
    }
    return contacts;
}

} // namespace meko
