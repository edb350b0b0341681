// The .scene.json format: gravity, static obstacles, bodies and time-stepping settings.
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"
#include "meko/internal/json_fields.hpp"
#include "meko/scene.hpp"

namespace meko {
namespace {

using Json = nlohmann::ordered_json;
using detail::index_path;
using detail::member_path;

constexpr const char* format_name = "meko-scene";
constexpr int scene_version = 1;
// More substeps than this per dt is a typo, not a simulation anyone can wait for.
constexpr int max_substeps = 1000;
// Threads per step, as WorldDef::workers allows (0 = one per core).
constexpr int max_workers = 256;
// How far a triangle end's weights may sum from 1 (rounding of weights written by hand, as 1/3).
constexpr double weight_sum_tolerance = 1e-9;

// The attachment kinds by their scene-file names.
struct AttachmentKindName {
    AttachmentKind kind;
    const char* name;
};
constexpr AttachmentKindName attachment_kind_names[] = {{AttachmentKind::spring, "spring"},
                                                        {AttachmentKind::rope, "rope"}};

const char* kind_name(AttachmentKind kind)
{
    for (const auto& entry : attachment_kind_names)
        if (entry.kind == kind) return entry.name;
    return "spring";
}

// Reads the fields of a parsed .scene.json document.
class SceneReader {
public:
    explicit SceneReader(std::string_view source) : f(source) {}

    Scene read(const Json& doc) const
    {
        f.expect_object(doc, "");
        check_format(doc);
        f.reject_unknown_keys(doc,
                              {"format", "version", "gravity", "obstacles", "sensors", "kinematic_obstacles",
                               "bodies", "attachments", "integrator", "stepping", "dt", "substeps", "workers",
                               "sleeping", "contact"},
                              "");
        Scene scene;
        if (const Json* v = f.find(doc, "gravity")) scene.world.gravity = f.vec2(*v, "gravity");
        if (const Json* v = f.find(doc, "obstacles")) scene.obstacles = read_obstacles(*v);
        if (const Json* v = f.find(doc, "sensors")) scene.sensors = read_sensors(*v);
        if (const Json* v = f.find(doc, "kinematic_obstacles"))
            scene.kinematic_obstacles = read_kinematic(*v);
        scene.bodies = read_bodies(f.require(doc, "bodies", ""));
        if (const Json* v = f.find(doc, "attachments"))
            scene.attachments = read_attachments(*v, scene.bodies.size());
        if (const Json* v = f.find(doc, "integrator")) scene.world.integrator = read_integrator(*v);
        if (const Json* v = f.find(doc, "stepping")) scene.world.stepping = read_stepping(*v);
        if (const Json* v = f.find(doc, "dt")) scene.world.dt = positive(*v, "dt");
        if (const Json* v = f.find(doc, "substeps")) scene.world.substeps = read_substeps(*v);
        if (const Json* v = f.find(doc, "workers"))
            scene.world.workers = static_cast<int>(f.integer(*v, "workers", 0, max_workers));
        if (const Json* v = f.find(doc, "sleeping")) scene.world.sleeping = f.boolean(*v, "sleeping");
        if (const Json* v = f.find(doc, "contact")) read_contact(*v, scene.world.contact);
        return scene;
    }

private:
    // "auto" (the default: as many as stability needs) or a count.
    int read_substeps(const Json& v) const
    {
        if (v.is_string() && v.get<std::string>() == "auto") return auto_substeps;
        if (v.is_string())
            f.fail("substeps", "expected \"auto\" or an integer in [1, " + std::to_string(max_substeps) +
                                   "], got \"" + v.get<std::string>() + "\"");
        return static_cast<int>(f.integer(v, "substeps", 1, max_substeps));
    }

    void check_format(const Json& doc) const
    {
        const std::string format = f.string(f.require(doc, "format", ""), "format");
        if (format != format_name) f.fail("format", "expected \"meko-scene\", got \"" + format + "\"");
        const auto version = f.integer(f.require(doc, "version", ""), "version", 0, 0xFFFF);
        if (version != scene_version)
            f.fail("version", "unsupported version " + std::to_string(version) + " (this runtime reads " +
                                  std::to_string(scene_version) + ")");
    }

    double positive(const Json& v, const std::string& at) const
    {
        const double x = f.number(v, at);
        if (!(x > 0.0)) f.fail(at, "must be > 0, got " + v.dump());
        return x;
    }

    double non_negative(const Json& v, const std::string& at) const
    {
        const double x = f.number(v, at);
        if (x < 0.0) f.fail(at, "must be >= 0, got " + v.dump());
        return x;
    }

    double unit_interval(const Json& v, const std::string& at) const
    {
        const double x = f.number(v, at);
        if (x < 0.0 || x > 1.0) f.fail(at, "must be in [0, 1], got " + v.dump());
        return x;
    }

    std::vector<Vec2> read_polyline(const Json& v, const std::string& at) const
    {
        f.expect_array(v, at);
        if (v.size() < 2) f.fail(at, "a polyline needs at least 2 points, got " + std::to_string(v.size()));
        std::vector<Vec2> polyline;
        for (std::size_t p = 0; p < v.size(); ++p) {
            const Vec2 point = f.vec2(v[p], index_path(at, p));
            if (!polyline.empty() && point == polyline.back())
                f.fail(index_path(at, p), "repeats the previous point (a zero-length segment)");
            polyline.push_back(point);
        }
        return polyline;
    }

    std::vector<std::vector<Vec2>> read_obstacles(const Json& v) const
    {
        f.expect_array(v, "obstacles");
        std::vector<std::vector<Vec2>> obstacles;
        for (std::size_t k = 0; k < v.size(); ++k)
            obstacles.push_back(read_polyline(v[k], index_path("obstacles", k)));
        return obstacles;
    }

    std::uint64_t user_data(const Json& v, const std::string& at) const
    {
        return static_cast<std::uint64_t>(f.integer(v, at, 0, std::numeric_limits<std::int64_t>::max()));
    }

    std::vector<SceneSensor> read_sensors(const Json& v) const
    {
        f.expect_array(v, "sensors");
        std::vector<SceneSensor> sensors;
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string at = index_path("sensors", k);
            f.expect_object(v[k], at);
            f.reject_unknown_keys(v[k], {"points", "category", "mask", "user_data"}, at);
            SceneSensor sensor;
            sensor.points = read_polyline(f.require(v[k], "points", at), member_path(at, "points"));
            if (const Json* m = f.find(v[k], "category"))
                sensor.category = f.u32(*m, member_path(at, "category"));
            if (const Json* m = f.find(v[k], "mask")) sensor.mask = f.u32(*m, member_path(at, "mask"));
            if (const Json* m = f.find(v[k], "user_data"))
                sensor.user_data = user_data(*m, member_path(at, "user_data"));
            sensors.push_back(std::move(sensor));
        }
        return sensors;
    }

    std::vector<SceneKinematicObstacle> read_kinematic(const Json& v) const
    {
        f.expect_array(v, "kinematic_obstacles");
        std::vector<SceneKinematicObstacle> obstacles;
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string at = index_path("kinematic_obstacles", k);
            f.expect_object(v[k], at);
            f.reject_unknown_keys(v[k], {"points", "position", "angle", "motion", "user_data"}, at);
            SceneKinematicObstacle o;
            o.points = read_polyline(f.require(v[k], "points", at), member_path(at, "points"));
            if (const Json* m = f.find(v[k], "position"))
                o.position = f.vec2(*m, member_path(at, "position"));
            if (const Json* m = f.find(v[k], "angle")) o.angle = f.number(*m, member_path(at, "angle"));
            if (const Json* m = f.find(v[k], "motion")) o.motion = read_motion(*m, member_path(at, "motion"));
            if (const Json* m = f.find(v[k], "user_data"))
                o.user_data = user_data(*m, member_path(at, "user_data"));
            obstacles.push_back(std::move(o));
        }
        return obstacles;
    }

    // {"kind": "linear", "to": [x, y], "period": T} or {"kind": "rotate", "rate": w}.
    SceneMotion read_motion(const Json& v, const std::string& at) const
    {
        f.expect_object(v, at);
        SceneMotion motion;
        const std::string kind = f.string(f.require(v, "kind", at), member_path(at, "kind"));
        if (kind == "linear") {
            f.reject_unknown_keys(v, {"kind", "to", "period"}, at);
            motion.kind = SceneMotion::Kind::linear;
            motion.to = f.vec2(f.require(v, "to", at), member_path(at, "to"));
            motion.period = positive(f.require(v, "period", at), member_path(at, "period"));
        } else if (kind == "rotate") {
            f.reject_unknown_keys(v, {"kind", "rate"}, at);
            motion.kind = SceneMotion::Kind::rotate;
            motion.rate = f.number(f.require(v, "rate", at), member_path(at, "rate"));
        } else {
            f.fail(member_path(at, "kind"), "unknown motion \"" + kind + "\" (expected linear or rotate)");
        }
        return motion;
    }

    std::vector<SceneBody> read_bodies(const Json& v) const
    {
        f.expect_array(v, "bodies");
        std::vector<SceneBody> bodies;
        for (std::size_t k = 0; k < v.size(); ++k) bodies.push_back(read_body(v[k], index_path("bodies", k)));
        return bodies;
    }

    SceneBody read_body(const Json& v, const std::string& at) const
    {
        f.expect_object(v, at);
        f.reject_unknown_keys(
            v, {"asset",           "position",        "velocity",      "rotation",   "scale", "shape_keeping",
                "stretch_limit",   "stiffness_scale", "damping_scale", "category",   "mask",  "pressure",
                "shape_stiffness", "shape_linear",    "tear_strain",   "plasticity", "pins",  "torque",
                "user_data",       "contact_events",  "sensor"},
            at);
        SceneBody body;
        const std::string asset = f.string(f.require(v, "asset", at), member_path(at, "asset"));
        if (asset.empty()) f.fail(member_path(at, "asset"), "must not be empty");
        body.asset = std::filesystem::path(asset);
        if (const Json* m = f.find(v, "position"))
            body.def.position = f.vec2(*m, member_path(at, "position"));
        if (const Json* m = f.find(v, "velocity"))
            body.def.velocity = f.vec2(*m, member_path(at, "velocity"));
        if (const Json* m = f.find(v, "rotation"))
            body.def.rotation = f.number(*m, member_path(at, "rotation"));
        if (const Json* m = f.find(v, "scale")) body.def.scale = positive(*m, member_path(at, "scale"));
        if (const Json* m = f.find(v, "shape_keeping")) {
            const std::string field = member_path(at, "shape_keeping");
            const std::string name = f.string(*m, field);
            const auto parsed = parse_shape_keeping(name);
            if (!parsed)
                f.fail(field, "unknown shape keeping \"" + name + "\" (expected none, perimeter or area)");
            body.def.shape_keeping = *parsed;
        }
        if (const Json* m = f.find(v, "stretch_limit"))
            body.def.stretch_limit = f.boolean(*m, member_path(at, "stretch_limit"));
        if (const Json* m = f.find(v, "stiffness_scale"))
            body.def.stiffness_scale = positive(*m, member_path(at, "stiffness_scale"));
        if (const Json* m = f.find(v, "damping_scale"))
            body.def.damping_scale = non_negative(*m, member_path(at, "damping_scale"));
        if (const Json* m = f.find(v, "category")) body.def.category = f.u32(*m, member_path(at, "category"));
        if (const Json* m = f.find(v, "mask")) body.def.mask = f.u32(*m, member_path(at, "mask"));
        if (const Json* m = f.find(v, "pressure"))
            body.def.pressure = non_negative(*m, member_path(at, "pressure"));
        if (const Json* m = f.find(v, "shape_stiffness"))
            body.def.shape_stiffness = unit_interval(*m, member_path(at, "shape_stiffness"));
        if (const Json* m = f.find(v, "shape_linear"))
            body.def.shape_linear = unit_interval(*m, member_path(at, "shape_linear"));
        read_holding(v, at, body);
        read_listening(v, at, body.def);
        return body;
    }

    // What the game hears about a body: its user data, contact events, whether it is a sensor.
    void read_listening(const Json& v, const std::string& at, BodyDef& def) const
    {
        if (const Json* m = f.find(v, "user_data"))
            def.user_data = user_data(*m, member_path(at, "user_data"));
        if (const Json* m = f.find(v, "contact_events"))
            def.contact_events = f.boolean(*m, member_path(at, "contact_events"));
        if (const Json* m = f.find(v, "sensor")) def.sensor = f.boolean(*m, member_path(at, "sensor"));
    }

    // What tears, dents, pins and turns a body.
    void read_holding(const Json& v, const std::string& at, SceneBody& body) const
    {
        if (const Json* m = f.find(v, "tear_strain"))
            body.def.tear_strain = non_negative(*m, member_path(at, "tear_strain"));
        if (const Json* m = f.find(v, "plasticity"))
            body.def.plasticity = read_plasticity(*m, member_path(at, "plasticity"));
        if (const Json* m = f.find(v, "pins")) body.pins = read_pins(*m, member_path(at, "pins"));
        if (const Json* m = f.find(v, "torque")) body.torque = f.number(*m, member_path(at, "torque"));
    }

    Plasticity read_plasticity(const Json& v, const std::string& at) const
    {
        f.expect_object(v, at);
        f.reject_unknown_keys(v, {"yield_strain", "creep", "limit"}, at);
        Plasticity plasticity;
        plasticity.yield_strain =
            non_negative(f.require(v, "yield_strain", at), member_path(at, "yield_strain"));
        plasticity.creep = non_negative(f.require(v, "creep", at), member_path(at, "creep"));
        plasticity.limit = non_negative(f.require(v, "limit", at), member_path(at, "limit"));
        return plasticity;
    }

    std::vector<ScenePin> read_pins(const Json& v, const std::string& at) const
    {
        f.expect_array(v, at);
        std::vector<ScenePin> pins;
        std::set<std::uint32_t> pinned;
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string pin_at = index_path(at, k);
            f.expect_object(v[k], pin_at);
            f.reject_unknown_keys(v[k], {"particle", "target"}, pin_at);
            ScenePin pin;
            const std::string particle_at = member_path(pin_at, "particle");
            pin.particle = f.u32(f.require(v[k], "particle", pin_at), particle_at);
            if (!pinned.insert(pin.particle).second)
                f.fail(particle_at, "particle " + std::to_string(pin.particle) + " is pinned twice");
            if (const Json* m = f.find(v[k], "target"))
                pin.target = f.vec2(*m, member_path(pin_at, "target"));
            pins.push_back(pin);
        }
        return pins;
    }

    std::vector<SceneAttachment> read_attachments(const Json& v, std::size_t bodies) const
    {
        f.expect_array(v, "attachments");
        std::vector<SceneAttachment> attachments;
        for (std::size_t k = 0; k < v.size(); ++k)
            attachments.push_back(read_attachment(v[k], index_path("attachments", k), bodies));
        return attachments;
    }

    SceneAttachment read_attachment(const Json& v, const std::string& at, std::size_t bodies) const
    {
        f.expect_object(v, at);
        f.reject_unknown_keys(v,
                              {"a", "b", "kind", "rest_length", "stiffness", "damping", "frequency",
                               "damping_ratio", "max_force"},
                              at);
        SceneAttachment attachment;
        attachment.def.a =
            read_end(f.require(v, "a", at), member_path(at, "a"), bodies, attachment.bodies[0]);
        attachment.def.b =
            read_end(f.require(v, "b", at), member_path(at, "b"), bodies, attachment.bodies[1]);
        if (!attachment.bodies[0] && !attachment.bodies[1])
            f.fail(at, "both ends are world points (at least one end must be on a body)");
        attachment.def.kind = read_kind(f.require(v, "kind", at), member_path(at, "kind"));
        read_coefficients(v, at, attachment.def);
        return attachment;
    }

    // END: {"body": I, "particle": N}, {"body": I, "triangle": T, "weights": [a, b, c]} or
    // {"point": [x, y]}; `body` receives I (empty for a world point).
    AttachmentPoint read_end(const Json& v, const std::string& at, std::size_t bodies,
                             std::optional<std::size_t>& body) const
    {
        f.expect_object(v, at);
        const bool on_body = f.find(v, "body") != nullptr;
        if (!on_body && f.find(v, "point") == nullptr)
            f.fail(at, R"(expected {"body", "particle"}, {"body", "triangle", "weights"} or {"point"})");
        if (on_body && f.find(v, "point") != nullptr)
            f.fail(at, R"(has both "point" and "body" (a world point or a body's point, not both))");
        if (!on_body) {
            f.reject_unknown_keys(v, {"point"}, at);
            return world_point(f.vec2(*f.find(v, "point"), member_path(at, "point")));
        }
        body = read_body_index(*f.find(v, "body"), member_path(at, "body"), bodies);
        const bool on_triangle = f.find(v, "triangle") != nullptr;
        if (on_triangle && f.find(v, "particle") != nullptr)
            f.fail(at, R"(has both "particle" and "triangle" (one particle, or a point in one triangle))");
        if (!on_triangle) {
            f.reject_unknown_keys(v, {"body", "particle"}, at);
            return particle_point({}, f.u32(f.require(v, "particle", at), member_path(at, "particle")));
        }
        f.reject_unknown_keys(v, {"body", "triangle", "weights"}, at);
        const std::uint32_t triangle = f.u32(*f.find(v, "triangle"), member_path(at, "triangle"));
        return triangle_point({}, triangle,
                              read_weights(f.require(v, "weights", at), member_path(at, "weights")));
    }

    std::size_t read_body_index(const Json& v, const std::string& at, std::size_t bodies) const
    {
        const std::uint32_t index = f.u32(v, at);
        if (index >= bodies)
            f.fail(at, std::to_string(index) + " is out of range (the scene has " + std::to_string(bodies) +
                           (bodies == 1 ? " body)" : " bodies)"));
        return index;
    }

    std::array<double, 3> read_weights(const Json& v, const std::string& at) const
    {
        if (!v.is_array() || v.size() != 3) f.fail(at, "expected [a, b, c]");
        std::array<double, 3> weights{};
        double sum = 0.0;
        for (std::size_t k = 0; k < 3; ++k) {
            weights[k] = unit_interval(v[k], index_path(at, k));
            sum += weights[k];
        }
        if (!(std::abs(sum - 1.0) <= weight_sum_tolerance))
            f.fail(at, "must sum to 1, got " + Json(sum).dump());
        return weights;
    }

    AttachmentKind read_kind(const Json& v, const std::string& at) const
    {
        const std::string name = f.string(v, at);
        for (const auto& entry : attachment_kind_names)
            if (name == entry.name) return entry.kind;
        f.fail(at, "unknown kind \"" + name + "\" (expected spring or rope)");
    }

    // Either stiffness and damping, or frequency and damping_ratio (joint.hpp), and when it breaks.
    void read_coefficients(const Json& v, const std::string& at, AttachmentDef& def) const
    {
        if (const Json* m = f.find(v, "rest_length"))
            def.rest_length = non_negative(*m, member_path(at, "rest_length"));
        if (const Json* m = f.find(v, "max_force"))
            def.max_force = positive(*m, member_path(at, "max_force"));
        if (const Json* m = f.find(v, "frequency")) {
            def.frequency = positive(*m, member_path(at, "frequency"));
            for (const char* unused : {"stiffness", "damping"})
                if (f.find(v, unused) != nullptr)
                    f.fail(member_path(at, unused),
                           "not used with a frequency (give stiffness and damping, or "
                           "frequency and damping_ratio)");
            if (const Json* r = f.find(v, "damping_ratio"))
                def.damping_ratio = non_negative(*r, member_path(at, "damping_ratio"));
            return;
        }
        if (f.find(v, "damping_ratio") != nullptr)
            f.fail(member_path(at, "damping_ratio"), "used only with a frequency");
        if (f.find(v, "stiffness") == nullptr) f.fail(at, R"(needs "stiffness" (N/m) or "frequency" (Hz))");
        def.stiffness = non_negative(*f.find(v, "stiffness"), member_path(at, "stiffness"));
        if (const Json* m = f.find(v, "damping")) def.damping = non_negative(*m, member_path(at, "damping"));
    }

    Integrator read_integrator(const Json& v) const
    {
        const std::string name = f.string(v, "integrator");
        const auto parsed = parse_integrator(name);
        if (!parsed)
            f.fail("integrator", "unknown integrator \"" + name +
                                     "\" (expected paper-euler, euler, symplectic-euler, verlet, rk2, rk4, "
                                     "implicit-euler or xpbd)");
        return *parsed;
    }

    TimeStepping read_stepping(const Json& v) const
    {
        const std::string name = f.string(v, "stepping");
        const auto parsed = parse_time_stepping(name);
        if (!parsed) f.fail("stepping", "unknown stepping \"" + name + "\" (expected fixed or variable)");
        return *parsed;
    }

    void read_contact(const Json& v, ContactModel& contact) const
    {
        f.expect_object(v, "contact");
        f.reject_unknown_keys(v, {"restitution", "friction", "bodies", "self"}, "contact");
        if (const Json* m = f.find(v, "restitution"))
            contact.restitution = unit_interval(*m, "contact.restitution");
        if (const Json* m = f.find(v, "friction")) contact.friction = unit_interval(*m, "contact.friction");
        if (const Json* m = f.find(v, "bodies")) contact.bodies = f.boolean(*m, "contact.bodies");
        if (const Json* m = f.find(v, "self")) contact.self = f.boolean(*m, "contact.self");
    }

    detail::JsonFields f;
};

Json vec2_json(Vec2 v)
{
    return Json::array({v.x, v.y});
}

// The keys of tearing, plasticity, pins and torque, each only when it is not the default (so a scene
// without them reads as it always did).
void add_holding_json(Json& body, const SceneBody& b)
{
    if (b.def.tear_strain != 0.0) body["tear_strain"] = b.def.tear_strain;
    const Plasticity& plastic = b.def.plasticity;
    if (plastic.yield_strain != 0.0 || plastic.creep != 0.0 || plastic.limit != 0.0)
        body["plasticity"] =
            Json{{"yield_strain", plastic.yield_strain}, {"creep", plastic.creep}, {"limit", plastic.limit}};
    if (!b.pins.empty()) {
        Json pins = Json::array();
        for (const ScenePin& pin : b.pins) {
            Json p{{"particle", pin.particle}};
            if (pin.target) p["target"] = vec2_json(*pin.target);
            pins.push_back(p);
        }
        body["pins"] = pins;
    }
    if (b.torque != 0.0) body["torque"] = b.torque;
    if (b.def.user_data != 0) body["user_data"] = b.def.user_data;
    if (b.def.contact_events) body["contact_events"] = true;
    if (b.def.sensor) body["sensor"] = true;
}

Json body_json(const SceneBody& b)
{
    Json body{{"asset", b.asset.generic_string()},
              {"position", vec2_json(b.def.position)},
              {"velocity", vec2_json(b.def.velocity)},
              {"rotation", b.def.rotation},
              {"scale", b.def.scale},
              {"shape_keeping", to_string(b.def.shape_keeping)}};
    if (b.def.stretch_limit) body["stretch_limit"] = *b.def.stretch_limit;
    body["stiffness_scale"] = b.def.stiffness_scale;
    body["damping_scale"] = b.def.damping_scale;
    body["category"] = b.def.category;
    body["mask"] = b.def.mask;
    if (b.def.pressure) body["pressure"] = *b.def.pressure;
    if (b.def.shape_stiffness) body["shape_stiffness"] = *b.def.shape_stiffness;
    if (b.def.shape_linear) body["shape_linear"] = *b.def.shape_linear;
    add_holding_json(body, b);
    return body;
}

Json end_json(const AttachmentPoint& end, const std::optional<std::size_t>& body)
{
    if (!body) return Json{{"point", vec2_json(end.point)}};
    if (end.triangle == no_triangle) return Json{{"body", *body}, {"particle", end.particle}};
    return Json{{"body", *body},
                {"triangle", end.triangle},
                {"weights", Json::array({end.weights[0], end.weights[1], end.weights[2]})}};
}

// The coefficients of the form in use: a frequency replaces stiffness and damping (joint.hpp).
Json attachment_json(const SceneAttachment& a)
{
    const AttachmentDef& def = a.def;
    Json attachment{{"a", end_json(def.a, a.bodies[0])},
                    {"b", end_json(def.b, a.bodies[1])},
                    {"kind", kind_name(def.kind)}};
    if (def.rest_length) attachment["rest_length"] = *def.rest_length;
    if (def.frequency > 0.0) {
        attachment["frequency"] = def.frequency;
        attachment["damping_ratio"] = def.damping_ratio;
    } else {
        attachment["stiffness"] = def.stiffness;
        attachment["damping"] = def.damping;
    }
    // Unbreakable (infinite) is the default, which JSON cannot write: the key is left out.
    if (def.max_force != std::numeric_limits<double>::infinity()) attachment["max_force"] = def.max_force;
    return attachment;
}

Json kinematic_json(const SceneKinematicObstacle& o)
{
    Json points = Json::array();
    for (const Vec2 p : o.points) points.push_back(vec2_json(p));
    Json obstacle{{"points", points}, {"position", vec2_json(o.position)}, {"angle", o.angle}};
    if (o.motion.kind == SceneMotion::Kind::linear)
        obstacle["motion"] =
            Json{{"kind", "linear"}, {"to", vec2_json(o.motion.to)}, {"period", o.motion.period}};
    if (o.motion.kind == SceneMotion::Kind::rotate)
        obstacle["motion"] = Json{{"kind", "rotate"}, {"rate", o.motion.rate}};
    if (o.user_data != 0) obstacle["user_data"] = o.user_data;
    return obstacle;
}

Json scene_json(const Scene& scene)
{
    Json obstacles = Json::array();
    for (const auto& polyline : scene.obstacles) {
        Json points = Json::array();
        for (const Vec2 p : polyline) points.push_back(vec2_json(p));
        obstacles.push_back(points);
    }
    Json sensors = Json::array();
    for (const SceneSensor& s : scene.sensors) {
        Json points = Json::array();
        for (const Vec2 p : s.points) points.push_back(vec2_json(p));
        Json sensor{{"points", points}, {"category", s.category}, {"mask", s.mask}};
        if (s.user_data != 0) sensor["user_data"] = s.user_data;
        sensors.push_back(sensor);
    }
    Json kinematic = Json::array();
    for (const SceneKinematicObstacle& o : scene.kinematic_obstacles) kinematic.push_back(kinematic_json(o));
    Json bodies = Json::array();
    for (const SceneBody& b : scene.bodies) bodies.push_back(body_json(b));
    const Json contact{{"restitution", scene.world.contact.restitution},
                       {"friction", scene.world.contact.friction},
                       {"bodies", scene.world.contact.bodies},
                       {"self", scene.world.contact.self}};
    Json doc{{"format", format_name},
             {"version", scene_version},
             {"gravity", vec2_json(scene.world.gravity)},
             {"integrator", to_string(scene.world.integrator)},
             {"stepping", to_string(scene.world.stepping)},
             {"dt", scene.world.dt},
             {"substeps", scene.world.substeps == auto_substeps ? Json("auto") : Json(scene.world.substeps)},
             {"workers", scene.world.workers},
             {"sleeping", scene.world.sleeping},
             {"contact", contact},
             {"obstacles", obstacles},
             {"bodies", bodies}};
    if (!scene.sensors.empty()) doc["sensors"] = sensors;
    if (!scene.kinematic_obstacles.empty()) doc["kinematic_obstacles"] = kinematic;
    if (!scene.attachments.empty()) {
        Json attachments = Json::array();
        for (const SceneAttachment& a : scene.attachments) attachments.push_back(attachment_json(a));
        doc["attachments"] = attachments;
    }
    return doc;
}

} // namespace

Scene decode_scene_json(std::string_view text, std::string_view source)
{
    detail::check_json_shape(text, source, ".scene.json");
    Scene scene = SceneReader(source).read(detail::parse_json(text, source));
    scene.source = std::string(source);
    return scene;
}

Scene read_scene(const std::filesystem::path& path)
{
    const std::vector<std::byte> bytes = read_file_bytes(path);
    Scene scene = decode_scene_json(
        std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path.string());
    scene.directory = path.parent_path();
    return scene;
}

std::string encode_scene_json(const Scene& scene)
{
    std::string text = detail::layout_json(scene_json(scene));
    // Decoding what was encoded applies every field rule, so no invalid scene is ever written out
    // (a NaN would otherwise turn into null and fail only when read back).
    decode_scene_json(text, "scene to encode");
    return text;
}

std::filesystem::path resolve_asset_path(const Scene& scene, const SceneBody& body)
{
    if (body.asset.is_absolute() || scene.directory.empty()) return body.asset.lexically_normal();
    return (scene.directory / body.asset).lexically_normal();
}

} // namespace meko
