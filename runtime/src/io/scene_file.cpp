// The .scene.json format: gravity, static obstacles, bodies and time-stepping settings.
#include <cmath>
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

// Reads the fields of a parsed .scene.json document.
class SceneReader {
public:
    explicit SceneReader(std::string_view source) : f(source) {}

    Scene read(const Json& doc) const
    {
        f.expect_object(doc, "");
        check_format(doc);
        f.reject_unknown_keys(doc,
                              {"format", "version", "gravity", "obstacles", "bodies", "integrator",
                               "stepping", "dt", "substeps", "workers", "sleeping", "contact"},
                              "");
        Scene scene;
        if (const Json* v = f.find(doc, "gravity")) scene.world.gravity = f.vec2(*v, "gravity");
        if (const Json* v = f.find(doc, "obstacles")) scene.obstacles = read_obstacles(*v);
        scene.bodies = read_bodies(f.require(doc, "bodies", ""));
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

    std::vector<std::vector<Vec2>> read_obstacles(const Json& v) const
    {
        f.expect_array(v, "obstacles");
        std::vector<std::vector<Vec2>> obstacles;
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string at = index_path("obstacles", k);
            f.expect_array(v[k], at);
            if (v[k].size() < 2)
                f.fail(at, "a polyline needs at least 2 points, got " + std::to_string(v[k].size()));
            std::vector<Vec2> polyline;
            for (std::size_t p = 0; p < v[k].size(); ++p) {
                const Vec2 point = f.vec2(v[k][p], index_path(at, p));
                if (!polyline.empty() && point == polyline.back())
                    f.fail(index_path(at, p), "repeats the previous point (a zero-length segment)");
                polyline.push_back(point);
            }
            obstacles.push_back(std::move(polyline));
        }
        return obstacles;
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
        f.reject_unknown_keys(v,
                              {"asset", "position", "velocity", "rotation", "scale", "shape_keeping",
                               "stretch_limit", "stiffness_scale", "damping_scale", "category", "mask",
                               "pressure", "shape_stiffness", "shape_linear"},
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
        return body;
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
    return body;
}

Json scene_json(const Scene& scene)
{
    Json obstacles = Json::array();
    for (const auto& polyline : scene.obstacles) {
        Json points = Json::array();
        for (const Vec2 p : polyline) points.push_back(vec2_json(p));
        obstacles.push_back(points);
    }
    Json bodies = Json::array();
    for (const SceneBody& b : scene.bodies) bodies.push_back(body_json(b));
    const Json contact{{"restitution", scene.world.contact.restitution},
                       {"friction", scene.world.contact.friction},
                       {"bodies", scene.world.contact.bodies},
                       {"self", scene.world.contact.self}};
    return Json{
        {"format", format_name},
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
}

} // namespace

Scene decode_scene_json(std::string_view text, std::string_view source)
{
    detail::check_json_shape(text, source, ".scene.json");
    return SceneReader(source).read(detail::parse_json(text, source));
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
