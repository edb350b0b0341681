#include <algorithm>
#include <cmath>

#include "meko/world.hpp"
#include "task_pool.hpp"

// PAPER.md eq. (1) with the paper's damping along the spring:
//   u = (p_i - p_j) / |p_i - p_j|,  F_i = (-k (|p_i - p_j| - d) - c (v_i - v_j).u) u,  F_j = -F_i.
// A spring of zero current length has no direction and exerts no force.
//
// Two passes, both free of write conflicts so that they vectorise and split over threads: each
// spring writes its force on i into its own slot, then each particle sums the slots of its springs
// (those where it is i, minus those where it is j) in a fixed order. The result does not depend on
// how the passes are cut into chunks.

namespace meko {
namespace {

constexpr std::size_t spring_grain = 8192;   // springs per chunk of the force pass
constexpr std::size_t particle_grain = 8192; // particles per chunk of the particle passes

// Force on particle i of one spring along d = p_i - p_j, as g * d: without a branch, so that the
// loops below vectorise (a zero-length spring has 1/len = 0 and so no force).
struct SpringState {
    double dx, dy, closing_times_len, len, inv;
};

inline SpringState spring_state(double dx, double dy, double dvx, double dvy)
{
    const double len = std::sqrt(dx * dx + dy * dy);
    const double safe = len > 0.0 ? len : 1.0;
    const double inv = (len > 0.0 ? 1.0 : 0.0) / safe;
    return {dx, dy, dvx * dx + dvy * dy, len, inv};
}

// Pointers to the springs of one stretch of a run, each array starting at its first spring.
struct SpringArrays {
    const std::uint32_t* i;
    const std::uint32_t* j;
    const double* rest;
    const double* stiffness;
    const double* damping;
    const double* stretch_stiffness; // stretch-limited runs only
    const double* stretch_damping;
    double* fx; // force on particle i (N)
    double* fy;
};

struct ParticleArrays {
    const double* x;
    const double* y;
    const double* vx;
    const double* vy;
};

// `count` plain springs: one stiffness and damping each.
void plain_spring_forces(std::size_t count, const SpringArrays& s, const ParticleArrays& p)
{
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t i = s.i[k];
        const std::uint32_t j = s.j[k];
        const SpringState st =
            spring_state(p.x[i] - p.x[j], p.y[i] - p.y[j], p.vx[i] - p.vx[j], p.vy[i] - p.vy[j]);
        const double f =
            -s.stiffness[k] * (st.len - s.rest[k]) - s.damping[k] * (st.closing_times_len * st.inv);
        const double g = f * st.inv;
        s.fx[k] = g * st.dx;
        s.fy[k] = g * st.dy;
    }
}

// The paper's stretch limit: while longer than its rest length a spring uses its (much larger)
// stretch coefficients, so it returns to rest length within a few steps.
void limited_spring_forces(std::size_t count, const SpringArrays& s, const ParticleArrays& p)
{
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t i = s.i[k];
        const std::uint32_t j = s.j[k];
        const SpringState st =
            spring_state(p.x[i] - p.x[j], p.y[i] - p.y[j], p.vx[i] - p.vx[j], p.vy[i] - p.vy[j]);
        const bool stretched = st.len > s.rest[k];
        const double stiffness = stretched ? s.stretch_stiffness[k] : s.stiffness[k];
        const double damping = stretched ? s.stretch_damping[k] : s.damping[k];
        const double f = -stiffness * (st.len - s.rest[k]) - damping * (st.closing_times_len * st.inv);
        const double g = f * st.inv;
        s.fx[k] = g * st.dx;
        s.fy[k] = g * st.dy;
    }
}

} // namespace

void World::compute_spring_forces(std::size_t begin, std::size_t end, const double* x, const double* y,
                                  const double* vx, const double* vy)
{
    // The first run that ends after `begin`; runs are sorted and cover every spring.
    auto run = std::upper_bound(mSpringRuns.begin(), mSpringRuns.end(), begin,
                                [](std::size_t s, const SpringRun& r) { return s < r.end; });
    const ParticleArrays particles{x, y, vx, vy};
    for (; run != mSpringRuns.end() && run->begin < end; ++run) {
        const std::size_t from = std::max<std::size_t>(begin, run->begin);
        const std::size_t to = std::min<std::size_t>(end, run->end);
        SpringArrays springs{mSpringI.data() + from,
                             mSpringJ.data() + from,
                             mRest.data() + from,
                             mStiffness.data() + from,
                             mDamping.data() + from,
                             nullptr,
                             nullptr,
                             mSpringFX.data() + from,
                             mSpringFY.data() + from};
        if (!run->limited) {
            plain_spring_forces(to - from, springs, particles);
        } else {
            const std::size_t stretch = run->first_stretch + (from - run->begin);
            springs.stretch_stiffness = mStretchStiffness.data() + stretch;
            springs.stretch_damping = mStretchDamping.data() + stretch;
            limited_spring_forces(to - from, springs, particles);
        }
    }
}

void World::gather_forces(std::size_t begin, std::size_t end)
{
    const double gx = mDef.gravity.x;
    const double gy = mDef.gravity.y;
    const double* sfx = mSpringFX.data();
    const double* sfy = mSpringFY.data();
    for (std::size_t p = begin; p < end; ++p) {
        double fx = mHasExternalForces ? mExtFX[p] : 0.0;
        double fy = mHasExternalForces ? mExtFY[p] : 0.0;
        for (std::uint32_t k = mAsIStart[p]; k < mAsIStart[p + 1]; ++k) {
            fx += sfx[mAsI[k]];
            fy += sfy[mAsI[k]];
        }
        for (std::uint32_t k = mAsJStart[p]; k < mAsJStart[p + 1]; ++k) {
            fx -= sfx[mAsJ[k]];
            fy -= sfy[mAsJ[k]];
        }
        mFX[p] = fx;
        mFY[p] = fy;
        // Gravity is added as an acceleration, not as m g / m, so free fall is exact.
        mAX[p] = fx * mInvMass[p] + gx;
        mAY[p] = fy * mInvMass[p] + gy;
    }
}

void World::evaluate(const double* x, const double* y, const double* vx, const double* vy)
{
    mPool->parallel_for(mSpringI.size(), spring_grain, [&](std::size_t begin, std::size_t end, unsigned) {
        compute_spring_forces(begin, end, x, y, vx, vy);
    });
    mPool->parallel_for(mX.size(), particle_grain,
                        [this](std::size_t begin, std::size_t end, unsigned) { gather_forces(begin, end); });
}

// Appends the spring lists of a body just added (its particles and springs are the last ones).
void World::add_spring_incidence(const Body& body)
{
    if (mAsIStart.empty()) {
        mAsIStart.push_back(0);
        mAsJStart.push_back(0);
    }
    // Counting sort of the body's springs by particle, so each list keeps spring order.
    const std::uint32_t first = body.first_particle;
    const std::uint32_t end_spring = body.first_spring + body.spring_count;
    const auto append = [&](const std::vector<std::uint32_t>& ends, std::vector<std::uint32_t>& starts,
                            std::vector<std::uint32_t>& list) {
        std::vector<std::uint32_t> count(body.particle_count + 1, 0);
        for (std::uint32_t s = body.first_spring; s < end_spring; ++s) ++count[ends[s] - first + 1];
        const std::uint32_t base = static_cast<std::uint32_t>(list.size());
        for (std::uint32_t p = 0; p < body.particle_count; ++p) {
            count[p + 1] += count[p];
            starts.push_back(base + count[p + 1]);
        }
        list.resize(base + body.spring_count);
        for (std::uint32_t s = body.first_spring; s < end_spring; ++s)
            list[base + count[ends[s] - first]++] = s;
    };
    append(mSpringI, mAsIStart, mAsI);
    append(mSpringJ, mAsJStart, mAsJ);
    const SpringRun run{body.first_spring, end_spring, body.stretch_limit, body.first_stretch};
    if (body.spring_count == 0) return;
    if (!run.limited && !mSpringRuns.empty() && !mSpringRuns.back().limited &&
        mSpringRuns.back().end == run.begin) {
        mSpringRuns.back().end = run.end;
    } else {
        mSpringRuns.push_back(run);
    }
    mSpringFX.resize(mSpringI.size(), 0.0);
    mSpringFY.resize(mSpringI.size(), 0.0);
}

} // namespace meko
