#include <map>
#include <string>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/field_path.hpp"
#include "meko/scene.hpp"

namespace meko {
namespace {

using detail::index_path;
using detail::member_path;

// What load_world's errors name: the scene's file or buffer.
std::string scene_source(const Scene& scene)
{
    return scene.source.empty() ? std::string("scene") : scene.source;
}

// Throws "<index> is out of range (body <body> has <count> <things>)" unless index < count.
void check_in_body(const Scene& scene, const std::string& field, std::uint32_t index, std::size_t body,
                   std::uint32_t count, const char* things)
{
    if (index < count) return;
    throw Error(scene_source(scene), field,
                std::to_string(index) + " is out of range (body " + std::to_string(body) + " has " +
                    std::to_string(count) + " " + things + ")");
}

// Runs a World call for the scene's `path`. The world names its own fields ("attachment.a.weights"):
// its error is rethrown naming the scene and the same field under `path` ("attachments[2].a.weights").
template <class Call>
auto for_field(const Scene& scene, const std::string& path, Call&& call)
{
    try {
        return call();
    } catch (const Error& e) {
        const std::size_t dot = e.field().find('.');
        throw Error(scene_source(scene), dot == std::string::npos ? path : path + e.field().substr(dot),
                    e.problem());
    }
}

std::vector<BodyId> add_bodies(World& world, const Scene& scene)
{
    // Bodies sharing an asset file read it once.
    std::map<std::filesystem::path, Asset> assets;
    std::vector<BodyId> ids;
    for (const SceneBody& body : scene.bodies) {
        const std::filesystem::path path = resolve_asset_path(scene, body);
        auto found = assets.find(path);
        if (found == assets.end()) found = assets.emplace(path, read_asset(path)).first;
        ids.push_back(world.add_body(found->second, body.def));
    }
    return ids;
}

void add_pins(World& world, const Scene& scene, const std::vector<BodyId>& ids)
{
    for (std::size_t k = 0; k < scene.bodies.size(); ++k) {
        const std::string pins = member_path(index_path("bodies", k), "pins");
        const std::vector<ScenePin>& body_pins = scene.bodies[k].pins;
        for (std::size_t p = 0; p < body_pins.size(); ++p) {
            const ScenePin& pin = body_pins[p];
            const std::string field = member_path(index_path(pins, p), "particle");
            check_in_body(scene, field, pin.particle, k, world.body(ids[k]).particle_count, "particles");
            for_field(scene, index_path(pins, p), [&] {
                return pin.target ? world.add_pin(ids[k], pin.particle, *pin.target)
                                  : world.add_pin(ids[k], pin.particle);
            });
        }
    }
}

// End `e` of a scene attachment with its body's id, its particle or triangle checked against the body.
AttachmentPoint placed_end(const World& world, const Scene& scene, const std::vector<BodyId>& ids,
                           std::size_t attachment, int e)
{
    const SceneAttachment& a = scene.attachments[attachment];
    const std::string at = member_path(index_path("attachments", attachment), e == 0 ? "a" : "b");
    AttachmentPoint end = e == 0 ? a.def.a : a.def.b;
    const std::optional<std::size_t> body = a.bodies[e];
    end.body = BodyId{};
    if (!body) return end;
    if (*body >= ids.size()) // the decoder checks files; a scene built in code may still be off
        throw Error(scene_source(scene), member_path(at, "body"),
                    std::to_string(*body) + " is out of range (the scene has " + std::to_string(ids.size()) +
                        (ids.size() == 1 ? " body)" : " bodies)"));
    end.body = ids[*body];
    const Body& b = world.body(end.body);
    if (end.triangle == no_triangle)
        check_in_body(scene, member_path(at, "particle"), end.particle, *body, b.particle_count, "particles");
    else
        check_in_body(scene, member_path(at, "triangle"), end.triangle, *body, b.triangle_count, "triangles");
    return end;
}

void add_attachments(World& world, const Scene& scene, const std::vector<BodyId>& ids)
{
    for (std::size_t k = 0; k < scene.attachments.size(); ++k) {
        AttachmentDef def = scene.attachments[k].def;
        def.a = placed_end(world, scene, ids, k, 0);
        def.b = placed_end(world, scene, ids, k, 1);
        for_field(scene, index_path("attachments", k), [&] { return world.add_attachment(def); });
    }
}

// Adds m_i * torque / I * perp(x_i - c) to each particle of the body (see apply_scene_torques).
void apply_torque(World& world, BodyId id, double torque)
{
    const Body& body = world.body(id);
    const Vec2 centre = world.center_of_mass(id);
    const std::span<const double> masses = world.masses();
    double inertia = 0.0;
    for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count; ++p)
        inertia += masses[p] * length_squared(world.position(p) - centre);
    if (!(inertia > 0.0)) return;
    for (std::uint32_t p = body.first_particle; p < body.first_particle + body.particle_count; ++p)
        world.apply_force(p, masses[p] * (torque / inertia) * perp(world.position(p) - centre));
}

} // namespace

World load_world(const Scene& scene)
{
    World world(scene.world);
    for (const auto& polyline : scene.obstacles) world.add_obstacle(polyline);
    for (const SceneSensor& s : scene.sensors) {
        ObstacleDef def;
        def.points = s.points;
        def.sensor = true;
        def.category = s.category;
        def.mask = s.mask;
        def.user_data = s.user_data;
        world.add_obstacle(def);
    }
    for (const SceneKinematicObstacle& o : scene.kinematic_obstacles) {
        ObstacleDef def;
        def.points = o.points;
        def.kinematic = true;
        def.position = o.position;
        def.angle = o.angle;
        def.user_data = o.user_data;
        world.add_obstacle(def);
    }
    const std::vector<BodyId> ids = add_bodies(world, scene);
    add_pins(world, scene, ids);
    add_attachments(world, scene, ids);
    return world;
}

void apply_scene_torques(World& world, const Scene& scene, std::span<const BodyId> bodies)
{
    for (std::size_t k = 0; k < scene.bodies.size() && k < bodies.size(); ++k)
        if (scene.bodies[k].torque != 0.0 && world.is_valid(bodies[k]))
            apply_torque(world, bodies[k], scene.bodies[k].torque);
}

} // namespace meko
