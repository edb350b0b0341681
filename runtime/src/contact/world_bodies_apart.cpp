#include <algorithm>
#include <atomic>
#include <cmath>

#include "world/particle_bounds.hpp"
#include "world/task_pool.hpp"
#include "world/world_state.hpp"

// Bodies apart: when body contact finds no pair of overlapping boxes, each body gets a room, its
// box grown by a margin shared by all (under half the smallest gap between two boxes that could
// touch), so that no two rooms overlap. While every body's boxes stay inside its room, the pair
// sweep would find nothing: the step skips it, and body contact costs one comparison per body.
// A body moved only by the integrator keeps a slack, spent by the integrator's drift bound; one
// moved by anything else (an obstacle, a corner contact) or stepped without a bound has its box
// computed and tested against its room.

namespace meko {
namespace {

constexpr std::size_t body_grain = 16;    // bodies per chunk of the room test
constexpr std::uint64_t retry_steps = 16; // steps until another try after bodies were too close

// How far apart two boxes are: the larger of their gaps in x and in y (not positive when they
// overlap). Growing both by less than half of it leaves them apart.
double separation(const Box& a, const Box& b)
{
    return std::max({b.min.x - a.max.x, a.min.x - b.max.x, b.min.y - a.max.y, a.min.y - b.max.y});
}

} // namespace

// A margin shared by every body such that the boxes grown by it do not overlap (for the pairs the
// sweep looks at, sweep_looks_at): under half the smallest separation, at most the smallest box's
// size. Zero when two such boxes are too close. mContacts.order is sorted by box min x.
double WorldState::room_margin() const
{
    double limit = INFINITY;
    for (const Box& b : mContacts.boxes)
        limit = std::min(limit, std::max(b.max.x - b.min.x, b.max.y - b.min.y));
    double closest = 2.0 * limit;
    double scale = 0.0;
    for (std::size_t i = 0; i < mContacts.order.size(); ++i) {
        const Box& box = mContacts.boxes[mContacts.order[i]];
        scale = std::max(
            {scale, std::abs(box.min.x), std::abs(box.min.y), std::abs(box.max.x), std::abs(box.max.y)});
        for (std::size_t j = i + 1; j < mContacts.order.size(); ++j) {
            const Box& other = mContacts.boxes[mContacts.order[j]];
            if (other.min.x - box.max.x >= closest) break; // and so are the boxes after it
            if (!sweep_looks_at(mContacts.order[i], mContacts.order[j]))
                continue; // waking a sleeper ends the rooms
            closest = std::min(closest, separation(box, other));
        }
    }
    // Rounding of the coordinates themselves: a few units in the last place of the largest.
    return std::max(0.0, 0.5 * closest * (1.0 - 1e-9) - 1e-14 * scale);
}

// After a pair sweep that found nothing: gives every body its room, unless bodies are too close.
void WorldState::keep_bodies_apart()
{
    if (mStepCount < mContacts.apart_retry_step || mDef.contact.self) return;
    const double margin = room_margin();
    if (!(margin > 0.0) || !std::isfinite(margin)) {
        mContacts.apart_retry_step = mStepCount + retry_steps;
        return;
    }
    for (std::size_t k = 0; k < mBodies.size(); ++k) {
        mContacts.room[k] = grown(mContacts.boxes[k], margin);
        mContacts.room_slack[k] = margin;
    }
    mContacts.apart = true;
}

// Whether every body is still inside its room after this step's moves; the pair sweep can then be
// skipped. A body found outside ends the rooms (the sweep runs, and gives new ones).
bool WorldState::bodies_still_apart(double drift)
{
    if (!mContacts.apart) return false;
    std::atomic<bool> apart{true};
    mPool->parallel_for(mBodies.size(), mPool->grain_for(mBodies.size(), body_grain),
                        [&](std::size_t begin, std::size_t end, unsigned) {
                            for (std::size_t k = begin; k < end && apart.load(std::memory_order_relaxed);
                                 ++k) {
                                if (!body_in_room(static_cast<std::uint32_t>(k), drift))
                                    apart.store(false, std::memory_order_relaxed);
                            }
                        });
    mContacts.apart = apart.load();
    return mContacts.apart;
}

bool WorldState::body_in_room(std::uint32_t k, double drift)
{
    if (mSleep.asleep[k]) return true; // a sleeping body does not move
    // Moved by the integrator alone: by at most its drift bound (plus rounding) in x and in y.
    const bool integrated_only = mObstacles.empty() || mObstacleContact.clear_step[k] == mStepCount;
    const double used = drift * (1.0 + 1e-9) + 1e-12;
    if (integrated_only && mContacts.room_slack[k] > used) {
        mContacts.room_slack[k] -= used;
        return true;
    }
    if (mObstacleContact.bounds_step[k] != mStepCount) { // the obstacle pass moved it, or did not box it
        const Body& body = mBodies[k];
        const std::uint32_t first = body.first_particle;
        // The boxes are exact for finite positions only (particle_bounds.hpp); a body that is not
        // finite ends the rooms, and the sweep does what it always did.
        if (!all_finite(&mX[first], &mY[first], &mVX[first], &mVY[first], body.particle_count)) return false;
        const ParticleBounds bounds = particle_bounds(&mScratch.x0[first], &mScratch.y0[first], &mX[first],
                                                      &mY[first], body.particle_count);
        mObstacleContact.swept[k] = bounds.swept;
        mObstacleContact.end[k] = bounds.end;
        mObstacleContact.bounds_step[k] = mStepCount;
    }
    const Box& room = mContacts.room[k];
    const Box swept = grown(mObstacleContact.swept[k], mContacts.reach);
    const bool inside = swept.min.x >= room.min.x && swept.min.y >= room.min.y && swept.max.x <= room.max.x &&
                        swept.max.y <= room.max.y;
    if (!inside) return false;
    const Box end = grown(mObstacleContact.end[k], mContacts.reach);
    mContacts.room_slack[k] = std::min(
        {end.min.x - room.min.x, end.min.y - room.min.y, room.max.x - end.max.x, room.max.y - end.max.y});
    return true;
}

} // namespace meko
