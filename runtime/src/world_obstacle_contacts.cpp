#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "meko/internal/collision.hpp"
#include "meko/world.hpp"
#include "task_pool.hpp"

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

} // namespace

// Contacts use the straight displacement of the whole step, from the start position to the
// integrator's result, whatever the integrator (the paper's model). A body whose particles' start
// and end positions (grown by the resting distance) touch no obstacle's box is skipped, and so is
// each particle of a body near obstacles whose own path is far from them: contact resolution would
// leave them as they are. Bodies are independent here, so they are split over the workers.
void World::resolve_obstacle_contacts()
{
    mLastContacts = 0;
    if (mObstacles.empty()) return;
    std::atomic<std::uint32_t> contacts{0};
    mPool->parallel_for(mBodies.size(), mPool->grain_for(mBodies.size(), body_grain),
                        [&](std::size_t begin, std::size_t end, unsigned) {
                            std::uint32_t found = 0;
                            for (std::size_t index = begin; index < end; ++index)
                                found += resolve_body_obstacle_contacts(index);
                            contacts.fetch_add(found);
                        });
    mLastContacts = contacts.load();
}

std::uint32_t World::resolve_body_obstacle_contacts(std::size_t index)
{
    const double reach = mDef.contact.resting_distance;
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (mAsleep[index]) return 0; // still, and it was clear of obstacles when it fell asleep
    const Body& body = mBodies[index];
    const std::uint32_t first = body.first_particle;
    const std::uint32_t end = first + body.particle_count;
    Vec2 lo{inf, inf};
    Vec2 hi{-inf, -inf};
    double check = 0.0; // not finite when a position or velocity is not
    for (std::uint32_t p = first; p < end; ++p) {
        lo = {std::min({lo.x, mX0[p], mX[p]}), std::min({lo.y, mY0[p], mY[p]})};
        hi = {std::max({hi.x, mX0[p], mX[p]}), std::max({hi.y, mY0[p], mY[p]})};
        check += (mX[p] + mY[p]) + (mVX[p] + mVY[p]);
    }
    const bool finite = std::isfinite(check);
    NearbySegments nearby;
    const auto boxes = mObstacles.boxes();
    mObstacles.visit_near({lo.x - reach, lo.y - reach}, {hi.x + reach, hi.y + reach}, [&](std::uint32_t k) {
        if (nearby.count == NearbySegments::capacity) {
            nearby.overflow = true;
            return false;
        }
        std::copy_n(&boxes[4 * static_cast<std::size_t>(k)], 4, nearby.box[nearby.count++]);
        return true;
    });
    if (finite && nearby.count == 0) return 0;
    // The side a particle starting exactly on a segment keeps: its body's centre at the start.
    Vec2 weighted;
    double mass = 0.0;
    for (std::uint32_t p = first; p < end; ++p) {
        weighted += Vec2{mX0[p], mY0[p]} * mMass[p];
        mass += mMass[p];
    }
    const Vec2 reference = mass > 0.0 ? weighted / mass : Vec2{mX0[first], mY0[first]};
    mBodyStartCentres[index] = reference; // body contact judges its moves from the same side
    std::uint32_t contacts = 0;
    for (std::uint32_t p = first; p < end; ++p) {
        if (finite && !nearby.touch({std::min(mX0[p], mX[p]) - reach, std::min(mY0[p], mY[p]) - reach},
                                    {std::max(mX0[p], mX[p]) + reach, std::max(mY0[p], mY[p]) + reach}))
            continue;
        const ParticleMove move = resolve_particle_move(mObstacles, mDef.contact, {mX0[p], mY0[p]},
                                                        {mX[p], mY[p]}, {mVX[p], mVY[p]}, reference);
        mX[p] = move.position.x;
        mY[p] = move.position.y;
        mVX[p] = move.velocity.x;
        mVY[p] = move.velocity.y;
        if (move.bounces > 0) ++contacts;
    }
    return contacts;
}

} // namespace meko
