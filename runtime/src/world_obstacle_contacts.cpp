#include <algorithm>
#include <cmath>
#include <limits>

#include "meko/collision.hpp"
#include "meko/world.hpp"

namespace meko {

// Contacts use the straight displacement of the whole step, from the start position to the
// integrator's result, whatever the integrator (the paper's model). A body whose particles' start
// and end positions (grown by the resting distance) touch no obstacle's box is skipped: contact
// resolution would leave every one of its particles as it is.
void World::resolve_obstacle_contacts()
{
    mLastContacts = 0;
    if (mObstacles.empty()) return;
    const double reach = mDef.contact.resting_distance;
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (std::size_t index = 0; index < mBodies.size(); ++index) {
        const Body& body = mBodies[index];
        const std::uint32_t first = body.first_particle;
        const std::uint32_t end = first + body.particle_count;
        Vec2 lo{inf, inf};
        Vec2 hi{-inf, -inf};
        Vec2 weighted;
        double mass = 0.0;
        double check = 0.0; // not finite when a position or velocity is not
        for (std::uint32_t p = first; p < end; ++p) {
            lo = {std::min({lo.x, mX0[p], mX[p]}), std::min({lo.y, mY0[p], mY[p]})};
            hi = {std::max({hi.x, mX0[p], mX[p]}), std::max({hi.y, mY0[p], mY[p]})};
            weighted += Vec2{mX0[p], mY0[p]} * mMass[p];
            mass += mMass[p];
            check += (mX[p] + mY[p]) + (mVX[p] + mVY[p]);
        }
        if (std::isfinite(check) &&
            !mObstacles.touches_box({lo.x - reach, lo.y - reach}, {hi.x + reach, hi.y + reach}))
            continue;
        // The side a particle starting exactly on a segment keeps: its body's centre at the start.
        const Vec2 reference = mass > 0.0 ? weighted / mass : Vec2{mX0[first], mY0[first]};
        mBodyStartCentres[index] = reference; // body contact judges its moves from the same side
        for (std::uint32_t p = first; p < end; ++p) {
            const ParticleMove move = resolve_particle_move(mObstacles, mDef.contact, {mX0[p], mY0[p]},
                                                            {mX[p], mY[p]}, {mVX[p], mVY[p]}, reference);
            mX[p] = move.position.x;
            mY[p] = move.position.y;
            mVX[p] = move.velocity.x;
            mVY[p] = move.velocity.y;
            if (move.bounces > 0) ++mLastContacts;
        }
    }
}

} // namespace meko
