#include <algorithm>
#include <atomic>

#include "world/task_pool.hpp"
#include "world/world_state.hpp"

// Sleeping, Box2D's rule for soft bodies: a body whose every particle has been slower than
// sleep_speed for sleep_time, together with every body it touched (its contact island), stops
// being integrated: its velocities are zeroed (they were below sleep_speed, so nothing jumps) and
// its positions stay. A contact with an awake body, a force or a velocity set wakes the island.
// Sleeping bodies cost a box and a skipped range per step.

namespace meko {
namespace {

constexpr std::size_t body_grain = 16;
constexpr std::uint32_t range_grain = 8192; // particles per chunk, as the integrator loops

} // namespace

std::size_t WorldState::sleeping_bodies() const
{
    return mSleep.sleeping;
}

bool WorldState::block_asleep(const ForceBlock& block) const
{
    if (mSleep.sleeping == 0) return false;
    for (std::uint32_t b = block.first_body; b < block.end_body; ++b) {
        if (!mSleep.asleep[b]) return false;
    }
    return true;
}

// The awake particles as ranges of at most range_grain, cut the same way whatever the workers.
void WorldState::rebuild_awake_ranges()
{
    mSleep.awake_ranges.clear();
    const auto add = [this](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t b = begin; b < end; b += range_grain)
            mSleep.awake_ranges.push_back({b, std::min(b + range_grain, end)});
    };
    std::uint32_t begin = 0;
    bool open = false;
    for (std::size_t k = 0; k < mBodies.size(); ++k) {
        const Body& body = mBodies[k];
        if (mSleep.asleep[k] && open) {
            add(begin, body.first_particle);
            open = false;
        } else if (!mSleep.asleep[k] && !open) {
            begin = body.first_particle;
            open = true;
        }
    }
    if (open) add(begin, static_cast<std::uint32_t>(mX.size()));
    mSleep.awake_ranges_stale = false;
}

std::uint32_t WorldState::island_root(std::uint32_t body)
{
    while (mSleep.island[body] != body) {
        mSleep.island[body] = mSleep.island[mSleep.island[body]];
        body = mSleep.island[body];
    }
    return body;
}

// After a step's contacts: sleep timers of awake bodies, contact islands, and islands whose
// slowest-to-settle body has been slow for sleep_time fall asleep.
void WorldState::update_sleep(double h)
{
    if (!mDef.sleeping || mBodies.empty()) return;
    const double limit = mDef.sleep_speed * mDef.sleep_speed;
    mPool->parallel_for(mBodies.size(), mPool->grain_for(mBodies.size(), body_grain),
                        [&](std::size_t begin, std::size_t end, unsigned) {
                            for (std::size_t k = begin; k < end; ++k) {
                                if (mSleep.asleep[k]) continue;
                                const Body& body = mBodies[k];
                                double fastest = 0.0;
                                for (std::uint32_t p = body.first_particle;
                                     p < body.first_particle + body.particle_count; ++p)
                                    fastest = std::max(fastest, mVX[p] * mVX[p] + mVY[p] * mVY[p]);
                                mSleep.timer[k] = fastest < limit ? mSleep.timer[k] + h : 0.0;
                            }
                        });
    for (std::uint32_t k = 0; k < mBodies.size(); ++k) {
        if (!mSleep.asleep[k]) mSleep.island[k] = k; // asleep bodies keep their island's id
    }
    for (const EdgeContact& c : mContacts.contacts) {
        if (c.particle == no_particle) continue; // an obstacle corner: static
        const std::uint32_t a = island_root(c.particle_body);
        const std::uint32_t b = island_root(c.edge_body);
        if (a != b) mSleep.island[std::max(a, b)] = std::min(a, b);
    }
    if (!mJoints.attachments.empty()) wake_attached_bodies();
    // An island's timer is its least settled body's; roots are the islands' lowest body index.
    for (std::uint32_t k = 0; k < mBodies.size(); ++k) {
        const std::uint32_t root = island_root(k);
        if (root != k) mSleep.timer[root] = std::min(mSleep.timer[root], mSleep.timer[k]);
    }
    // One pass: a body falls asleep when its island's timer is up (roots come first, so a member's
    // parent chain still leads to its root).
    for (std::uint32_t k = 0; k < mBodies.size(); ++k) {
        if (mSleep.asleep[k]) continue;
        const std::uint32_t root = island_root(k);
        if (mSleep.timer[root] >= mDef.sleep_time) fall_asleep(k, root);
    }
}

void WorldState::fall_asleep(std::uint32_t index, std::uint32_t island)
{
    const Body& body = mBodies[index];
    for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count; ++p) {
        mVX[p] = 0.0;
        mVY[p] = 0.0;
        mScratch.x0[p] = mX[p]; // the swept box and contact paths of a still body
        mScratch.y0[p] = mY[p];
    }
    mSleep.asleep[index] = 1;
    record_sleep(index, true);
    mSleep.island[index] = island;
    ++mSleep.sleeping;
    mSleep.awake_ranges_stale = true;
}

// Wakes every body of the island `body` fell asleep with (island ids are kept while asleep).
void WorldState::wake_island(std::uint32_t body)
{
    if (!mSleep.asleep[body]) return;
    mContacts.apart = false; // its room may overlap another sleeper's
    const std::uint32_t island = mSleep.island[body];
    for (std::uint32_t k = 0; k < mBodies.size(); ++k) {
        if (!mSleep.asleep[k] || mSleep.island[k] != island) continue;
        mSleep.asleep[k] = 0;
        record_sleep(k, false);
        mSleep.timer[k] = 0.0;
        --mSleep.sleeping;
    }
    mSleep.awake_ranges_stale = true;
}

void WorldState::wake(std::uint32_t body)
{
    wake_island(body);
}

// A force wakes the particle's body and, as in Box2D, restarts its sleep timer: a body held still
// by a force does not fall asleep under it (and stay deformed once the force is gone).
void WorldState::wake_particle_body(std::uint32_t particle)
{
    if (!mDef.sleeping || mBodies.empty()) return;
    const auto after = std::upper_bound(mBodies.begin(), mBodies.end(), particle,
                                        [](std::uint32_t p, const Body& b) { return p < b.first_particle; });
    const auto body = static_cast<std::uint32_t>(after - mBodies.begin() - 1);
    mSleep.timer[body] = 0.0;
    wake_island(body);
}

} // namespace meko
