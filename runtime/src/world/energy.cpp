#include <cmath>

#include "world/world_state.hpp"

namespace meko {

double WorldState::kinetic_energy() const
{
    double sum = 0.0;
    for (std::size_t p = 0; p < mX.size(); ++p) sum += 0.5 * mMass[p] * (mVX[p] * mVX[p] + mVY[p] * mVY[p]);
    return sum;
}

// Gravity's potential -m g.p (zero at the origin) plus each spring's k (l - d)^2 / 2, with the
// stretch stiffness while a stretch-limited spring is longer than its rest length, plus the energy of
// each body's gas (body_pressure.cpp).
double WorldState::potential_energy() const
{
    double sum = 0.0;
    for (std::size_t p = 0; p < mX.size(); ++p) {
        sum -= mMass[p] * (mDef.gravity.x * mX[p] + mDef.gravity.y * mY[p]);
    }
    for (const Body& b : mBodies) {
        for (std::uint32_t k = 0; k < b.spring_count; ++k) {
            const std::uint32_t s = b.first_spring + k;
            const double stretch = spring_length(s) - mRest[s];
            const double stiffness =
                b.stretch_limit && stretch > 0.0 ? mStretchStiffness[b.first_stretch + k] : mStiffness[s];
            sum += 0.5 * stiffness * stretch * stretch;
        }
    }
    return sum + gas_energy();
}

} // namespace meko
