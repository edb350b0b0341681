#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"
#include "meko/scene.hpp"
#include "meko/world.hpp"
#include "simulate_frames.hpp"

// `meko simulate`: runs a scene headless for a number of fixed steps (frames) and writes the final
// state as JSON, optionally one JSON line of metrics per frame. See docs/simulate.md.

namespace meko::cli {
namespace {

struct SimulateSettings {
    std::string scene;
    std::optional<long long> steps;
    std::optional<double> seconds;
    std::optional<double> dt;
    std::optional<std::string> substeps; // "auto" or a count
    std::optional<int> workers;
    std::optional<std::string> sleeping; // "on" or "off"
    std::optional<std::string> integrator;
    std::optional<std::string> body_contact; // "on" or "off"
    std::optional<double> pressure;          // every body's gas pressure (N/m)
    std::optional<double> shape_stiffness;   // every body's shape matching, [0, 1]
    std::optional<double> shape_linear;      // every body's shape matching linear fraction, [0, 1]
    std::string out;
    std::optional<std::string> trace;
    std::vector<std::string> remove; // BODY@SECONDS, repeatable
    FrameOptions frames;             // --frames DIR [--frame-every N] [--size WxH]
};

// "paper-euler, euler, ...": every integrator's scene-file name.
std::string integrator_names()
{
    std::string names;
    for (const Integrator integrator : all_integrators())
        names += (names.empty() ? "" : ", ") + std::string(to_string(integrator));
    return names;
}

// --remove BODY@SECONDS: scene body BODY (its index in the scene) is destroyed at the end of the
// first frame that reaches SECONDS.
struct Removal {
    std::size_t body = 0;
    double time = 0.0;
    bool done = false;
};

std::vector<Removal> parse_removals(const std::vector<std::string>& texts, std::size_t scene_bodies)
{
    std::vector<Removal> removals;
    for (const std::string& text : texts) {
        const std::size_t at = text.find('@');
        const char* const begin = text.data();
        const char* const end = begin + text.size();
        Removal r;
        const bool parsed =
            at != std::string::npos &&
            std::from_chars(begin, begin + at, r.body) == std::from_chars_result{begin + at, {}} &&
            std::from_chars(begin + at + 1, end, r.time) == std::from_chars_result{end, {}};
        if (!parsed || !(r.time >= 0.0) || !std::isfinite(r.time))
            throw Error("--remove", "",
                        "expected BODY@SECONDS (a scene body index, a time >= 0), got '" + text + "'");
        if (r.body >= scene_bodies)
            throw Error("--remove", "",
                        "body " + std::to_string(r.body) + ": the scene has " + std::to_string(scene_bodies) +
                            " bodies");
        for (const Removal& other : removals)
            if (other.body == r.body)
                throw Error("--remove", "", "body " + std::to_string(r.body) + " is removed twice");
        removals.push_back(r);
    }
    return removals;
}

// Calls f(k, id) for each scene body k still in the world, in scene order (which destroy_body keeps):
// the scene's k-th body got ids[k] when loaded.
template <class F>
void for_each_scene_body(const World& world, const std::vector<BodyId>& ids, F&& f)
{
    for (std::size_t k = 0; k < ids.size(); ++k)
        if (world.is_valid(ids[k])) f(k, ids[k]);
}

// --substeps: "auto" or an integer in [1, 1000].
int parse_substeps(const std::string& text)
{
    if (text == "auto") return auto_substeps;
    std::size_t used = 0;
    int value = 0;
    try {
        value = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || value < 1 || value > 1000)
        throw Error("--substeps", "", "expected auto or an integer in [1, 1000], got '" + text + "'");
    return value;
}

// --pressure, --shape-stiffness, --shape-linear: the same model for every body of the scene.
void apply_body_model_overrides(const SimulateSettings& s, Scene& scene)
{
    if (s.pressure && (!(*s.pressure >= 0.0) || !std::isfinite(*s.pressure)))
        throw Error("--pressure", "", "must be a finite number >= 0 (N/m)");
    for (const auto& [value, flag] :
         {std::pair{s.shape_stiffness, "--shape-stiffness"}, std::pair{s.shape_linear, "--shape-linear"}}) {
        if (value && !(*value >= 0.0 && *value <= 1.0)) throw Error(flag, "", "must be in [0, 1]");
    }
    for (SceneBody& body : scene.bodies) {
        if (s.pressure) body.def.pressure = *s.pressure;
        if (s.shape_stiffness) body.def.shape_stiffness = *s.shape_stiffness;
        if (s.shape_linear) body.def.shape_linear = *s.shape_linear;
    }
}

// The scene with the command line's overrides applied and checked.
Scene scene_with_overrides(const SimulateSettings& s)
{
    Scene scene = read_scene(s.scene);
    if (s.integrator) {
        const auto parsed = parse_integrator(*s.integrator);
        if (!parsed)
            throw Error("--integrator", "",
                        "unknown integrator '" + *s.integrator + "' (known: " + integrator_names() + ")");
        scene.world.integrator = *parsed;
    }
    if (s.dt) {
        if (!(*s.dt > 0.0) || !std::isfinite(*s.dt)) throw Error("--dt", "", "must be a finite number > 0");
        scene.world.dt = *s.dt;
    }
    if (s.substeps) scene.world.substeps = parse_substeps(*s.substeps);
    if (s.workers) {
        if (*s.workers < 0 || *s.workers > 256)
            throw Error("--workers", "", "must be in [0, 256] (0 = one per core)");
        scene.world.workers = *s.workers;
    }
    if (s.sleeping) {
        if (*s.sleeping != "on" && *s.sleeping != "off")
            throw Error("--sleeping", "", "expected on or off, got '" + *s.sleeping + "'");
        scene.world.sleeping = *s.sleeping == "on";
    }
    if (s.body_contact) {
        if (*s.body_contact != "on" && *s.body_contact != "off")
            throw Error("--body-contact", "", "expected on or off, got '" + *s.body_contact + "'");
        scene.world.contact.bodies = *s.body_contact == "on";
    }
    apply_body_model_overrides(s, scene);
    return scene;
}

// Frames to run: --steps, or --seconds rounded up to whole steps of dt, or one second by default.
long long frame_count(const SimulateSettings& s, double dt)
{
    if (s.steps && s.seconds) throw Error("--steps", "", "give either --steps or --seconds, not both");
    if (s.steps) {
        if (*s.steps < 0) throw Error("--steps", "", "must be >= 0");
        return *s.steps;
    }
    const double seconds = s.seconds.value_or(1.0);
    if (!(seconds >= 0.0) || !std::isfinite(seconds))
        throw Error("--seconds", "", "must be a finite number >= 0");
    // The tolerance keeps T = n * dt from rounding up to n + 1 steps.
    return static_cast<long long>(std::ceil(seconds / dt - 1e-9));
}

nlohmann::ordered_json point(Vec2 p)
{
    return nlohmann::ordered_json::array({p.x, p.y});
}

nlohmann::ordered_json body_state(const World& world, BodyId id, const SceneBody& scene_body)
{
    const Body& b = world.body(id);
    nlohmann::ordered_json particles = nlohmann::ordered_json::array();
    nlohmann::ordered_json velocities = nlohmann::ordered_json::array();
    for (std::uint32_t p = b.first_particle; p < b.first_particle + b.particle_count; ++p) {
        particles.push_back(point(world.position(p)));
        velocities.push_back(point(world.velocity(p)));
    }
    nlohmann::ordered_json body = nlohmann::ordered_json::object();
    body["asset"] = scene_body.asset.generic_string();
    body["particles"] = std::move(particles);
    body["velocities"] = std::move(velocities);
    body["center_of_mass"] = point(world.center_of_mass(id));
    body["area"] = world.hull_area(id);
    body["rest_area"] = b.rest_area;
    body["perimeter"] = world.hull_perimeter(id);
    body["rest_perimeter"] = b.rest_perimeter;
    body["pressure"] = b.model.pressure;
    body["shape_stiffness"] = b.model.shape_stiffness;
    body["shape_linear"] = b.model.shape_linear;
    return body;
}

// What attachments broke and springs tore over the whole run (World::broken_attachments and
// torn_springs list one step call's).
struct Breakage {
    std::size_t broken_attachments = 0;
    std::size_t torn_springs = 0;
};

nlohmann::ordered_json final_state(const World& world, const Scene& scene, const std::vector<BodyId>& ids,
                                   const std::vector<Removal>& removals, long long frames, Breakage breakage)
{
    nlohmann::ordered_json state = nlohmann::ordered_json::object();
    state["time"] = world.time();
    state["steps"] = frames;
    state["integrator"] = to_string(scene.world.integrator);
    state["substeps"] = world.substeps();
    state["body_contact"] = scene.world.contact.bodies;
    state["kinetic_energy"] = world.kinetic_energy();
    state["potential_energy"] = world.potential_energy();
    state["attachments"] = world.attachment_count();
    state["pins"] = world.pin_count();
    state["broken_attachments"] = breakage.broken_attachments;
    state["torn_springs"] = breakage.torn_springs;
    nlohmann::ordered_json bodies = nlohmann::ordered_json::array();
    for_each_scene_body(world, ids, [&](std::size_t k, BodyId id) {
        bodies.push_back(body_state(world, id, scene.bodies[k]));
        bodies.back()["scene_body"] = k;
    });
    const nlohmann::json outlines = drawn_outlines(world); // what is drawn, shape keeping applied
    for (std::size_t k = 0; k < bodies.size(); ++k) bodies[k]["outline"] = outlines[k];
    state["bodies"] = std::move(bodies);
    if (!removals.empty()) {
        nlohmann::ordered_json removed = nlohmann::ordered_json::array();
        for (const Removal& r : removals)
            if (r.done) removed.push_back({{"scene_body", r.body}, {"time", r.time}});
        state["removed"] = std::move(removed);
    }
    return state;
}

// Names in the trace: a body by its scene index, an obstacle by its place in the scene's lists
// (load_world adds scene.obstacles, scene.sensors, then scene.kinematic_obstacles, so a fresh
// world's slots follow that order).
struct TraceNames {
    const std::vector<BodyId>& ids;
    std::size_t obstacles = 0, sensors = 0;

    nlohmann::ordered_json body(BodyId id) const
    {
        for (std::size_t k = 0; k < ids.size(); ++k)
            if (ids[k] == id) return k;
        return nullptr;
    }
    void other(nlohmann::ordered_json& event, BodyId body_id, ObstacleId obstacle) const
    {
        if (obstacle.generation == 0) {
            event["other"] = body(body_id);
        } else if (obstacle.slot < obstacles) {
            event["obstacle"] = obstacle.slot;
        } else if (obstacle.slot < obstacles + sensors) {
            event["sensor"] = obstacle.slot - obstacles;
        } else {
            event["kinematic_obstacle"] = obstacle.slot - obstacles - sensors;
        }
    }
};

// A frame's events (World::contact_begins ... sleep_events), or null when there were none.
nlohmann::ordered_json frame_events(const World& world, const TraceNames& names)
{
    nlohmann::ordered_json events = nlohmann::ordered_json::object();
    const auto contacts = [&](std::span<const ContactEvent> list, bool begin) {
        nlohmann::ordered_json out = nlohmann::ordered_json::array();
        for (const ContactEvent& e : list) {
            nlohmann::ordered_json event{{"body", names.body(e.body)}};
            names.other(event, e.other, e.obstacle);
            if (begin) {
                event["point"] = point(e.point);
                event["normal"] = point(e.normal);
                event["approach_speed"] = e.approach_speed;
            }
            out.push_back(std::move(event));
        }
        return out;
    };
    const auto visits = [&](std::span<const SensorEvent> list) {
        nlohmann::ordered_json out = nlohmann::ordered_json::array();
        for (const SensorEvent& e : list) {
            nlohmann::ordered_json event{{"visitor", names.body(e.visitor)}};
            if (e.sensor_body.generation != 0)
                event["sensor_body"] = names.body(e.sensor_body);
            else
                names.other(event, {}, e.sensor_obstacle);
            out.push_back(std::move(event));
        }
        return out;
    };
    if (!world.contact_begins().empty()) events["contact_begins"] = contacts(world.contact_begins(), true);
    if (!world.contact_ends().empty()) events["contact_ends"] = contacts(world.contact_ends(), false);
    if (!world.sensor_enters().empty()) events["sensor_enters"] = visits(world.sensor_enters());
    if (!world.sensor_exits().empty()) events["sensor_exits"] = visits(world.sensor_exits());
    for (const SleepEvent& e : world.sleep_events())
        events[e.asleep ? "fell_asleep" : "woke"].push_back(names.body(e.body));
    return events;
}

std::string trace_line(const World& world, const std::vector<BodyId>& ids, long long frame,
                       const TraceNames& names)
{
    nlohmann::ordered_json line = nlohmann::ordered_json::object();
    line["step"] = frame;
    line["time"] = world.time();
    const double kinetic = world.kinetic_energy();
    const double potential = world.potential_energy();
    line["kinetic_energy"] = kinetic;
    line["potential_energy"] = potential;
    line["total_energy"] = kinetic + potential;
    line["contacts"] = world.last_contacts();
    line["body_contacts"] = world.last_body_contacts();
    line["broken_attachments"] = world.broken_attachments().size();
    line["torn_springs"] = world.torn_springs().size();
    nlohmann::ordered_json bodies = nlohmann::ordered_json::array();
    for_each_scene_body(world, ids, [&](std::size_t k, BodyId id) {
        const Box box = world.bounding_box(id);
        bodies.push_back({{"scene_body", k},
                          {"center_of_mass", point(world.center_of_mass(id))},
                          {"area", world.hull_area(id)},
                          {"perimeter", world.hull_perimeter(id)},
                          {"min", point(box.min)},
                          {"max", point(box.max)}});
    });
    line["bodies"] = std::move(bodies);
    nlohmann::ordered_json events = frame_events(world, names);
    if (!events.empty()) line["events"] = std::move(events);
    return line.dump() + '\n';
}

// One line when a body's stable step is shorter than the step the world takes: it will blow up.
void warn_if_unstable(const World& world, const Scene& scene, std::ostream& out)
{
    const std::optional<StabilityWarning> w = world.stability_warning();
    if (!w) return;
    const std::string needed = w->substeps_needed > World::max_auto_substeps
                                   ? "more than " + std::to_string(World::max_auto_substeps)
                                   : std::to_string(w->substeps_needed);
    const std::size_t body = world.body_index(w->body); // before any removal: the scene's order
    std::ostringstream line;
    line.precision(3); // milliseconds to 3 significant digits
    line << "meko simulate: warning: body " << body << " (" << scene.bodies[body].asset.generic_string()
         << ") is stable up to a step of " << w->stable_step * 1e3 << " ms with "
         << to_string(scene.world.integrator) << ", the world steps " << w->step * 1e3
         << " ms: it will blow up; " << needed << " substeps (or --substeps auto) would be stable\n";
    out << line.str();
}

// Destroys the bodies whose time has come (the frame's end reached it, within rounding).
void remove_due(World& world, const std::vector<BodyId>& ids, std::vector<Removal>& removals)
{
    for (Removal& r : removals) {
        if (r.done || !(world.time() >= r.time - 1e-12)) continue;
        world.destroy_body(ids[r.body]);
        r.done = true;
    }
}

void run_simulate(const SimulateSettings& s)
{
    const Scene scene = scene_with_overrides(s);
    const long long frames = frame_count(s, scene.world.dt);
    std::vector<Removal> removals = parse_removals(s.remove, scene.bodies.size());
    World world = load_world(scene);
    std::vector<BodyId> ids;
    for (const Body& body : world.bodies()) ids.push_back(body.id);
    warn_if_unstable(world, scene, std::cerr);
    FrameWriter frame_writer(s.frames, scene, world);
    frame_writer.write(world, 0);
    std::string trace;
    const TraceNames names{ids, scene.obstacles.size(), scene.sensors.size()};
    Breakage breakage;
    for (long long frame = 1; frame <= frames; ++frame) {
        apply_scene_torques(world, scene, ids);
        apply_scene_motions(world, scene);
        // Headless there is no wall clock: in variable mode every frame lasts dt.
        if (scene.world.stepping == TimeStepping::variable) {
            world.update(scene.world.dt);
        } else {
            world.step();
        }
        breakage.broken_attachments += world.broken_attachments().size();
        breakage.torn_springs += world.torn_springs().size();
        remove_due(world, ids, removals);
        if (s.trace) trace += trace_line(world, ids, frame, names);
        frame_writer.write(world, frame);
    }
    write_file_atomically(s.out, final_state(world, scene, ids, removals, frames, breakage).dump(2) + '\n');
    if (s.trace) write_file_atomically(*s.trace, trace);
}

} // namespace

void add_simulate_command(CLI::App& app, int& exit_code)
{
    auto settings = std::make_shared<SimulateSettings>();
    auto* sub = app.add_subcommand(
        "simulate", "Run a scene headless and write its final state (and a per-frame trace) as JSON.");
    sub->add_option("scene", settings->scene, "scene file (.scene.json)")->required();
    sub->add_option("--steps", settings->steps, "fixed steps (frames) to run");
    sub->add_option("--seconds", settings->seconds,
                    "simulated seconds to run, rounded up to whole steps (default 1)");
    sub->add_option("--dt", settings->dt, "fixed step in seconds (overrides the scene)");
    sub->add_option("--substeps", settings->substeps,
                    "integrator steps per fixed step, or auto: the fewest that keep every body stable "
                    "(overrides the scene; scenes default to auto)");
    sub->add_option("--workers", settings->workers,
                    "threads sharing each step, 0 = one per core (overrides the scene; the result "
                    "is the same for any count)");
    sub->add_option("--sleeping", settings->sleeping,
                    "on or off: bodies at rest stop being integrated until woken (overrides the scene)");
    sub->add_option("--integrator", settings->integrator,
                    std::string("integrator (overrides the scene): ") + integrator_names());
    sub->add_option("--body-contact", settings->body_contact,
                    "on or off: bodies collide with each other (overrides the scene's contact.bodies)");
    sub->add_option("--pressure", settings->pressure,
                    "gas pressure of every body in N/m, 0 = none (overrides the scene and the assets)");
    sub->add_option(
        "--shape-stiffness", settings->shape_stiffness,
        "shape matching of every body: pull toward the rest shape per 1/60 s, 0 = off, 1 = rigid");
    sub->add_option("--shape-linear", settings->shape_linear,
                    "shape matching of every body: fraction of the goal that may squash and stretch");
    sub->add_option("--out", settings->out, "final state JSON file (written atomically)")->required();
    sub->add_option("--trace", settings->trace, "JSON Lines file with one line of metrics per frame");
    sub->add_option("--remove", settings->remove,
                    "BODY@SECONDS: destroy scene body BODY (its index in the scene) at the end of the first "
                    "frame that reaches SECONDS; repeatable");
    add_frame_options(*sub, settings->frames);
    sub->callback([settings, &exit_code] {
        run_simulate(*settings);
        exit_code = 0;
    });
}

} // namespace meko::cli
