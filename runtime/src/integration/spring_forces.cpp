#include <algorithm>
#include <cmath>

#include "world/task_pool.hpp"
#include "world/world_state.hpp"

// The source paper's eq. (1) with its damping along the spring (its section 3, docs/paper.md):
//   u = (p_i - p_j) / |p_i - p_j|,  F_i = (-k (|p_i - p_j| - d) - c (v_i - v_j).u) u,  F_j = -F_i.
// A spring of zero current length has no direction and exerts no force.
//
// Two passes, both free of write conflicts so that they vectorise and split over threads: each
// spring writes its force on i into its own slot, then each particle sums the slots of its springs
// (those where it is i, minus those where it is j) in a fixed order. The result does not depend on
// how the passes are cut into chunks.

namespace meko {
namespace {

// On x86-64 the force passes are also compiled for AVX2 (4 doubles per instruction, hardware
// gathers), picked at load time on CPUs that have it. Without FMA (and with contraction off) the
// two versions give the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define MEKO_SPRING_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define MEKO_SPRING_KERNEL
#endif

constexpr std::size_t spring_grain = 8192;    // springs per chunk of the force pass
constexpr std::size_t particle_grain = 8192;  // particles per chunk of the particle passes
constexpr std::uint32_t block_springs = 4096; // springs per block of bodies done in one go

// Force of one spring on particle i along d = p_i - p_j, written g * d without a branch so that
// the loops below vectorise (a zero-length spring gets 1/len = 0, and so no force): sets len and
// 1/len, returns the closing speed times len, (v_i - v_j).d.
inline double spring_geometry(double dx, double dy, double dvx, double dvy, double& len, double& inv)
{
    len = std::sqrt(dx * dx + dy * dy);
    const double positive = static_cast<double>(len > 0.0); // 1 or 0, as arithmetic: no branch
    inv = positive / (len + (1.0 - positive));
    return dvx * dx + dvy * dy;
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
};

struct ParticleArrays {
    const double* x;
    const double* y;
    const double* vx;
    const double* vy;
};

// `count` plain springs: one stiffness and damping each. The outputs are parameters marked as not
// aliasing the inputs, and the inputs are copied into locals, so that the compiler vectorises.
MEKO_SPRING_KERNEL void plain_spring_forces(std::size_t count, const SpringArrays& s, const ParticleArrays& p,
                                            double* __restrict fx, double* __restrict fy)
{
    const std::uint32_t* si = s.i;
    const std::uint32_t* sj = s.j;
    const double* rest = s.rest;
    const double* stiffness = s.stiffness;
    const double* damping = s.damping;
    const double* x = p.x;
    const double* y = p.y;
    const double* vx = p.vx;
    const double* vy = p.vy;
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t i = si[k];
        const std::uint32_t j = sj[k];
        const double dx = x[i] - x[j];
        const double dy = y[i] - y[j];
        double len = 0.0;
        double inv = 0.0;
        const double closing = spring_geometry(dx, dy, vx[i] - vx[j], vy[i] - vy[j], len, inv) * inv;
        const double g = (-stiffness[k] * (len - rest[k]) - damping[k] * closing) * inv;
        fx[k] = g * dx;
        fy[k] = g * dy;
    }
}

// The paper's stretch limit: while longer than its rest length a spring uses its (much larger)
// stretch coefficients, so it returns to rest length within a few steps.
MEKO_SPRING_KERNEL void limited_spring_forces(std::size_t count, const SpringArrays& s,
                                              const ParticleArrays& p, double* __restrict fx,
                                              double* __restrict fy)
{
    const std::uint32_t* si = s.i;
    const std::uint32_t* sj = s.j;
    const double* rest = s.rest;
    const double* stiffness = s.stiffness;
    const double* damping = s.damping;
    const double* stretch_stiffness = s.stretch_stiffness;
    const double* stretch_damping = s.stretch_damping;
    const double* x = p.x;
    const double* y = p.y;
    const double* vx = p.vx;
    const double* vy = p.vy;
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t i = si[k];
        const std::uint32_t j = sj[k];
        const double dx = x[i] - x[j];
        const double dy = y[i] - y[j];
        double len = 0.0;
        double inv = 0.0;
        const double closing = spring_geometry(dx, dy, vx[i] - vx[j], vy[i] - vy[j], len, inv) * inv;
        const bool stretched = len > rest[k];
        const double stretch_k = stretch_stiffness[k]; // both loaded: a select, not a branch
        const double stretch_c = stretch_damping[k];
        const double ks = stretched ? stretch_k : stiffness[k];
        const double cs = stretched ? stretch_c : damping[k];
        const double g = (-ks * (len - rest[k]) - cs * closing) * inv;
        fx[k] = g * dx;
        fy[k] = g * dy;
    }
}

} // namespace

void WorldState::compute_spring_forces(std::size_t begin, std::size_t end, const double* x, const double* y,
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
                             nullptr};
        if (!run->limited) {
            plain_spring_forces(to - from, springs, particles, mSpringFX.data() + from,
                                mSpringFY.data() + from);
        } else {
            const std::size_t stretch = run->first_stretch + (from - run->begin);
            springs.stretch_stiffness = mStretchStiffness.data() + stretch;
            springs.stretch_damping = mStretchDamping.data() + stretch;
            limited_spring_forces(to - from, springs, particles, mSpringFX.data() + from,
                                  mSpringFY.data() + from);
        }
    }
}

// external: start each particle's force from its external force (else from zero).
void WorldState::gather_forces(std::size_t begin, std::size_t end, bool external)
{
    const double gx = mDef.gravity.x;
    const double gy = mDef.gravity.y;
    const double* sfx = mSpringFX.data();
    const double* sfy = mSpringFY.data();
    for (std::size_t p = begin; p < end; ++p) {
        double fx = external ? mExtFX[p] : 0.0;
        double fy = external ? mExtFY[p] : 0.0;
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
        mScratch.ax[p] = fx * mInvMass[p] + gx;
        mScratch.ay[p] = fy * mInvMass[p] + gy;
    }
}

// Bodies are grouped into blocks of about block_springs springs, and each block's springs and then
// its particles are done in one go, while its forces are still in cache. A body too large for a
// block sends the whole world through the two passes over all springs, then all particles.
// External forces on a few particles (at most an eighth of them) are not read for every particle:
// those particles are gathered again afterwards, from their external force. Every other particle's
// external force is exactly zero, so the result is the same bit for bit.
void WorldState::evaluate(const double* x, const double* y, const double* vx, const double* vy)
{
    // No forced particle counts as few; more than a few: every particle's external force is read.
    const bool few_forced = mForcedParticles.size() <= mX.size() / 8;
    const bool external = !few_forced;
    if (!mLargeBody) {
        mPool->parallel_for(mForceBlocks.size(), 1, [&](std::size_t begin, std::size_t end, unsigned) {
            for (std::size_t k = begin; k < end; ++k) {
                const ForceBlock& block = mForceBlocks[k];
                if (block_asleep(block)) continue;
                compute_spring_forces(block.first_spring, block.end_spring, x, y, vx, vy);
                gather_forces(block.first_particle, block.end_particle, external);
            }
        });
    } else {
        mPool->parallel_for(mSpringI.size(), spring_grain, [&](std::size_t begin, std::size_t end, unsigned) {
            compute_spring_forces(begin, end, x, y, vx, vy);
        });
        mPool->parallel_for(mX.size(), particle_grain, [&](std::size_t begin, std::size_t end, unsigned) {
            gather_forces(begin, end, external);
        });
    }
    if (few_forced) {
        for (const std::uint32_t p : mForcedParticles) gather_forces(p, p + 1, true);
    }
    if (!mModels.pressure_bodies.empty()) add_pressure_forces(x, y);
    if (mJoints.any()) add_attachment_forces(x, y, vx, vy);
}

// Appends the spring lists of a body just added (its particles and springs are the last ones).
void WorldState::add_spring_incidence(const Body& body, std::uint32_t index)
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
        std::vector<std::uint32_t>& count = mIncidenceScratch;
        count.assign(body.particle_count + 1, 0);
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
    const std::uint32_t end_particle = first + body.particle_count;
    if (body.spring_count > block_springs) mLargeBody = true;
    if (!mForceBlocks.empty() &&
        mForceBlocks.back().end_spring - mForceBlocks.back().first_spring + body.spring_count <=
            block_springs) {
        mForceBlocks.back().end_spring = end_spring;
        mForceBlocks.back().end_particle = end_particle;
        mForceBlocks.back().end_body = index + 1;
    } else {
        mForceBlocks.push_back({body.first_spring, end_spring, first, end_particle, index, index + 1});
    }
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
