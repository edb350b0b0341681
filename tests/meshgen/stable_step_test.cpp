// The predicted stable step (meshgen's stable_dt and the runtime's per-body stable step) against
// the step at which a damped body measurably blows up in the runtime, free and resting on a floor.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "meko/meshgen/meshgen.hpp"
#include "meko/world.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

struct Trial {
    Integrator integrator = Integrator::symplectic_euler;
    bool floor = false; // resting on a floor under gravity, or free without gravity
};

// Whether the body, nudged off rest, grows a spring strain beyond 20% (or non-finite) within
// `steps` steps of h.
bool blows_up(const Asset& asset, double h, const Trial& trial, int steps = 3000)
{
    WorldDef def;
    def.integrator = trial.integrator;
    def.dt = h;
    def.substeps = 1;
    def.sleeping = false;
    def.gravity = trial.floor ? Vec2{0.0, -9.81} : Vec2{};
    World world(def);
    const BodyId body = world.add_body(asset);
    if (trial.floor) {
        const double bottom = world.bounding_box(body).min.y;
        const Vec2 floor[] = {{-100.0, bottom - 1e-4}, {100.0, bottom - 1e-4}};
        world.add_obstacle(floor);
    }
    std::mt19937 random(7);
    std::uniform_real_distribution<double> nudge(-1.0, 1.0);
    for (std::uint32_t p = 0; p < world.particle_count(); ++p)
        world.apply_force(p, Vec2{nudge(random), nudge(random)} * (1e-6 * world.masses()[p] / (h * h)));
    const auto rest = world.spring_rest_lengths();
    for (int k = 0; k < steps; ++k) {
        world.step();
        if (k % 50 != 49) continue;
        for (std::uint32_t s = 0; s < world.spring_count(); ++s) {
            const double strain = world.spring_length(s) / rest[s] - 1.0;
            if (!(std::abs(strain) < 0.2)) return true;
        }
    }
    return false;
}

// The largest step that does not blow up, bisected between 0.3x and 3x `guess` to about 0.5%.
double measured_blow_up_step(const Asset& asset, double guess, const Trial& trial)
{
    double stable = 0.3 * guess;
    double unstable = 3.0 * guess;
    EXPECT_FALSE(blows_up(asset, stable, trial));
    EXPECT_TRUE(blows_up(asset, unstable, trial));
    for (int k = 0; k < 10; ++k) {
        const double mid = std::sqrt(stable * unstable);
        (blows_up(asset, mid, trial) ? unstable : stable) = mid;
    }
    return stable;
}

Asset with_damping_scaled(Asset asset, double factor)
{
    for (AssetSpring& s : asset.springs) {
        s.damping *= factor;
        s.stretch_damping *= factor;
    }
    asset.metrics = measure_quality(asset);
    return asset;
}

Asset sample(const std::string& name, Algorithm algorithm, bool calibrated = false)
{
    HullSource hull = read_hull_file(std::string(MEKO_SAMPLES_DIR) + "/hulls/" + name + ".hull.json");
    if (calibrated) hull.material.mode = CoefficientMode::calibrated; // damping not proportional to k
    return bake(hull, algorithm);
}

class StableStep : public testing::TestWithParam<const char*> {};

// Within 15% of the measured blow-up at the default damping, a tenth of it and ten times it.
TEST_P(StableStep, PredictsTheBlowUpOfTheDampedBody)
{
    for (const bool calibrated : {false, true}) {
        for (const Algorithm algorithm : {Algorithm::cdt, Algorithm::greedy}) {
            for (const double damping : {0.1, 1.0, 10.0}) {
                SCOPED_TRACE(std::string(to_string(algorithm)) + (calibrated ? " calibrated" : " as baked") +
                             " damping x" + std::to_string(damping));
                const Asset asset = with_damping_scaled(sample(GetParam(), algorithm, calibrated), damping);
                const double predicted = asset.metrics.stable_dt;
                const double measured = measured_blow_up_step(asset, predicted, Trial{});
                EXPECT_NEAR(predicted / measured, 1.0, 0.15)
                    << "predicted " << predicted << " measured " << measured;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(SampleHulls, StableStep,
                         testing::Values("triangle", "square", "plus", "star", "letter_s"));

TEST(StableStep, HoldsForABodyRestingOnAFloor)
{
    const Asset asset = sample("plus", Algorithm::cdt);
    const double measured = measured_blow_up_step(asset, asset.metrics.stable_dt, Trial{{}, true});
    EXPECT_NEAR(asset.metrics.stable_dt / measured, 1.0, 0.15);
}

// The runtime's per-body step from the recorded mode, for each explicit integrator and after a
// damping scale, against the blow-up of that integrator.
TEST(StableStep, RuntimePredictsEachExplicitIntegrator)
{
    const Asset asset = sample("star", Algorithm::cdt);
    for (const Integrator integrator : {Integrator::paper_euler, Integrator::symplectic_euler,
                                        Integrator::verlet, Integrator::rk2, Integrator::rk4}) {
        for (const double damping : {1.0, 5.0}) {
            SCOPED_TRACE(std::string(to_string(integrator)) + " damping x" + std::to_string(damping));
            WorldDef def;
            def.integrator = integrator;
            World world(def);
            BodyDef body;
            body.damping_scale = damping;
            const double predicted = world.stable_step(world.add_body(asset, body));
            const double measured =
                measured_blow_up_step(with_damping_scaled(asset, damping), predicted, Trial{integrator});
            EXPECT_NEAR(predicted / measured, 1.0, 0.15)
                << "predicted " << predicted << " measured " << measured;
        }
    }
}

TEST(StableStep, UndampedBodyIsTwoOverOmegaMax)
{
    const Asset asset = with_damping_scaled(sample("square", Algorithm::cdt), 0.0);
    EXPECT_EQ(asset.metrics.critical_damping, 0.0);
    EXPECT_NEAR(asset.metrics.stable_dt, 2.0 / std::sqrt(asset.metrics.critical_omega2),
                1e-6 * asset.metrics.stable_dt);
}

TEST(StableStep, LargeMeshUsesLanczosAndMatchesPowerIteration)
{
    HullSource square = test::hull_of("square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    square.options.refine_max_edge = 0.06;
    const Asset fine = with_damping_scaled(bake(square, Algorithm::refined), 0.0);
    ASSERT_GT(2 * fine.positions.size(), 600u);
    // Power iteration as an independent estimate of omega_max^2 = max eig of M^-1 K.
    const std::size_t n = fine.positions.size();
    std::vector<Vec2> x(n), y(n);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (Vec2& q : x) q = {u(random), u(random)};
    double lambda = 0.0;
    for (int it = 0; it < 3000; ++it) {
        std::fill(y.begin(), y.end(), Vec2{});
        for (const AssetSpring& s : fine.springs) {
            const Vec2 d = fine.positions[s.i] - fine.positions[s.j];
            const Vec2 e = d / length(d);
            const double stretch = dot(e, x[s.i] - x[s.j]) * s.stiffness;
            y[s.i] += e * stretch;
            y[s.j] -= e * stretch;
        }
        double norm = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            y[k] = y[k] / fine.masses[k];
            norm += length_squared(y[k]);
        }
        double xnorm = 0.0;
        for (const Vec2& q : x) xnorm += length_squared(q);
        lambda = std::sqrt(norm / xnorm);
        for (std::size_t k = 0; k < n; ++k) x[k] = y[k] / std::sqrt(norm);
    }
    EXPECT_NEAR(fine.metrics.stable_dt, 2.0 / std::sqrt(lambda), 0.02 * fine.metrics.stable_dt);
}

TEST(StableStep, StretchLimitTightensTheStep)
{
    HullSource hull = test::hull_of("tri", {{0, 0}, {1, 0}, {0.5, 0.9}});
    hull.material.mode = CoefficientMode::raw;
    hull.material.hull.damping = hull.material.internal.damping = 0.0;
    const double loose = bake(hull, Algorithm::cdt).metrics.stable_dt;
    hull.material.stretch_limit = true;
    hull.material.stretch_stiffness_factor = 4.0;
    EXPECT_NEAR(bake(hull, Algorithm::cdt).metrics.stable_dt, loose / 2.0, 1e-6 * loose);
}

} // namespace
} // namespace meko::meshgen
