// validate_asset: every rule, each with its own message naming the field.
#include <gtest/gtest.h>

#include <limits>
#include <map>

#include "asset_test_support.hpp"

namespace meko::format_test {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

struct Case {
    const char* what;
    std::function<void(Asset&)> damage;
    const char* message; // the exact what() of the error
};

const std::vector<Case>& cases()
{
    static const std::vector<Case> all = {
        {"masses missing", [](Asset& a) { a.masses.pop_back(); }, "src: particles: 3 masses for 4 positions"},
        {"position NaN", [](Asset& a) { a.positions[2].x = nan; },
         "src: particles[2].position[0]: not a finite number (nan)"},
        {"position infinite", [](Asset& a) { a.positions[1].y = -inf; },
         "src: particles[1].position[1]: not a finite number (-inf)"},
        {"mass NaN", [](Asset& a) { a.masses[0] = nan; },
         "src: particles[0].mass: not a finite number (nan)"},
        {"mass negative", [](Asset& a) { a.masses[3] = -0.5; },
         "src: particles[3].mass: must be positive, got -0.5"},
        {"mass zero", [](Asset& a) { a.masses[3] = 0.0; }, "src: particles[3].mass: must be positive, got 0"},
        {"not centred", [](Asset& a) { a.positions[0].x += 0.01; },
         "src: particles: centre of mass (0.0025000000000000022, 0) is not at the origin"},
        {"spring i out of range", [](Asset& a) { a.springs[4].i = 4; },
         "src: springs[4].i: particle index 4 out of range (4 particles)"},
        {"spring j out of range", [](Asset& a) { a.springs[0].j = 4000000000u; },
         "src: springs[0].j: particle index 4000000000 out of range (4 particles)"},
        {"spring to itself", [](Asset& a) { a.springs[1].j = 1; },
         "src: springs[1]: joins particle 1 to itself"},
        {"rest length zero", [](Asset& a) { a.springs[2].rest_length = 0.0; },
         "src: springs[2].rest_length: must be positive, got 0"},
        {"rest length negative", [](Asset& a) { a.springs[2].rest_length = -1.0; },
         "src: springs[2].rest_length: must be positive, got -1"},
        {"rest length infinite", [](Asset& a) { a.springs[2].rest_length = inf; },
         "src: springs[2].rest_length: not a finite number (inf)"},
        {"stiffness negative", [](Asset& a) { a.springs[3].stiffness = -2.0; },
         "src: springs[3].stiffness: must be >= 0, got -2"},
        {"damping NaN", [](Asset& a) { a.springs[3].damping = nan; },
         "src: springs[3].damping: not a finite number (nan)"},
        {"stretch stiffness negative", [](Asset& a) { a.springs[0].stretch_stiffness = -1e-9; },
         "src: springs[0].stretch_stiffness: must be >= 0, got -1.0000000000000001e-09"},
        {"stretch damping negative", [](Asset& a) { a.springs[0].stretch_damping = -3.0; },
         "src: springs[0].stretch_damping: must be >= 0, got -3"},
        {"spring kind unknown", [](Asset& a) { a.springs[4].kind = static_cast<SpringKind>(3); },
         "src: springs[4].kind: unknown spring kind 3"},
        {"hull too short",
         [](Asset& a) {
             a.hull = {0, 1};
         },
         "src: hull: a hull loop needs at least 3 particles, got 2"},
        {"hull longer than particles",
         [](Asset& a) {
             a.hull = {0, 1, 2, 3, 0};
         },
         "src: hull: 5 entries for 4 particles"},
        {"hull out of range", [](Asset& a) { a.hull[1] = 7; },
         "src: hull[1]: particle index 7 out of range (4 particles)"},
        {"hull repeats", [](Asset& a) { a.hull[3] = 1; },
         "src: hull[3]: particle 1 appears twice in the hull loop"},
        {"hull clockwise",
         [](Asset& a) {
             a.hull = {0, 3, 2, 1};
         },
         "src: hull: runs clockwise (signed area -1 m^2): list the loop counter-clockwise"},
        {"hull without area",
         [](Asset& a) {
             a.positions = {{-0.5, 0.0}, {0.0, 0.0}, {0.5, 0.0}, {0.0, 0.0}};
             a.hull = {0, 1, 2};
         },
         "src: hull: encloses no area"},
        {"pressure negative", [](Asset& a) { a.model.pressure = -1.0; },
         "src: model.pressure: must be >= 0, got -1"},
        {"pressure infinite", [](Asset& a) { a.model.pressure = inf; },
         "src: model.pressure: not a finite number (inf)"},
        {"shape stiffness above 1", [](Asset& a) { a.model.shape_stiffness = 1.5; },
         "src: model.shape_stiffness: must be in [0, 1], got 1.5"},
        {"shape linear NaN", [](Asset& a) { a.model.shape_linear = nan; },
         "src: model.shape_linear: must be in [0, 1], got nan"},
        {"triangle out of range", [](Asset& a) { a.triangles[0].b = 9; },
         "src: triangles[0][1]: particle index 9 out of range (4 particles)"},
        {"triangle repeats", [](Asset& a) { a.triangles[1].c = 0; }, "src: triangles[1]: repeats a particle"},
        {"unknown features", [](Asset& a) { a.features |= 1u << 31; },
         "src: features: unknown feature flags 0x80000000 (from a newer meko?)"},
        {"metric NaN", [](Asset& a) { a.metrics.stable_dt = nan; },
         "src: metrics.stable_dt: not a finite number (nan)"},
        {"name too long", [](Asset& a) { a.name.assign(max_asset_text_bytes + 1, 'x'); },
         "src: name: 1048577 bytes exceed the limit 1048576"},
        {"generator not UTF-8", [](Asset& a) { a.generator = "gr\xC3\x28"; },
         "src: generator: not valid UTF-8"},
        {"overlong UTF-8", [](Asset& a) { a.name = "\xC0\xAF"; }, "src: name: not valid UTF-8"},
        {"parameters not JSON", [](Asset& a) { a.parameters = "max_edge=1"; },
         "src: parameters: not JSON text: invalid value at byte 0"},
        {"parameters repeat a key", [](Asset& a) { a.parameters = R"({"max_edge": 1, "max_edge": 2})"; },
         "src: parameters: key \"max_edge\" appears twice in the same object"},
        {"parameters overflow a double", [](Asset& a) { a.parameters = R"({"max_edge": 1e400})"; },
         "src: parameters: not JSON text: number overflow parsing '1e400' at byte 13"},
        {"parameters not an object", [](Asset& a) { a.parameters = "[1]"; },
         "src: parameters: must be a JSON object"},
        // Refused at the byte where the nesting passes the limit, before the parser recurses into it.
        {"parameters nested too deep",
         [](Asset& a) {
             a.parameters = "{\"a\":" + std::string(100000, '[') + std::string(100000, ']') + "}";
         },
         "src: parameters: JSON nested deeper than 32 levels at byte 36"},
    };
    return all;
}

TEST(AssetValidation, AcceptsTheGoldenAssets)
{
    EXPECT_NO_THROW(validate_asset(square_asset(), "square"));
    EXPECT_NO_THROW(validate_asset(grid_asset(12), "grid"));
}

TEST(AssetValidation, RejectsEachMalformedCaseWithItsOwnMessage)
{
    std::map<std::string, std::string> seen; // message -> case
    for (const Case& c : cases()) {
        Asset a = square_asset();
        c.damage(a);
        const Error e = expect_error([&] { validate_asset(a, "src"); });
        EXPECT_EQ(std::string(e.what()), c.message) << c.what;
        EXPECT_EQ(e.source(), "src");
        const auto [it, fresh] = seen.emplace(e.what(), c.what);
        EXPECT_TRUE(fresh) << c.what << " has the same message as " << it->second;
    }
}

TEST(AssetValidation, NamesTheFirstProblemInFieldOrder)
{
    // Several problems deep inside a larger asset: each message is the first problem met going
    // through particles, springs, hull and triangles in order, and within a record field by field.
    // Fixing it reveals the next one.
    const Asset good = grid_asset(12);
    Asset a = good;
    a.triangles[200].c = 9999;
    a.hull[30] = a.hull[5];
    a.springs[300].damping = -1.0;
    a.springs[250].stretch_damping = nan;
    a.springs[250].j = a.springs[250].i;
    a.springs[250].kind = static_cast<SpringKind>(7);
    a.masses[100] = -1.0;
    a.positions[120].y = inf;
    const auto message = [&] { return std::string(expect_error([&] { validate_asset(a, "src"); }).what()); };
    EXPECT_EQ(message(), "src: particles[100].mass: must be positive, got -1");
    a.masses[100] = good.masses[100];
    EXPECT_EQ(message(), "src: particles[120].position[1]: not a finite number (inf)");
    a.positions[120] = good.positions[120];
    EXPECT_EQ(message(),
              "src: springs[250]: joins particle " + std::to_string(a.springs[250].i) + " to itself");
    a.springs[250].j = good.springs[250].j;
    EXPECT_EQ(message(), "src: springs[250].stretch_damping: not a finite number (nan)");
    a.springs[250].stretch_damping = good.springs[250].stretch_damping;
    EXPECT_EQ(message(), "src: springs[250].kind: unknown spring kind 7");
    a.springs[250].kind = good.springs[250].kind;
    EXPECT_EQ(message(), "src: springs[300].damping: must be >= 0, got -1");
    a.springs[300].damping = good.springs[300].damping;
    EXPECT_EQ(message(),
              "src: hull[30]: particle " + std::to_string(a.hull[5]) + " appears twice in the hull loop");
    a.hull[30] = good.hull[30];
    EXPECT_EQ(message(), "src: triangles[200][2]: particle index 9999 out of range (144 particles)");
    a.triangles[200].c = good.triangles[200].c;
    EXPECT_NO_THROW(validate_asset(a, "src"));
}

TEST(AssetValidation, EncodersRefuseInvalidAssets)
{
    Asset a = square_asset();
    a.masses[1] = -1.0;
    EXPECT_EQ(expect_error([&] { encode_asset_binary(a); }).field(), "particles[1].mass");
    EXPECT_EQ(expect_error([&] { encode_asset_json(a); }).source(), "asset \"square\"");
}

TEST(AssetValidation, AcceptsTinyRoundingInTheCentreOfMass)
{
    Asset a = grid_asset(5);
    for (Vec2& p : a.positions) p += Vec2{1e-13, -1e-13};
    EXPECT_NO_THROW(validate_asset(a, "grid"));
}

TEST(AssetValidation, NamesSpringKinds)
{
    EXPECT_STREQ(to_string(SpringKind::hull), "hull");
    EXPECT_STREQ(to_string(SpringKind::internal), "internal");
    EXPECT_STREQ(to_string(SpringKind::external), "external");
    EXPECT_STREQ(asset_extension(AssetFormat::binary), ".meko");
    EXPECT_STREQ(asset_extension(AssetFormat::json), ".meko.json");
}

} // namespace
} // namespace meko::format_test
