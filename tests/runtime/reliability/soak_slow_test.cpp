// Soak: a mixed scene for 10^6 steps in all, 125,000 with each integrator in a world of its own:
// four bodies (one keeping its area, one its perimeter, drawn through RenderGeometryBuilder every
// fourth step) in a box with a ramp, touching each other and the obstacles, kicked sideways now
// and then so they never settle for good. Checked throughout: every position finite, the total
// energy never above what the scene started with plus what the kicks added, resident memory flat
// after warm-up (/proc/self/statm); and at the end the same state bytes from a second run on two
// worker threads.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "meko/asset.hpp"
#include "meko/render_geometry.hpp"
#include "meko/world.hpp"

namespace meko {
namespace {

constexpr int steps_per_integrator = 125000;
constexpr int kick_every = 2400; // 20 s at 120 Hz

// Resident set size (bytes), the second field of /proc/self/statm (in pages). Read with open and
// read into a stack buffer: an ifstream's buffer would itself be memory that ASan's quarantine
// keeps, and the sampling would make the growth it looks for.
long resident_bytes()
{
    char text[128] = {};
    const int fd = ::open("/proc/self/statm", O_RDONLY);
    if (fd < 0) return 0;
    const ssize_t got = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    if (got <= 0) return 0;
    long size = 0;
    long resident = 0;
    if (std::sscanf(text, "%ld %ld", &size, &resident) != 2) return 0;
    return resident * sysconf(_SC_PAGESIZE);
}

Asset sample(const char* name)
{
    return read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/" + name);
}

World mixed_world(Integrator integrator, int workers)
{
    WorldDef def;
    def.integrator = integrator;
    def.workers = workers;
    World world(def);
    const std::vector<Vec2> box{{-6.0, 8.0}, {-6.0, 0.0}, {6.0, 0.0}, {6.0, 8.0}};
    const std::vector<Vec2> ramp{{-5.0, 3.0}, {-1.0, 1.5}};
    world.add_obstacle(box);
    world.add_obstacle(ramp);
    const char* assets[] = {"blob.greedy.meko", "star.greedy.meko", "plus.greedy.meko",
                            "triangle.greedy.meko"};
    const ShapeKeeping keeping[] = {ShapeKeeping::area, ShapeKeeping::perimeter, ShapeKeeping::none,
                                    ShapeKeeping::area};
    for (int b = 0; b < 4; ++b) {
        BodyDef body;
        body.position = {-4.0 + 2.5 * b, 4.0 + 0.7 * b};
        body.rotation = 0.3 * b;
        body.scale = 0.6;
        body.shape_keeping = keeping[b];
        world.add_body(sample(assets[b]), body);
    }
    return world;
}

double total_energy(const World& world)
{
    return world.kinetic_energy() + world.potential_energy();
}

bool all_finite(const World& world)
{
    for (double v : world.positions_x())
        if (!std::isfinite(v)) return false;
    for (double v : world.positions_y())
        if (!std::isfinite(v)) return false;
    return true;
}

// The state bytes compared between runs: positions and velocities of every particle.
std::vector<double> state(const World& world)
{
    std::vector<double> s;
    for (auto span : {world.positions_x(), world.positions_y(), world.velocities_x(), world.velocities_y()})
        s.insert(s.end(), span.begin(), span.end());
    return s;
}

struct SoakResult {
    std::vector<double> final_state;
    double worst_energy_excess = 0.0; // largest E - (E0 + kicks) seen (J); <= 0 when bounded
    long memory_growth = 0;           // resident bytes after warm-up: largest minus smallest sample
    bool finite = true;
};

// One kick: every body gets a sideways velocity, alternating direction; its kinetic energy is
// added to the budget the total may reach.
double kick(World& world, int round)
{
    const double before = world.kinetic_energy();
    for (std::uint32_t b = 0; b < world.bodies().size(); ++b)
        world.set_body_velocity(world.bodies()[b].id, {(round % 2 == 0 ? 3.0 : -3.0) * (1.0 + 0.2 * b), 2.0});
    return std::max(0.0, world.kinetic_energy() - before);
}

SoakResult soak(Integrator integrator, int workers, bool measure)
{
    World world = mixed_world(integrator, workers);
    RenderGeometryBuilder builder;
    builder.add_world(world);
    SoakResult result;
    double budget = total_energy(world);
    long lowest = 0;
    long highest = 0;
    for (int s = 0; s < steps_per_integrator; ++s) {
        if (s % kick_every == 0) budget += kick(world, s / kick_every);
        world.step();
        if (s % 4 == 0) builder.update(world);
        if (!measure) continue;
        if (!all_finite(world)) {
            result.finite = false;
            break;
        }
        result.worst_energy_excess = std::max(result.worst_energy_excess, total_energy(world) - budget);
        if (s == steps_per_integrator / 10) lowest = highest = resident_bytes();
        if (s > steps_per_integrator / 10 && s % 1000 == 0) {
            const long now = resident_bytes();
            lowest = std::min(lowest, now);
            highest = std::max(highest, now);
        }
    }
    result.memory_growth = highest - lowest;
    result.final_state = state(world);
    return result;
}

class Soak : public ::testing::TestWithParam<Integrator> {};

TEST_P(Soak, BoundedFiniteFlatAndDeterministic)
{
    const SoakResult first = soak(GetParam(), 1, true);
    ASSERT_TRUE(first.finite) << to_string(GetParam());
    // Damping, friction and inelastic contacts only take energy away; a little numerical gain in
    // contacts is allowed (1 J of a budget of about 200 J).
    EXPECT_LT(first.worst_energy_excess, 1.0) << to_string(GetParam());
    EXPECT_LT(first.memory_growth, 1 << 20) << to_string(GetParam()) << ": resident memory grew";
    const SoakResult second = soak(GetParam(), 2, false);
    ASSERT_EQ(first.final_state.size(), second.final_state.size());
    EXPECT_EQ(std::memcmp(first.final_state.data(), second.final_state.data(),
                          first.final_state.size() * sizeof(double)),
              0)
        << to_string(GetParam()) << ": the second run (two workers) ended in a different state";
}

INSTANTIATE_TEST_SUITE_P(EveryIntegrator, Soak, ::testing::ValuesIn(all_integrators()),
                         [](const ::testing::TestParamInfo<Integrator>& param) {
                             std::string name = to_string(param.param);
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

} // namespace
} // namespace meko
