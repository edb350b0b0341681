// The text .meko.json form: round trips, the documented fields, and every malformed case.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <random>

#include "asset_test_support.hpp"

namespace meko::format_test {
namespace {

using nlohmann::ordered_json;

TEST(AssetJson, RoundTripsTheSquareAndAGrid)
{
    for (const Asset& a : {square_asset(), grid_asset(7)}) {
        const std::string text = encode_asset_json(a);
        const Asset back = decode_asset_json(text, "a.meko.json");
        expect_same_asset(back, a);
        // json -> struct -> json gives the same text, and json -> struct -> binary -> struct the same asset.
        EXPECT_EQ(encode_asset_json(back), text);
        expect_same_asset(decode_asset_binary(encode_asset_binary(back), "a.meko"), a);
    }
}

TEST(AssetJson, IsReadableByAnyJsonParserWithTheDocumentedFields)
{
    const ordered_json doc = ordered_json::parse(encode_asset_json(square_asset()));
    EXPECT_EQ(doc["format"], "meko-asset");
    EXPECT_EQ(doc["version"], 1);
    EXPECT_EQ(doc["parameters"]["max_edge"], 1.0); // embedded as an object, not as a string
    EXPECT_EQ(doc["source_hash"], "4820a2d6acc85aa2");
    EXPECT_EQ(doc["features"], ordered_json::array({"stretch_limit"}));
    EXPECT_EQ(doc["particles"][2]["position"], ordered_json::array({0.5, 0.5}));
    EXPECT_EQ(doc["springs"][4]["kind"], "internal");
    EXPECT_EQ(doc["triangles"][1], ordered_json::array({0, 2, 3}));
}

// The square's JSON with one edit applied.
std::string edited(const std::function<void(ordered_json&)>& edit)
{
    ordered_json doc = ordered_json::parse(encode_asset_json(square_asset()));
    edit(doc);
    return doc.dump();
}

std::string error_of(const std::string& text)
{
    return expect_error([&] { decode_asset_json(text, "a.meko.json"); }).what();
}

TEST(AssetJson, RejectsBrokenJson)
{
    const std::string broken = error_of("{\n  \"format\": \"meko-asset\",\n  oops\n}");
    EXPECT_EQ(broken.rfind("a.meko.json: invalid JSON: parse error at line 3, column ", 0), 0u) << broken;
    EXPECT_EQ(error_of(R"({"format": "meko-asset", "format": "x"})"),
              "a.meko.json: format: key appears twice in the same object");
    EXPECT_EQ(error_of("[1, 2]"), "a.meko.json: expected an object, got an array");
    // JSON has no NaN; an overflowing number is the nearest a text file gets to one.
    std::string overflow = edited([](auto& d) { d["particles"][0]["mass"] = 12345.0; });
    overflow.replace(overflow.find("12345.0"), 7, "1e999");
    EXPECT_EQ(error_of(overflow), "a.meko.json: invalid JSON: number overflow parsing '1e999'");
}

TEST(AssetJson, RejectsWrongFormatAndVersion)
{
    EXPECT_EQ(error_of(edited([](auto& d) { d["format"] = "meko-scene"; })),
              "a.meko.json: format: expected \"meko-asset\", got \"meko-scene\"");
    EXPECT_EQ(error_of(edited([](auto& d) { d["version"] = 2; })),
              "a.meko.json: version: unsupported major version 2 (this runtime reads 1)");
    EXPECT_EQ(error_of(edited([](auto& d) { d.erase("version"); })), "a.meko.json: version: missing");
}

TEST(AssetJson, RejectsUnknownKeysUnlessFromANewerMinorVersion)
{
    EXPECT_EQ(error_of(edited([](auto& d) { d["particels"] = ordered_json::array(); })),
              "a.meko.json: particels: unknown key (misspelt?)");
    EXPECT_EQ(error_of(edited([](auto& d) { d["springs"][3]["stifness"] = 1.0; })),
              "a.meko.json: springs[3].stifness: unknown key (misspelt?)");
    EXPECT_EQ(error_of(edited([](auto& d) { d["metrics"]["min_angle"] = 1.0; })),
              "a.meko.json: metrics.min_angle: unknown key (misspelt?)");
    const std::string future = edited([](auto& d) {
        d["minor_version"] = 4;
        d["colour"] = "blue";
        d["springs"][0]["plasticity"] = 0.5;
        d["metrics"]["energy"] = 1.0;
    });
    expect_same_asset(decode_asset_json(future, "future.meko.json"), square_asset());
}

TEST(AssetJson, RejectsWrongTypesNamingTheField)
{
    EXPECT_EQ(error_of(edited([](auto& d) { d["springs"][1]["i"] = 1.5; })),
              "a.meko.json: springs[1].i: expected an integer, got 1.5");
    EXPECT_EQ(error_of(edited([](auto& d) { d["springs"][1]["i"] = -1; })),
              "a.meko.json: springs[1].i: must be in [0, 4294967295], got -1");
    EXPECT_EQ(error_of(edited([](auto& d) { d["springs"][1]["i"] = "0"; })),
              "a.meko.json: springs[1].i: expected an integer, got a string");
    EXPECT_EQ(error_of(edited([](auto& d) { d["particles"][0]["position"] = {1.0}; })),
              "a.meko.json: particles[0].position: expected [x, y]");
    EXPECT_EQ(error_of(edited([](auto& d) { d["particles"][3]["mass"] = nullptr; })),
              "a.meko.json: particles[3].mass: expected a number, got null");
    EXPECT_EQ(error_of(edited([](auto& d) { d["particles"][3].erase("mass"); })),
              "a.meko.json: particles[3].mass: missing");
    EXPECT_EQ(error_of(edited([](auto& d) { d["parameters"] = "max_edge=1"; })),
              "a.meko.json: parameters: expected an object, got a string");
    EXPECT_EQ(
        error_of(edited([](auto& d) { d["source_hash"] = "0x4820a2d6acc85aa2"; })),
        "a.meko.json: source_hash: expected 16 lowercase hexadecimal digits, got \"0x4820a2d6acc85aa2\"");
    EXPECT_EQ(error_of(edited([](auto& d) {
                  d["features"] = {"stretch_limit", "wings"};
              })),
              "a.meko.json: features[1]: unknown feature \"wings\"");
    EXPECT_EQ(
        error_of(edited([](auto& d) { d["springs"][0]["kind"] = "rope"; })),
        "a.meko.json: springs[0].kind: unknown spring kind \"rope\" (expected hull, internal or external)");
    EXPECT_EQ(error_of(edited([](auto& d) {
                  d["triangles"][0] = {0, 1};
              })),
              "a.meko.json: triangles[0]: expected [a, b, c]");
    EXPECT_EQ(error_of(edited([](auto& d) { d["hull"] = 4; })),
              "a.meko.json: hull: expected an array, got a number");
}

TEST(AssetJson, RejectsBadValuesAsTheBinaryFormDoes)
{
    EXPECT_EQ(error_of(edited([](auto& d) { d["springs"][2]["j"] = 12; })),
              "a.meko.json: springs[2].j: particle index 12 out of range (4 particles)");
    EXPECT_EQ(error_of(edited([](auto& d) { d["particles"][1]["mass"] = -1.0; })),
              "a.meko.json: particles[1].mass: must be positive, got -1");
    EXPECT_EQ(error_of(edited([](auto& d) { d["springs"][0]["rest_length"] = 0.0; })),
              "a.meko.json: springs[0].rest_length: must be positive, got 0");
    EXPECT_EQ(error_of(edited([](auto& d) {
                  d["hull"] = {0, 1};
              })),
              "a.meko.json: hull: a hull loop needs at least 3 particles, got 2");
}

TEST(AssetJson, OptionalFieldsTakeTheirDefaults)
{
    const std::string minimal = R"({"format": "meko-asset", "version": 1,
        "particles": [{"position": [0, 1], "mass": 1}, {"position": [-1, -0.5], "mass": 1},
                      {"position": [1, -0.5], "mass": 1}],
        "springs": [{"i": 0, "j": 1, "kind": "hull", "rest_length": 1.8, "stiffness": 50}],
        "hull": [0, 1, 2]})";
    const Asset a = decode_asset_json(minimal, "minimal.meko.json");
    EXPECT_EQ(a.name, "");
    EXPECT_EQ(a.parameters, "{}");
    EXPECT_EQ(a.features, 0u);
    EXPECT_EQ(a.source_hash, 0u);
    EXPECT_TRUE(a.triangles.empty());
    EXPECT_EQ(a.springs[0].damping, 0.0);
    EXPECT_EQ(a.springs[0].stiffness, 50.0);
    EXPECT_EQ(a.metrics.stable_dt, 0.0);
}

TEST(AssetJson, SurvivesRandomCorruption)
{
    const std::string text = encode_asset_json(square_asset());
    std::mt19937 random(1213);
    std::uniform_int_distribution<std::size_t> position(0, text.size() - 1);
    const std::string alphabet = "{}[]\",:0123456789.-eE \\nul\xFF";
    std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
    int decoded = 0, rejected = 0;
    for (int round = 0; round < 1500; ++round) {
        std::string bytes = text;
        for (int k = 0; k <= round % 3; ++k) bytes[position(random)] = alphabet[pick(random)];
        if (round % 9 == 0) bytes.resize(position(random));
        try {
            validate_asset(decode_asset_json(bytes, "fuzz"), "fuzz");
            ++decoded;
        } catch (const Error&) {
            ++rejected; // any other exception type escapes and fails the test
        }
    }
    EXPECT_GT(rejected, 0);
    EXPECT_EQ(decoded + rejected, 1500);
}

} // namespace
} // namespace meko::format_test
