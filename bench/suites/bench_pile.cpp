// `meko bench --only pile`: soft bodies poured into a box with body contact on, and the same pile
// with it off (the cost of the feature); how deep bodies sink into each other; momentum drift of
// bodies thrown at each other with no gravity and no box; one body alone with body contact on and
// off (which should cost the same: body contact is skipped when there is nothing to touch).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "bench_drop_problem.hpp"
#include "bench_meko.hpp"
#include "bench_suites.hpp"

namespace meko::bench {

namespace {

constexpr double frame_dt = 1.0 / 60.0;
constexpr double body_size = 0.5;       // m, bounding box of each body
constexpr double stiffness_scale = 8.0; // firm bodies, so that a pile of them holds its shape
constexpr double spacing = 0.7;         // m between body centres in the pouring grid
constexpr int columns = 8;              // bodies per row of the pouring grid
constexpr double box_half_width = 3.0;  // m, inner half width of the box
constexpr double lowest_row = 1.0;      // m above the floor
constexpr double throw_speed = 3.0;     // m/s towards the centre in the momentum scene
constexpr double blow_up_distance = 1000.0;

struct PilePlan {
    int bodies = 0;          // bodies in the pile
    double seconds = 0.0;    // simulated seconds of the pile
    int momentum_bodies = 0; // bodies thrown at each other
    double momentum_seconds = 0.0;
    int one_body_steps = 0;   // steps of each one-body timing
    int repeats = 1;          // timed runs per measurement (minimum kept)
    int one_body_repeats = 1; // timed runs of the (short) one-body loop
};

PilePlan plan_for(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return {6, 0.25, 4, 0.25, 200, 1, 1};
    case Scale::quick: return {48, 3.0, 24, 1.0, 20000, 3, 9};
    case Scale::full: return {120, 8.0, 64, 2.0, 50000, 5, 15};
    }
    return {};
}

struct PileBodies {
    std::vector<Asset> assets; // star and square, alternating
    int substeps = 1;
    double h = frame_dt;
    double stable_dt = 0.0; // predicted stable step of the firmest body (s)
};

// One placed body: which asset, where, how fast.
struct Placement {
    std::size_t asset = 0;
    BodyDef def;
};

struct Layout {
    Vec2 gravity{0.0, -9.81};
    std::vector<std::vector<Vec2>> obstacles;
    std::vector<Placement> bodies;
};

World make_world(const PileBodies& pile, const Layout& layout, bool body_contact)
{
    WorldDef def;
    def.sleeping = false; // the cost of body contact in every step, also once the pile rests
    def.gravity = layout.gravity;
    def.integrator = Integrator::symplectic_euler;
    def.dt = frame_dt;
    def.substeps = pile.substeps;
    def.contact.bodies = body_contact;
    def.contact.self = false;
    World world(def);
    for (const auto& line : layout.obstacles) world.add_obstacle(line);
    for (const Placement& b : layout.bodies) world.add_body(pile.assets[b.asset], b.def);
    return world;
}

double box_top(int bodies)
{
    const int rows = (bodies + columns - 1) / columns;
    return lowest_row + spacing * rows + 2.0;
}

// The box: a floor at y = 0 between two walls, as one polyline.
std::vector<Vec2> box_line(int bodies)
{
    const double top = box_top(bodies);
    return {{-box_half_width, top}, {-box_half_width, 0.0}, {box_half_width, 0.0}, {box_half_width, top}};
}

// Bodies on a grid of rows above the floor, star and square alternating, each turned a little.
Layout pile_layout(int bodies)
{
    Layout layout;
    layout.obstacles.push_back(box_line(bodies));
    for (int k = 0; k < bodies; ++k) {
        const int column = k % columns;
        const int row = k / columns;
        Placement p;
        p.asset = static_cast<std::size_t>((column + row) % 2);
        p.def.position = {spacing * (column - 0.5 * (columns - 1)) + 0.05 * (row % 3 - 1),
                          lowest_row + spacing * row};
        p.def.rotation = 0.37 * k;
        p.def.stiffness_scale = stiffness_scale;
        layout.bodies.push_back(p);
    }
    return layout;
}

// No gravity, no box: bodies on a grid thrown towards its centre (plus a common drift, so that the
// total momentum is not zero), so that they meet in the middle.
Layout momentum_layout(int bodies)
{
    Layout layout;
    layout.gravity = {0.0, 0.0};
    const int side = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(bodies)))));
    for (int k = 0; k < bodies; ++k) {
        const Vec2 at{spacing * (k % side - 0.5 * (side - 1)), spacing * (k / side - 0.5 * (side - 1))};
        Placement p;
        p.asset = static_cast<std::size_t>(k % 2);
        p.def.position = at;
        const double r = length(at);
        const Vec2 inward = r > 0.0 ? at * (-throw_speed / r) : Vec2{};
        p.def.velocity = inward + Vec2{0.5, 0.2} + Vec2{0.3 * std::sin(1.7 * k), 0.3 * std::cos(2.3 * k)};
        p.def.rotation = 0.37 * k;
        p.def.stiffness_scale = stiffness_scale;
        layout.bodies.push_back(p);
    }
    return layout;
}

Layout one_body_layout()
{
    Layout layout = pile_layout(1);
    layout.bodies.front().def.position = {0.0, 0.5};
    return layout;
}

struct Measured {
    double wall_s = 0.0; // timed stepping only
    int steps = 0;
    double penetration_m = 0.0;
    double momentum_drift = 0.0;
    std::uint32_t max_body_contacts = 0;
    std::size_t escaped = 0; // particles outside the box at the end
    bool blew_up = false;
    std::size_t particles = 0;
    std::size_t springs = 0;
};

bool blown_up(const World& world)
{
    if (!world_is_finite(world)) return true;
    for (std::uint32_t i = 0; i < world.particle_count(); ++i) {
        if (length(world.position(i)) > blow_up_distance) return true;
    }
    return false;
}

// Runs `frames` frames of `substeps` steps, timing the steps only; after every frame the world is
// measured (penetration, momentum, contacts) outside the timing.
Measured run_frames(World world, const PileBodies& pile, int frames, bool in_box)
{
    Measured m;
    m.particles = world.particle_count();
    m.springs = world.spring_count();
    const Vec2 start_momentum = total_momentum(world);
    const double scale = momentum_scale(world);
    std::chrono::steady_clock::duration timed{};
    for (int f = 0; f < frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        for (int s = 0; s < pile.substeps; ++s) world.advance(pile.h);
        timed += std::chrono::steady_clock::now() - start;
        m.steps += pile.substeps;
        m.max_body_contacts = std::max(m.max_body_contacts, world.last_body_contacts());
        m.penetration_m = std::max(m.penetration_m, deepest_penetration(world));
        if (scale > 0.0)
            m.momentum_drift =
                std::max(m.momentum_drift, length(total_momentum(world) - start_momentum) / scale);
    }
    m.wall_s = std::chrono::duration<double>(timed).count();
    m.blew_up = blown_up(world);
    if (in_box) {
        for (std::uint32_t i = 0; i < world.particle_count(); ++i) {
            const Vec2 p = world.position(i);
            if (p.y < 0.0 || std::abs(p.x) > box_half_width) ++m.escaped;
        }
    }
    return m;
}

// The plain stepping loop of one world, no measuring between steps.
double time_steps(World world, const PileBodies& pile, int steps)
{
    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) world.advance(pile.h);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json record(const std::string& scene, bool body_contact, const Layout& layout, const Measured& m,
                      const PileBodies& pile, bool with_momentum, bool in_box)
{
    const double step_s = m.steps > 0 ? m.wall_s / m.steps : 0.0;
    const double particle_steps = static_cast<double>(m.particles) * m.steps;
    return {
        {"scene", scene},
        {"body_contact", body_contact},
        {"bodies", layout.bodies.size()},
        {"particles", m.particles},
        {"springs", m.springs},
        {"step_dt", pile.h},
        {"steps", m.steps},
        {"simulated_s", m.steps * pile.h},
        {"wall_s", m.wall_s},
        {"step_ms", 1e3 * step_s},
        {"ns_per_particle_step", particle_steps > 0.0 ? 1e9 * m.wall_s / particle_steps : 0.0},
        {"max_penetration_m", m.penetration_m},
        {"max_penetration_fraction", m.penetration_m / body_size},
        {"momentum_drift", with_momentum ? nlohmann::json(m.momentum_drift) : nlohmann::json(nullptr)},
        {"max_body_contacts", m.max_body_contacts},
        {"escaped_particles", in_box ? nlohmann::json(m.escaped) : nlohmann::json(nullptr)},
        {"blew_up", m.blew_up},
    };
}

// Runs a measured scene `repeats` times (fresh worlds, body contact on and off interleaved); the
// fastest timing is kept, the measurements come from the first run (the runs are deterministic).
std::vector<Measured> measure_on_off(const PileBodies& pile, const Layout& layout, int frames, bool in_box,
                                     int repeats)
{
    std::vector<Measured> results;
    for (int r = 0; r < repeats; ++r) {
        for (const bool contact : {true, false}) {
            Measured m = run_frames(make_world(pile, layout, contact), pile, frames, in_box);
            const std::size_t k = contact ? 0 : 1;
            if (r == 0) {
                results.push_back(m);
            } else {
                results[k].wall_s = std::min(results[k].wall_s, m.wall_s);
            }
        }
    }
    return results;
}

double find_step_ms(const nlohmann::json& records, const std::string& scene, bool contact)
{
    for (const auto& r : records) {
        if (r["scene"] == scene && r["body_contact"] == contact) return r["step_ms"].get<double>();
    }
    return 0.0;
}

} // namespace

SuiteResult run_pile_suite(const SuiteContext& context)
{
    const PilePlan plan = plan_for(context.scale);
    PileBodies pile;
    pile.stable_dt = std::numeric_limits<double>::infinity();
    for (const char* name : {"star", "square"}) {
        pile.assets.push_back(scaled_to_size(
            bake_sample(sample_hull(context.samples, name), meshgen::Algorithm::greedy), body_size));
        pile.stable_dt =
            std::min(pile.stable_dt, predicted_stable_dt(pile.assets.back()) / std::sqrt(stiffness_scale));
    }
    // The frame split into steps of at most half the predicted stable step, as in the peers suite.
    pile.substeps = std::max(1, static_cast<int>(std::ceil(frame_dt / (0.5 * pile.stable_dt))));
    pile.h = frame_dt / pile.substeps;

    nlohmann::json records = nlohmann::json::array();
    const auto frames_for = [](double seconds) {
        return std::max(1, static_cast<int>(std::lround(seconds / frame_dt)));
    };

    std::cerr << "[bench] pile: " << plan.bodies << " bodies poured into a box\n";
    const Layout pile_scene = pile_layout(plan.bodies);
    const auto piles = measure_on_off(pile, pile_scene, frames_for(plan.seconds), true, plan.repeats);
    records.push_back(record("pile", true, pile_scene, piles[0], pile, false, true));
    records.push_back(record("pile", false, pile_scene, piles[1], pile, false, true));

    std::cerr << "[bench] pile: " << plan.momentum_bodies << " bodies thrown at each other\n";
    const Layout thrown = momentum_layout(plan.momentum_bodies);
    const auto throws = measure_on_off(pile, thrown, frames_for(plan.momentum_seconds), false, 1);
    records.push_back(record("momentum", true, thrown, throws[0], pile, true, false));
    records.push_back(record("momentum", false, thrown, throws[1], pile, true, false));

    // One body: the plain stepping loop, on and off interleaved, minimum of the repeats.
    std::cerr << "[bench] pile: one body, body contact on and off\n";
    const Layout alone = one_body_layout();
    double best[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (int r = 0; r < plan.one_body_repeats + 1; ++r) {
        for (const bool contact : {true, false}) {
            const double t = time_steps(make_world(pile, alone, contact), pile, plan.one_body_steps);
            if (r > 0) best[contact ? 0 : 1] = std::min(best[contact ? 0 : 1], t); // round 0 warms up
        }
    }
    for (const bool contact : {true, false}) {
        Measured m = run_frames(make_world(pile, alone, contact), pile, frames_for(1.0), true);
        m.wall_s = best[contact ? 0 : 1];
        m.steps = plan.one_body_steps;
        records.push_back(record("one-body", contact, alone, m, pile, false, true));
    }

    const nlohmann::json parameters = {
        {"assets", {"star", "square"}},
        {"algorithm", "greedy"},
        {"body_size_m", body_size},
        {"stiffness_scale", stiffness_scale},
        {"integrator", "symplectic-euler"},
        {"frame_dt", frame_dt},
        {"substeps", pile.substeps},
        {"step_dt", pile.h},
        {"predicted_stable_dt", pile.stable_dt},
        {"pile_bodies", plan.bodies},
        {"pile_seconds", plan.seconds},
        {"box", {{"width_m", 2.0 * box_half_width}, {"height_m", box_top(plan.bodies)}}},
        {"pour_grid", {{"columns", columns}, {"spacing_m", spacing}, {"lowest_row_m", lowest_row}}},
        {"momentum_bodies", plan.momentum_bodies},
        {"momentum_seconds", plan.momentum_seconds},
        {"throw_speed_m_per_s", throw_speed},
        {"one_body_steps", plan.one_body_steps},
        {"repeats", plan.repeats},
        {"one_body_repeats", plan.one_body_repeats},
        {"sampled", "after every frame (penetration, momentum, body contacts), outside the timing"},
    };

    SuiteResult result;
    const auto& on = records[0];
    const double on_ms = find_step_ms(records, "pile", true);
    const double off_ms = find_step_ms(records, "pile", false);
    result.summary.push_back(
        {"pile", std::to_string(plan.bodies) + " bodies, body contact on",
         format_number(on_ms) + " ms/step, " + format_number(on["ns_per_particle_step"].get<double>()) +
             " ns/particle-step, deepest penetration " +
             format_number(on["max_penetration_m"].get<double>()) + " m (" +
             format_number(100.0 * on["max_penetration_fraction"].get<double>()) + "% of body)"});
    result.summary.push_back({"pile", std::to_string(plan.bodies) + " bodies, body contact off",
                              format_number(off_ms) + " ms/step (on costs " +
                                  format_number(off_ms > 0.0 ? on_ms / off_ms : 0.0) + "x off)"});
    result.summary.push_back(
        {"pile", "momentum drift, " + std::to_string(plan.momentum_bodies) + " thrown bodies",
         format_number(records[2]["momentum_drift"].get<double>()) + " of sum(m |v|), body contact on"});
    const double one_on = find_step_ms(records, "one-body", true);
    const double one_off = find_step_ms(records, "one-body", false);
    result.summary.push_back({"pile", "one body, body contact on / off",
                              format_number(1e3 * one_on) + " / " + format_number(1e3 * one_off) +
                                  " us/step (" + format_number(one_off > 0.0 ? one_on / one_off : 0.0) +
                                  "x)"});
    result.document = result_document("pile", context.scale, parameters, records);
    return result;
}

} // namespace meko::bench
