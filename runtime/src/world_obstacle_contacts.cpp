#include "meko/collision.hpp"
#include "meko/world.hpp"

namespace meko {

// Contacts use the straight displacement of the whole step, from the start position to the
// integrator's result, whatever the integrator (PAPER.md section 2).
void World::resolve_obstacle_contacts()
{
    mLastContacts = 0;
    if (mObstacles.empty()) return;
    const std::size_t n = mX.size();
    for (std::size_t p = 0; p < n; ++p) {
        const ParticleMove move = resolve_particle_move(mObstacles, mDef.contact, {mX0[p], mY0[p]},
                                                        {mX[p], mY[p]}, {mVX[p], mVY[p]});
        mX[p] = move.position.x;
        mY[p] = move.position.y;
        mVX[p] = move.velocity.x;
        mVY[p] = move.velocity.y;
        if (move.bounces > 0) ++mLastContacts;
    }
}

} // namespace meko
