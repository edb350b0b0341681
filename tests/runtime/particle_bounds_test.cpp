#include "world/particle_bounds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

// The vectorised kernels of runtime/src/world/particle_bounds.cpp (compiled without NaN semantics) and
// body_finite.cpp against plain loops, at every length and at every position of a bad value.

namespace meko {
namespace {

struct ParticleRun {
    std::vector<double> x0, y0, x, y;
};

ParticleRun random_run(std::size_t count, std::mt19937& random)
{
    std::uniform_real_distribution<double> coordinate(-50.0, 50.0);
    ParticleRun run;
    for (std::size_t k = 0; k < count; ++k) {
        run.x0.push_back(coordinate(random));
        run.y0.push_back(coordinate(random));
        run.x.push_back(coordinate(random));
        run.y.push_back(coordinate(random));
    }
    return run;
}

Box plain_box(const std::vector<double>& xs, const std::vector<double>& ys)
{
    return {{*std::min_element(xs.begin(), xs.end()), *std::min_element(ys.begin(), ys.end())},
            {*std::max_element(xs.begin(), xs.end()), *std::max_element(ys.begin(), ys.end())}};
}

void expect_box(const Box& box, const Box& expected)
{
    EXPECT_EQ(box.min.x, expected.min.x);
    EXPECT_EQ(box.min.y, expected.min.y);
    EXPECT_EQ(box.max.x, expected.max.x);
    EXPECT_EQ(box.max.y, expected.max.y);
}

TEST(ParticleBounds, SweptAndEndBoxesMatchAPlainScanAtEveryLength)
{
    std::mt19937 random(7);
    for (std::size_t count = 1; count <= 40; ++count) {
        const ParticleRun run = random_run(count, random);
        const ParticleBounds bounds =
            particle_bounds(run.x0.data(), run.y0.data(), run.x.data(), run.y.data(), count);
        std::vector<double> xs = run.x0;
        std::vector<double> ys = run.y0;
        xs.insert(xs.end(), run.x.begin(), run.x.end());
        ys.insert(ys.end(), run.y.begin(), run.y.end());
        SCOPED_TRACE(count);
        expect_box(bounds.swept, plain_box(xs, ys));
        expect_box(bounds.end, plain_box(run.x, run.y));
    }
}

TEST(ParticleBounds, AllFiniteFindsOneBadValueAnywhere)
{
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
    for (std::size_t count = 1; count <= 20; ++count) {
        std::vector<double> a(count, 1.5), b(count, -2.0), c(count, 1e300), d(count, -0.0);
        EXPECT_TRUE(all_finite(a.data(), b.data(), c.data(), d.data(), count));
        for (std::size_t at = 0; at < count; ++at) {
            for (const double value : bad) {
                for (std::vector<double>* v : {&a, &b, &c, &d}) {
                    const double kept = (*v)[at];
                    (*v)[at] = value;
                    EXPECT_FALSE(all_finite(a.data(), b.data(), c.data(), d.data(), count))
                        << count << " " << at;
                    (*v)[at] = kept;
                }
            }
        }
    }
}

TEST(ParticleBounds, DriftMovesEveryParticleAndReportsTheFastestComponent)
{
    std::mt19937 random(11);
    for (std::size_t count = 1; count <= 40; ++count) {
        ParticleRun run = random_run(count, random);
        const std::vector<double> vx = run.x0; // any numbers will do as velocities
        const std::vector<double> vy = run.y0;
        const double h = 1.0 / 240.0;
        std::vector<double> x = run.x;
        std::vector<double> y = run.y;
        const double fastest = drift_positions(x.data(), y.data(), vx.data(), vy.data(), h, count);
        double expected = 0.0;
        for (std::size_t k = 0; k < count; ++k) {
            EXPECT_EQ(x[k], run.x[k] + vx[k] * h);
            EXPECT_EQ(y[k], run.y[k] + vy[k] * h);
            EXPECT_LE(std::abs(x[k] - run.x[k]), fastest * h * (1.0 + 1e-9) + 1e-13);
            expected = std::max({expected, std::abs(vx[k]), std::abs(vy[k])});
        }
        EXPECT_EQ(fastest, expected) << count;
    }
}

TEST(ParticleBounds, DriftWithAVelocityNotFiniteHasNoBound)
{
    for (std::size_t count = 1; count <= 12; ++count) {
        for (std::size_t at = 0; at < count; ++at) {
            for (const double bad :
                 {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()}) {
                std::vector<double> x(count, 0.0), y(count, 0.0), vx(count, 1.0), vy(count, -1.0);
                (at % 2 == 0 ? vx : vy)[at] = bad;
                EXPECT_EQ(drift_positions(x.data(), y.data(), vx.data(), vy.data(), 0.01, count),
                          std::numeric_limits<double>::infinity())
                    << count << " " << at;
            }
        }
    }
}

} // namespace
} // namespace meko
