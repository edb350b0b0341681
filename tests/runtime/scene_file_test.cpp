// The .scene.json format: the documented example, defaults, round trips and every field rule.
#include <gtest/gtest.h>

#include <limits>
#include <map>

#include "asset_test_support.hpp"
#include "meko/scene.hpp"

namespace meko::format_test {
namespace {

void expect_same_end(const AttachmentPoint& a, const AttachmentPoint& b)
{
    EXPECT_EQ(a.particle, b.particle);
    EXPECT_EQ(a.triangle, b.triangle);
    EXPECT_EQ(a.weights, b.weights);
    EXPECT_EQ(a.point, b.point);
}

void expect_same_attachments(const Scene& a, const Scene& b)
{
    ASSERT_EQ(a.attachments.size(), b.attachments.size());
    for (std::size_t k = 0; k < a.attachments.size(); ++k) {
        const SceneAttachment &x = a.attachments[k], &y = b.attachments[k];
        EXPECT_EQ(x.bodies, y.bodies);
        expect_same_end(x.def.a, y.def.a);
        expect_same_end(x.def.b, y.def.b);
        EXPECT_EQ(x.def.kind, y.def.kind);
        EXPECT_EQ(x.def.rest_length, y.def.rest_length);
        EXPECT_EQ(x.def.stiffness, y.def.stiffness);
        EXPECT_EQ(x.def.damping, y.def.damping);
        EXPECT_EQ(x.def.frequency, y.def.frequency);
        EXPECT_EQ(x.def.damping_ratio, y.def.damping_ratio);
        EXPECT_EQ(x.def.max_force, y.def.max_force);
    }
}

void expect_same_holding(const SceneBody& x, const SceneBody& y)
{
    EXPECT_EQ(x.def.tear_strain, y.def.tear_strain);
    EXPECT_EQ(x.def.plasticity.yield_strain, y.def.plasticity.yield_strain);
    EXPECT_EQ(x.def.plasticity.creep, y.def.plasticity.creep);
    EXPECT_EQ(x.def.plasticity.limit, y.def.plasticity.limit);
    ASSERT_EQ(x.pins.size(), y.pins.size());
    for (std::size_t p = 0; p < x.pins.size(); ++p) {
        EXPECT_EQ(x.pins[p].particle, y.pins[p].particle);
        EXPECT_EQ(x.pins[p].target, y.pins[p].target);
    }
    EXPECT_EQ(x.torque, y.torque);
    EXPECT_EQ(x.def.user_data, y.def.user_data);
    EXPECT_EQ(x.def.contact_events, y.def.contact_events);
    EXPECT_EQ(x.def.sensor, y.def.sensor);
}

void expect_same_kinematic(const Scene& a, const Scene& b)
{
    ASSERT_EQ(a.kinematic_obstacles.size(), b.kinematic_obstacles.size());
    for (std::size_t k = 0; k < a.kinematic_obstacles.size(); ++k) {
        const SceneKinematicObstacle &x = a.kinematic_obstacles[k], &y = b.kinematic_obstacles[k];
        EXPECT_EQ(x.points, y.points);
        EXPECT_EQ(x.position, y.position);
        EXPECT_EQ(x.angle, y.angle);
        EXPECT_EQ(x.motion.kind, y.motion.kind);
        EXPECT_EQ(x.motion.to, y.motion.to);
        EXPECT_EQ(x.motion.period, y.motion.period);
        EXPECT_EQ(x.motion.rate, y.motion.rate);
        EXPECT_EQ(x.user_data, y.user_data);
    }
}

void expect_same_sensors(const Scene& a, const Scene& b)
{
    ASSERT_EQ(a.sensors.size(), b.sensors.size());
    for (std::size_t k = 0; k < a.sensors.size(); ++k) {
        EXPECT_EQ(a.sensors[k].points, b.sensors[k].points);
        EXPECT_EQ(a.sensors[k].category, b.sensors[k].category);
        EXPECT_EQ(a.sensors[k].mask, b.sensors[k].mask);
        EXPECT_EQ(a.sensors[k].user_data, b.sensors[k].user_data);
    }
}

void expect_same_scene(const Scene& a, const Scene& b)
{
    EXPECT_EQ(a.world.gravity, b.world.gravity);
    EXPECT_EQ(a.obstacles, b.obstacles);
    EXPECT_EQ(a.world.integrator, b.world.integrator);
    EXPECT_EQ(a.world.stepping, b.world.stepping);
    EXPECT_EQ(a.world.dt, b.world.dt);
    EXPECT_EQ(a.world.substeps, b.world.substeps);
    EXPECT_EQ(a.world.workers, b.world.workers);
    EXPECT_EQ(a.world.sleeping, b.world.sleeping);
    EXPECT_EQ(a.world.contact.restitution, b.world.contact.restitution);
    EXPECT_EQ(a.world.contact.friction, b.world.contact.friction);
    EXPECT_EQ(a.world.contact.bodies, b.world.contact.bodies);
    EXPECT_EQ(a.world.contact.self, b.world.contact.self);
    ASSERT_EQ(a.bodies.size(), b.bodies.size());
    for (std::size_t k = 0; k < a.bodies.size(); ++k) {
        const SceneBody &x = a.bodies[k], &y = b.bodies[k];
        EXPECT_EQ(x.asset, y.asset);
        EXPECT_EQ(x.def.position, y.def.position);
        EXPECT_EQ(x.def.velocity, y.def.velocity);
        EXPECT_EQ(x.def.rotation, y.def.rotation);
        EXPECT_EQ(x.def.scale, y.def.scale);
        EXPECT_EQ(x.def.shape_keeping, y.def.shape_keeping);
        EXPECT_EQ(x.def.stretch_limit, y.def.stretch_limit);
        EXPECT_EQ(x.def.stiffness_scale, y.def.stiffness_scale);
        EXPECT_EQ(x.def.damping_scale, y.def.damping_scale);
        EXPECT_EQ(x.def.category, y.def.category);
        EXPECT_EQ(x.def.mask, y.def.mask);
        EXPECT_EQ(x.def.pressure, y.def.pressure);
        EXPECT_EQ(x.def.shape_stiffness, y.def.shape_stiffness);
        EXPECT_EQ(x.def.shape_linear, y.def.shape_linear);
        expect_same_holding(x, y);
    }
    expect_same_attachments(a, b);
    expect_same_sensors(a, b);
    expect_same_kinematic(a, b);
}

TEST(SceneFile, LoadsTheDocumentedExample)
{
    const std::filesystem::path path = data_path("scenes/example.scene.json");
    const Scene s = read_scene(path);
    EXPECT_EQ(s.directory, path.parent_path());
    EXPECT_EQ(s.world.gravity, (Vec2{0.0, -9.81}));
    EXPECT_EQ(s.world.integrator, Integrator::symplectic_euler);
    EXPECT_EQ(s.world.stepping, TimeStepping::fixed);
    EXPECT_EQ(s.world.dt, 1.0 / 120.0);
    EXPECT_EQ(s.world.substeps, 4);
    EXPECT_EQ(s.world.contact.restitution, 0.2);
    EXPECT_EQ(s.world.contact.friction, 0.5);
    EXPECT_TRUE(s.world.contact.bodies);
    EXPECT_FALSE(s.world.contact.self);
    ASSERT_EQ(s.obstacles.size(), 3u);
    EXPECT_EQ(s.obstacles[2], (std::vector<Vec2>{{3.0, 2.0}, {6.0, 1.0}, {9.0, 2.5}}));
    ASSERT_EQ(s.bodies.size(), 2u);
    EXPECT_EQ(s.bodies[0].asset, "../assets/square.meko");
    EXPECT_EQ(s.bodies[0].def.velocity, (Vec2{1.5, 0.0}));
    EXPECT_EQ(s.bodies[0].def.rotation, 0.3);
    EXPECT_EQ(s.bodies[0].def.shape_keeping, ShapeKeeping::area);
    EXPECT_EQ(s.bodies[0].def.stretch_limit, std::nullopt);
    EXPECT_EQ(s.bodies[0].def.category, 1u);
    EXPECT_EQ(s.bodies[0].def.mask, 0xffffffffu);
    EXPECT_EQ(s.bodies[1].def.position, (Vec2{4.0, 5.0}));
    EXPECT_EQ(s.bodies[1].def.scale, 0.5);
    EXPECT_EQ(s.bodies[1].def.shape_keeping, ShapeKeeping::perimeter);
    EXPECT_EQ(s.bodies[1].def.stretch_limit, false);
    EXPECT_EQ(s.bodies[1].def.stiffness_scale, 2.0);
    EXPECT_EQ(s.bodies[1].def.damping_scale, 0.5);
    EXPECT_EQ(s.bodies[1].def.category, 2u);
    EXPECT_EQ(s.bodies[1].def.mask, 5u);
    // Asset paths are relative to the scene file, and both forms of the golden asset load.
    for (const SceneBody& body : s.bodies)
        expect_same_asset(read_asset(resolve_asset_path(s, body)), square_asset());
}

TEST(SceneFile, EncodingTheExampleGivesTheSameText)
{
    const std::filesystem::path path = data_path("scenes/example.scene.json");
    EXPECT_EQ(encode_scene_json(read_scene(path)), read_text(path));
}

TEST(SceneFile, OmittedFieldsTakeTheHeaderDefaults)
{
    const Scene s = read_scene(data_path("scenes/minimal.scene.json"));
    Scene expected;
    expected.bodies.resize(1);
    expected.bodies[0].asset = "../assets/square.meko";
    expect_same_scene(s, expected);
    EXPECT_EQ(s.world.gravity, (Vec2{0.0, -9.81}));
    EXPECT_EQ(s.world.integrator, Integrator::symplectic_euler);
    EXPECT_EQ(s.world.dt, 1.0 / 120.0);
    EXPECT_EQ(s.world.substeps, auto_substeps);
    EXPECT_EQ(s.world.contact.friction, 0.5);
    EXPECT_EQ(s.bodies[0].def.scale, 1.0);
    // Bodies collide with each other but not with themselves, and every body touches every other.
    EXPECT_TRUE(s.world.contact.bodies);
    EXPECT_FALSE(s.world.contact.self);
    EXPECT_EQ(s.bodies[0].def.category, default_category);
    EXPECT_EQ(s.bodies[0].def.mask, default_mask);
    EXPECT_EQ(default_category, 1u);
    EXPECT_EQ(default_mask, 0xffffffffu);
    // An empty scene is allowed: obstacles alone, bodies to be added later (e.g. in the editor).
    EXPECT_TRUE(
        decode_scene_json(R"({"format": "meko-scene", "version": 1, "bodies": []})", "e").bodies.empty());
}

TEST(SceneFile, RoundTripsEveryField)
{
    Scene s;
    s.world.gravity = {0.25, -3.5};
    s.obstacles = {{{0.0, 0.0}, {1.0, 0.1}}, {{-1.0, 2.0}, {0.0, 3.0}, {1.0 / 3.0, 4.0}}};
    s.world.integrator = Integrator::rk4;
    s.world.stepping = TimeStepping::variable;
    s.world.dt = 1.0 / 60.0;
    s.world.substeps = 8;
    s.world.workers = 3;
    s.world.sleeping = false;
    s.world.contact = {1.0, 0.0, false, true};
    for (int k = 0; k < 3; ++k) {
        SceneBody b;
        b.asset = "bodies/b" + std::to_string(k) + ".meko";
        b.def.position = {0.1 * k, -0.7 * k};
        b.def.velocity = {3.0, -k / 7.0};
        b.def.rotation = -1.25 * k;
        b.def.scale = 1.0 + k;
        b.def.shape_keeping = static_cast<ShapeKeeping>(k);
        if (k > 0) b.def.stretch_limit = k == 2;
        b.def.stiffness_scale = 0.5 + k;
        b.def.damping_scale = 0.0;
        b.def.category = k == 0 ? 0u : 1u << (15 * k + 1); // 0 (touches nothing), bit 16, bit 31
        b.def.mask = k == 1 ? 0xffffffffu : 0x8000000fu * static_cast<std::uint32_t>(k);
        if (k > 0) b.def.pressure = 100.0 * k;
        if (k != 1) b.def.shape_stiffness = 0.25 * k;
        if (k == 2) b.def.shape_linear = 0.75;
        if (k > 0) b.def.tear_strain = 0.125 * k;
        if (k == 1) b.def.plasticity = {0.05, 3.0, 0.25};
        if (k == 2) b.pins = {{7, std::nullopt}, {2, Vec2{-1.5, 1.0 / 3.0}}};
        if (k != 1) b.torque = k == 0 ? 2.5 : -0.75;
        if (k > 0) b.def.user_data = k == 1 ? 7u : 0x7fffffffffffffffu;
        b.def.contact_events = k != 1;
        b.def.sensor = k == 2;
        s.bodies.push_back(b);
    }
    AttachmentDef spring;
    spring.a = particle_point({}, 3);
    spring.b = triangle_point({}, 5, {0.2, 0.3, 0.5});
    spring.rest_length = 0.0;
    spring.stiffness = 800.0;
    spring.damping = 4.0;
    spring.max_force = 250.0;
    AttachmentDef rope;
    rope.a = world_point({-2.0, 7.25});
    rope.b = particle_point({}, 0);
    rope.kind = AttachmentKind::rope;
    rope.frequency = 3.0;
    rope.damping_ratio = 0.5;
    s.attachments = {{spring, {0u, 2u}}, {rope, {std::nullopt, 1u}}};
    s.sensors = {{{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 0.0}}, 2u, 5u, 99u},
                 {{{-3.0, 1.0}, {3.0, 1.25}}, 1u, 0u, 0u}};
    SceneKinematicObstacle platform{{{-1.0, 0.0}, {1.0, 0.0}}, {0.5, 1.0}, 0.25, {}, 3u};
    platform.motion = {SceneMotion::Kind::linear, {4.0, 1.0}, 6.0, 0.0};
    SceneKinematicObstacle paddle{{{-1.0, 0.0}, {1.0, 0.0}}, {3.0, 2.0}, 0.0, {}, 0u};
    paddle.motion.kind = SceneMotion::Kind::rotate;
    paddle.motion.rate = -1.5;
    SceneKinematicObstacle still{{{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}}, {}, 0.0, {}, 0u};
    s.kinematic_obstacles = {platform, paddle, still};
    expect_same_scene(decode_scene_json(encode_scene_json(s), "rt"), s);
}

TEST(SceneMotion, PlacesObstaclesAlongTheirPaths)
{
    SceneKinematicObstacle platform{{{-1.0, 0.0}, {1.0, 0.0}}, {0.0, 1.0}, 0.0, {}, 0u};
    platform.motion = {SceneMotion::Kind::linear, {4.0, 1.0}, 8.0, 0.0};
    EXPECT_NEAR(scene_placement(platform, 0.0).position.x, 0.0, 1e-12);
    EXPECT_NEAR(scene_placement(platform, 2.0).position.x, 2.0, 1e-12);
    EXPECT_NEAR(scene_placement(platform, 4.0).position.x, 4.0, 1e-12);
    EXPECT_NEAR(scene_placement(platform, 6.0).position.x, 2.0, 1e-12);
    EXPECT_NEAR(scene_placement(platform, 8.0).position.x, 0.0, 1e-12);
    SceneKinematicObstacle paddle{{{-1.0, 0.0}, {1.0, 0.0}}, {3.0, 2.0}, 0.5, {}, 0u};
    paddle.motion.kind = SceneMotion::Kind::rotate;
    paddle.motion.rate = 2.0;
    EXPECT_EQ(scene_placement(paddle, 1.5).angle, 3.5);
    EXPECT_EQ(scene_placement(paddle, 1.5).position, (Vec2{3.0, 2.0}));
}

TEST(SceneMotion, KeepsTheWorldsObstaclesOnTheirPathsStepByStep)
{
    Scene scene;
    scene.world.gravity = {0.0, 0.0};
    scene.obstacles = {{{-5.0, 0.0}, {5.0, 0.0}}};
    scene.sensors = {{{{0.0, 0.0}, {1.0, 1.0}}, 1u, 1u, 0u}};
    SceneKinematicObstacle platform{{{-1.0, 0.0}, {1.0, 0.0}}, {0.0, 1.0}, 0.0, {}, 0u};
    platform.motion = {SceneMotion::Kind::linear, {4.0, 1.0}, 2.0, 0.0};
    SceneKinematicObstacle paddle{{{-1.0, 0.0}, {1.0, 0.0}}, {3.0, 2.0}, 0.0, {}, 0u};
    paddle.motion.kind = SceneMotion::Kind::rotate;
    paddle.motion.rate = 1.0;
    scene.kinematic_obstacles = {platform, paddle};
    World world = load_world(scene);
    ASSERT_EQ(world.obstacle_count(), 4u);
    for (int step = 0; step < 300; ++step) {
        apply_scene_motions(world, scene);
        world.step();
        for (std::size_t k = 0; k < 2; ++k) {
            const ObstaclePlacement want = scene_placement(scene.kinematic_obstacles[k], world.time());
            const ObstaclePlacement got = world.obstacle_placement(world.obstacle_id(2 + k));
            EXPECT_NEAR(got.position.x, want.position.x, 1e-9) << step;
            EXPECT_NEAR(got.position.y, want.position.y, 1e-9) << step;
            EXPECT_NEAR(got.angle, want.angle, 1e-9) << step;
        }
    }
}

TEST(SceneFile, LoadsTheDocumentedJointsExample)
{
    const Scene s = read_scene(data_path("scenes/joints.scene.json"));
    ASSERT_EQ(s.bodies.size(), 2u);
    EXPECT_EQ(s.bodies[0].def.tear_strain, 0.5);
    ASSERT_EQ(s.bodies[0].pins.size(), 2u);
    EXPECT_EQ(s.bodies[0].pins[0].particle, 3u);
    EXPECT_EQ(s.bodies[0].pins[0].target, std::nullopt);
    EXPECT_EQ(s.bodies[0].pins[1].target, (Vec2{0.5, 3.5}));
    EXPECT_EQ(s.bodies[1].def.plasticity.yield_strain, 0.05);
    EXPECT_EQ(s.bodies[1].def.plasticity.creep, 2.0);
    EXPECT_EQ(s.bodies[1].def.plasticity.limit, 0.3);
    EXPECT_EQ(s.bodies[1].torque, -1.5);
    EXPECT_EQ(s.bodies[1].def.tear_strain, 0.0);
    ASSERT_EQ(s.attachments.size(), 2u);
    const SceneAttachment& spring = s.attachments[0];
    EXPECT_EQ(spring.bodies[0], 0u);
    EXPECT_EQ(spring.bodies[1], 1u);
    EXPECT_EQ(spring.def.a.particle, 0u);
    EXPECT_EQ(spring.def.a.triangle, no_triangle);
    EXPECT_EQ(spring.def.b.triangle, 1u);
    EXPECT_EQ(spring.def.b.weights, (std::array<double, 3>{0.25, 0.25, 0.5}));
    EXPECT_EQ(spring.def.kind, AttachmentKind::spring);
    EXPECT_EQ(spring.def.rest_length, 0.5);
    EXPECT_EQ(spring.def.stiffness, 400.0);
    EXPECT_EQ(spring.def.damping, 2.0);
    EXPECT_EQ(spring.def.max_force, 150.0);
    const SceneAttachment& rope = s.attachments[1];
    EXPECT_EQ(rope.bodies[0], 1u);
    EXPECT_EQ(rope.bodies[1], std::nullopt);
    EXPECT_EQ(rope.def.b.point, (Vec2{3.0, 1.0}));
    EXPECT_EQ(rope.def.kind, AttachmentKind::rope);
    EXPECT_EQ(rope.def.rest_length, std::nullopt); // the ends' distance when added
    EXPECT_EQ(rope.def.frequency, 4.0);
    EXPECT_EQ(rope.def.damping_ratio, 0.7);
    EXPECT_EQ(rope.def.stiffness, 0.0);
    EXPECT_EQ(rope.def.max_force, std::numeric_limits<double>::infinity()); // unbreakable
    EXPECT_EQ(encode_scene_json(s), read_text(data_path("scenes/joints.scene.json")));
}

TEST(SceneFile, ScenesWithoutJointsEncodeNoJointKeys)
{
    // Defaults are left out, so a scene written before attachments existed reads and writes as before.
    const std::string text = encode_scene_json(read_scene(data_path("scenes/minimal.scene.json")));
    for (const char* key : {"attachments", "pins", "tear_strain", "plasticity", "torque"})
        EXPECT_EQ(text.find(key), std::string::npos) << key;
}

TEST(SceneFile, ContactSwitchesAndFilterBitsAreRead)
{
    const Scene s = decode_scene_json(
        R"({"format": "meko-scene", "version": 1, "contact": {"bodies": false, "self": true}, "bodies": [)"
        R"({"asset": "a.meko", "category": 0, "mask": 0}, {"asset": "b.meko", "category": 4294967295, "mask": 6}]})",
        "f");
    EXPECT_FALSE(s.world.contact.bodies);
    EXPECT_TRUE(s.world.contact.self);
    EXPECT_EQ(s.world.contact.friction, 0.5); // the other contact keys keep their defaults
    ASSERT_EQ(s.bodies.size(), 2u);
    EXPECT_EQ(s.bodies[0].def.category, 0u);
    EXPECT_EQ(s.bodies[0].def.mask, 0u);
    EXPECT_EQ(s.bodies[1].def.category, 0xffffffffu);
    EXPECT_EQ(s.bodies[1].def.mask, 6u);
    // Encoding writes both switches and both filters of every body, so the file says what it does.
    const std::string text = encode_scene_json(s);
    EXPECT_NE(text.find(R"("bodies": false)"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("self": true)"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("category": 4294967295, "mask": 6)"), std::string::npos) << text;
    expect_same_scene(decode_scene_json(text, "rt"), s);
}

TEST(SceneFile, NamesRoundTrip)
{
    for (auto v : {ShapeKeeping::none, ShapeKeeping::perimeter, ShapeKeeping::area})
        EXPECT_EQ(parse_shape_keeping(to_string(v)), v);
    for (auto v : all_integrators()) EXPECT_EQ(parse_integrator(to_string(v)), v);
    for (auto v : {TimeStepping::fixed, TimeStepping::variable})
        EXPECT_EQ(parse_time_stepping(to_string(v)), v);
    EXPECT_STREQ(to_string(Integrator::paper_euler), "paper-euler");
    EXPECT_EQ(parse_integrator("RK4"), std::nullopt);
    EXPECT_EQ(parse_shape_keeping(""), std::nullopt);
}

// {"format": "meko-scene", "version": 1, <members>, "bodies": [<body>]}
std::string scene_text(const std::string& members, const std::string& body = R"({"asset": "a.meko"})")
{
    return R"({"format": "meko-scene", "version": 1, )" + members + (members.empty() ? "" : ", ") +
           R"("bodies": [)" + body + "]}";
}

TEST(SceneFile, RejectsEachMalformedFieldWithItsOwnMessage)
{
    const std::vector<std::pair<std::string, std::string>> cases = {
        {R"({"format": "meko-scene", "version": 1})", "bodies: missing"},
        {R"({"format": "meko-scene", "version": 1, "bodies": {}})",
         "bodies: expected an array, got an object"},
        {R"({"version": 1, "bodies": []})", "format: missing"},
        {R"({"format": "meko-hull", "version": 1, "bodies": []})",
         "format: expected \"meko-scene\", got \"meko-hull\""},
        {R"({"format": "meko-scene", "version": 2, "bodies": []})",
         "version: unsupported version 2 (this runtime reads 1)"},
        {R"({"format": "meko-scene", "version": "1", "bodies": []})",
         "version: expected an integer, got a string"},
        {R"([])", "expected an object, got an array"},
        {R"({"format": "meko-scene", "version": 1, "bodies": [], "dt": 0.1, "dt": 0.2})",
         "dt: key appears twice in the same object"},
        {scene_text(R"("gravty": [0, -9.81])"), "gravty: unknown key (misspelt?)"},
        {scene_text("", R"({"asset": "a.meko", "postion": [0, 0]})"),
         "bodies[0].postion: unknown key (misspelt?)"},
        {scene_text(R"("contact": {"bounce": 1})"), "contact.bounce: unknown key (misspelt?)"},
        {scene_text(R"("contact": [0.5])"), "contact: expected an object, got an array"},
        {scene_text(R"("gravity": [1])"), "gravity: expected [x, y]"},
        {scene_text(R"("gravity": [1, "down"])"), "gravity[1]: expected a number, got a string"},
        {scene_text(R"("obstacles": [[[0, 0], [1, 0]], [[2, 2]]])"),
         "obstacles[1]: a polyline needs at least 2 points, got 1"},
        {scene_text(R"("obstacles": [[[0, 0], [1, 0], [1, 0]]])"),
         "obstacles[0][2]: repeats the previous point (a zero-length segment)"},
        {scene_text(R"("obstacles": [[[0, 0], [1, 0, 2]]])"), "obstacles[0][1]: expected [x, y]"},
        {scene_text(R"("obstacles": [[0, 0]])"), "obstacles[0][0]: expected [x, y]"},
        {scene_text(R"("obstacles": [5])"), "obstacles[0]: expected an array, got a number"},
        {scene_text(R"("obstacles": {})"), "obstacles: expected an array, got an object"},
        {scene_text(R"("dt": 0)"), "dt: must be > 0, got 0"},
        {scene_text(R"("dt": -0.01)"), "dt: must be > 0, got -0.01"},
        {scene_text(R"("dt": "1/60")"), "dt: expected a number, got a string"},
        {scene_text(R"("substeps": 0)"), "substeps: must be in [1, 1000], got 0"},
        {scene_text(R"("substeps": 5000)"), "substeps: must be in [1, 1000], got 5000"},
        {scene_text(R"("substeps": 2.5)"), "substeps: expected an integer, got 2.5"},
        {scene_text(R"("workers": -1)"), "workers: must be in [0, 256], got -1"},
        {scene_text(R"("sleeping": 1)"), "sleeping: expected true or false, got a number"},
        {scene_text(R"("workers": 1000)"), "workers: must be in [0, 256], got 1000"},
        {scene_text(R"("integrator": "rk3")"),
         "integrator: unknown integrator \"rk3\" (expected "
         "paper-euler, euler, symplectic-euler, verlet, rk2, rk4, implicit-euler or xpbd)"},
        {scene_text(R"("integrator": 4)"), "integrator: expected a string, got a number"},
        {scene_text(R"("stepping": "adaptive")"),
         "stepping: unknown stepping \"adaptive\" (expected fixed or variable)"},
        {scene_text(R"("contact": {"restitution": 1.5})"), "contact.restitution: must be in [0, 1], got 1.5"},
        {scene_text(R"("contact": {"friction": -0.1})"), "contact.friction: must be in [0, 1], got -0.1"},
        {scene_text("", R"({"position": [0, 0]})"), "bodies[0].asset: missing"},
        {scene_text("", R"({"asset": ""})"), "bodies[0].asset: must not be empty"},
        {scene_text("", R"({"asset": 7})"), "bodies[0].asset: expected a string, got a number"},
        {scene_text("", R"("a.meko")"), "bodies[0]: expected an object, got a string"},
        {scene_text("", R"({"asset": "a.meko", "velocity": [0, null]})"),
         "bodies[0].velocity[1]: expected a number, got null"},
        {scene_text("", R"({"asset": "a.meko", "rotation": true})"),
         "bodies[0].rotation: expected a number, got a boolean"},
        {scene_text("", R"({"asset": "a.meko", "scale": 0})"), "bodies[0].scale: must be > 0, got 0"},
        {scene_text("", R"({"asset": "a.meko", "shape_keeping": "volume"})"),
         "bodies[0].shape_keeping: unknown shape keeping \"volume\" (expected none, perimeter or area)"},
        {scene_text("", R"({"asset": "a.meko", "stretch_limit": "yes"})"),
         "bodies[0].stretch_limit: expected true or false, got a string"},
        {scene_text("", R"({"asset": "a.meko", "stiffness_scale": -1})"),
         "bodies[0].stiffness_scale: must be > 0, got -1"},
        {scene_text("", R"({"asset": "a.meko", "damping_scale": -0.5})"),
         "bodies[0].damping_scale: must be >= 0, got -0.5"},
        {scene_text("", R"({"asset": "a.meko", "pressure": -2})"),
         "bodies[0].pressure: must be >= 0, got -2"},
        {scene_text("", R"({"asset": "a.meko", "shape_stiffness": 2})"),
         "bodies[0].shape_stiffness: must be in [0, 1], got 2"},
        {scene_text("", R"({"asset": "a.meko", "shape_linear": -0.1})"),
         "bodies[0].shape_linear: must be in [0, 1], got -0.1"},
        {scene_text(R"("contact": {"bodies": 1})"), "contact.bodies: expected true or false, got a number"},
        {scene_text(R"("contact": {"self": "no"})"), "contact.self: expected true or false, got a string"},
        {scene_text("", R"({"asset": "a.meko", "category": -1})"),
         "bodies[0].category: must be in [0, 4294967295], got -1"},
        {scene_text("", R"({"asset": "a.meko", "category": 4294967296})"),
         "bodies[0].category: must be in [0, 4294967295], got 4294967296"},
        {scene_text("", R"({"asset": "a.meko", "category": 1.5})"),
         "bodies[0].category: expected an integer, got 1.5"},
        {scene_text("", R"({"asset": "a.meko", "mask": 2.0})"),
         "bodies[0].mask: expected an integer, got 2.0"},
        {scene_text("", R"({"asset": "a.meko", "mask": -4})"),
         "bodies[0].mask: must be in [0, 4294967295], got -4"},
        {scene_text("", R"({"asset": "a.meko", "mask": 18446744073709551615})"),
         "bodies[0].mask: must be in [0, 4294967295], got 18446744073709551615"},
        {scene_text("", R"({"asset": "a.meko", "mask": "0xff"})"),
         "bodies[0].mask: expected an integer, got a string"},
        {scene_text(R"("gravity": [0, 1e400])"), "invalid JSON: number overflow parsing '1e400'"},
        {scene_text("", R"({"asset": "a.meko", "tear_strain": -0.1})"),
         "bodies[0].tear_strain: must be >= 0, got -0.1"},
        {scene_text("", R"({"asset": "a.meko", "plasticity": 0.1})"),
         "bodies[0].plasticity: expected an object, got a number"},
        {scene_text("", R"({"asset": "a.meko", "plasticity": {"yield": 0.1}})"),
         "bodies[0].plasticity.yield: unknown key (misspelt?)"},
        {scene_text("", R"({"asset": "a.meko", "plasticity": {"creep": 1, "limit": 0.2}})"),
         "bodies[0].plasticity.yield_strain: missing"},
        {scene_text("",
                    R"({"asset": "a.meko", "plasticity": {"yield_strain": 0.1, "creep": -1, "limit": 0}})"),
         "bodies[0].plasticity.creep: must be >= 0, got -1"},
        {scene_text("",
                    R"({"asset": "a.meko", "plasticity": {"yield_strain": 0.1, "creep": 1, "limit": -2}})"),
         "bodies[0].plasticity.limit: must be >= 0, got -2"},
        {scene_text("", R"({"asset": "a.meko", "pins": {"particle": 0}})"),
         "bodies[0].pins: expected an array, got an object"},
        {scene_text("", R"({"asset": "a.meko", "pins": [3]})"),
         "bodies[0].pins[0]: expected an object, got a number"},
        {scene_text("", R"({"asset": "a.meko", "pins": [{"target": [0, 0]}]})"),
         "bodies[0].pins[0].particle: missing"},
        {scene_text("", R"({"asset": "a.meko", "pins": [{"particle": -1}]})"),
         "bodies[0].pins[0].particle: must be in [0, 4294967295], got -1"},
        {scene_text("", R"({"asset": "a.meko", "pins": [{"particle": 0}, {"particle": 0}]})"),
         "bodies[0].pins[1].particle: particle 0 is pinned twice"},
        {scene_text("", R"({"asset": "a.meko", "pins": [{"particle": 0, "target": [1]}]})"),
         "bodies[0].pins[0].target: expected [x, y]"},
        {scene_text("", R"({"asset": "a.meko", "pins": [{"particle": 0, "speed": 1}]})"),
         "bodies[0].pins[0].speed: unknown key (misspelt?)"},
        {scene_text("", R"({"asset": "a.meko", "torque": "left"})"),
         "bodies[0].torque: expected a number, got a string"},
        {scene_text("", R"({"asset": "a.meko", "user_data": -1})"),
         "bodies[0].user_data: must be in [0, 9223372036854775807], got -1"},
        {scene_text("", R"({"asset": "a.meko", "contact_events": 1})"),
         "bodies[0].contact_events: expected true or false, got a number"},
        {scene_text("", R"({"asset": "a.meko", "sensor": "yes"})"),
         "bodies[0].sensor: expected true or false, got a string"},
        {scene_text(R"("sensors": [[[0, 0], [1, 0]]])"), "sensors[0]: expected an object, got an array"},
        {scene_text(R"("kinematic_obstacles": [{"position": [0, 0]}])"),
         "kinematic_obstacles[0].points: missing"},
        {scene_text(R"("kinematic_obstacles": [{"points": [[0, 0], [1, 0]], "motion": {"kind": "hop"}}])"),
         "kinematic_obstacles[0].motion.kind: unknown motion \"hop\" (expected linear or rotate)"},
        {scene_text(
             R"("kinematic_obstacles": [{"points": [[0, 0], [1, 0]], "motion": {"kind": "linear", "to": [1, 0], "period": 0}}])"),
         "kinematic_obstacles[0].motion.period: must be > 0, got 0"},
        {scene_text(R"("kinematic_obstacles": [{"points": [[0, 0], [1, 0]], "motion": {"kind": "rotate"}}])"),
         "kinematic_obstacles[0].motion.rate: missing"},
        {scene_text(
             R"("kinematic_obstacles": [{"points": [[0, 0], [1, 0]], "motion": {"kind": "rotate", "rate": 1, "to": [0, 0]}}])"),
         "kinematic_obstacles[0].motion.to: unknown key (misspelt?)"},
        {scene_text(R"("sensors": [{"mask": 1}])"), "sensors[0].points: missing"},
        {scene_text(R"("sensors": [{"points": [[0, 0]]}])"),
         "sensors[0].points: a polyline needs at least 2 points, got 1"},
        {scene_text(R"("sensors": [{"points": [[0, 0], [1, 1]], "solid": true}])"),
         "sensors[0].solid: unknown key (misspelt?)"},
        {scene_text(R"("attachments": {})"), "attachments: expected an array, got an object"},
        {scene_text(R"("attachments": [[]])"), "attachments[0]: expected an object, got an array"},
        {scene_text(R"("attachments": [{"b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a: missing"},
        {scene_text(R"("attachments": [{"a": {"body": 0, "particle": 0}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].b: missing"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "stiffness": 1}])"),
         "attachments[0].kind: missing"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "chain", "stiffness": 1}])"),
         "attachments[0].kind: unknown kind \"chain\" (expected spring or rope)"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffnes": 1}])"),
         "attachments[0].stiffnes: unknown key (misspelt?)"},
        {scene_text(
             R"("attachments": [{"a": {"point": [1, 0]}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0]: both ends are world points (at least one end must be on a body)"},
        {scene_text(R"("attachments": [{"a": 0, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a: expected an object, got a number"},
        {scene_text(
             R"("attachments": [{"a": {"particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         R"(attachments[0].a: expected {"body", "particle"}, {"body", "triangle", "weights"} or {"point"})"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "point": [0, 0]}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         R"(attachments[0].a: has both "point" and "body" (a world point or a body's point, not both))"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0], "weights": [1, 0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].b.weights: unknown key (misspelt?)"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].b.point: expected [x, y]"},
        {scene_text(
             R"("attachments": [{"a": {"body": 1, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a.body: 1 is out of range (the scene has 1 body)"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0.5, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a.body: expected an integer, got 0.5"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a.particle: missing"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": "first"}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a.particle: expected an integer, got a string"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0, "triangle": 1, "weights": [1, 0, 0]}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         R"(attachments[0].a: has both "particle" and "triangle" (one particle, or a point in one triangle))"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "triangle": 1}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a.weights: missing"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "triangle": 1, "weights": [0.5, 0.5]}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a.weights: expected [a, b, c]"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "triangle": 1, "weights": [1.5, -0.5, 0]}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a.weights[0]: must be in [0, 1], got 1.5"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "triangle": 1, "weights": [0.5, 0.25, 0.125]}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a.weights: must sum to 1, got 0.875"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "triangle": -1, "weights": [1, 0, 0]}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1}])"),
         "attachments[0].a.triangle: must be in [0, 4294967295], got -1"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope"}])"),
         R"(attachments[0]: needs "stiffness" (N/m) or "frequency" (Hz))"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": -5}])"),
         "attachments[0].stiffness: must be >= 0, got -5"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 5, "damping": -1}])"),
         "attachments[0].damping: must be >= 0, got -1"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "frequency": 0}])"),
         "attachments[0].frequency: must be > 0, got 0"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "frequency": 2, "damping_ratio": -1}])"),
         "attachments[0].damping_ratio: must be >= 0, got -1"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "frequency": 2, "stiffness": 100}])"),
         "attachments[0].stiffness: not used with a frequency (give stiffness and damping, or frequency and "
         "damping_ratio)"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 100, "damping_ratio": 0.5}])"),
         "attachments[0].damping_ratio: used only with a frequency"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1, "rest_length": -1}])"),
         "attachments[0].rest_length: must be >= 0, got -1"},
        {scene_text(
             R"("attachments": [{"a": {"body": 0, "particle": 0}, "b": {"point": [0, 0]}, "kind": "rope", "stiffness": 1, "max_force": 0}])"),
         "attachments[0].max_force: must be > 0, got 0"},
    };
    std::map<std::string, std::string> seen;
    for (const auto& [text, message] : cases) {
        const std::string& input = text; // a named variable: Clang 14 cannot capture a binding
        const Error e = expect_error([&] { decode_scene_json(input, "s.scene.json"); });
        EXPECT_EQ(std::string(e.what()), "s.scene.json: " + message) << text;
        const auto [it, fresh] = seen.emplace(e.what(), text);
        EXPECT_TRUE(fresh) << text << " has the same message as " << it->second;
    }
}

TEST(SceneFile, EncodingRefusesAnInvalidScene)
{
    Scene s;
    s.world.dt = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(expect_error([&] { encode_scene_json(s); }).field(), "dt");
    s.world.dt = 0.01;
    s.obstacles = {{{1.0, 1.0}}};
    EXPECT_EQ(expect_error([&] { encode_scene_json(s); }).field(), "obstacles[0]");
    s.obstacles.clear();
    s.bodies.resize(1);
    s.bodies[0].asset = "bad\xFF.meko"; // not UTF-8, so not representable in JSON text
    EXPECT_EQ(expect_error([&] { encode_scene_json(s); }).problem().rfind("cannot encode: invalid UTF-8", 0),
              0u);
}

TEST(SceneFile, DeepOrHugeTextIsRefusedBeforeParsing)
{
    // Nesting deeper than any scene needs (4 levels) is refused at the byte where it happens; a
    // million levels would otherwise recurse the parser a million frames deep.
    const std::string deep = std::string(1 << 20, '[') + std::string(1 << 20, ']');
    EXPECT_EQ(std::string(expect_error([&] { decode_scene_json(deep, "deep.scene.json"); }).what()),
              "deep.scene.json: JSON nested deeper than 32 levels at byte 32");
    // The documented example nests 4 levels deep and loads: the limit is not in its way.
    EXPECT_NO_THROW(read_scene(data_path("scenes/example.scene.json")));
    const std::string huge(std::size_t{257} << 20, ' ');
    EXPECT_EQ(std::string(expect_error([&] { decode_scene_json(huge, "huge.scene.json"); }).what()),
              "huge.scene.json: 269484032 bytes of JSON, more than the 256 MiB a .scene.json may have");
}

TEST(SceneFile, ResolvesAssetPathsAgainstTheSceneFolder)
{
    Scene s;
    SceneBody b;
    b.asset = "../assets/a.meko";
    EXPECT_EQ(resolve_asset_path(s, b), std::filesystem::path("../assets/a.meko"));
    s.directory = "/games/level1/scenes";
    EXPECT_EQ(resolve_asset_path(s, b), std::filesystem::path("/games/level1/assets/a.meko"));
    b.asset = "/shared/b.meko";
    EXPECT_EQ(resolve_asset_path(s, b), std::filesystem::path("/shared/b.meko"));
}

TEST(SceneFile, AMissingFileIsNamed)
{
    const std::filesystem::path path = data_path("scenes/no-such.scene.json");
    EXPECT_EQ(std::string(expect_error([&] { read_scene(path); }).what()),
              path.string() + ": cannot open: No such file or directory");
}

} // namespace
} // namespace meko::format_test
