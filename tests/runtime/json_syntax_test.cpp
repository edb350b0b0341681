// The asset parameters' JSON check (runtime_core, no parser) against nlohmann::json, the parser the
// JSON forms use: both accept and refuse the same texts, apart from repeated keys and text after a
// NUL byte, which meko refuses and nlohmann lets through.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "asset/json_syntax.hpp"

namespace meko::detail {
namespace {

// Texts of every JSON value kind, valid and not, including the edges of numbers, escapes and nesting.
const std::vector<std::string>& texts()
{
    static const std::vector<std::string> all = {
        "{}",
        " {} ",
        "\t{\n}\r\n",
        "\xEF\xBB\xBF{}",
        R"({"a":1})",
        R"({"max_edge": 1.0, "resample": false})",
        R"({"a": [1, 2.5, -3e2, 0.5E+3, -0, 0e0, 1E-5]})",
        R"({"a": {"b": {"c": null}}})",
        R"({"a": "\" \\ \/ \b \f \n \r \t \u00e9 \ud83d\ude00"})",
        R"({"a": true, "b": false, "c": null})",
        R"({"": 0})",
        R"({"a": []})",
        R"({"a": [[], [{}]]})",
        R"({"a": 1e308, "b": 1e-400, "c": -1e-330})",
        "{\"a\": \"\xC3\xA9\"}",
        R"({"a": 123456789012345678901234567890})",
        // refused by both
        "",
        " ",
        "{",
        "}",
        "{]",
        R"({"a"})",
        R"({"a":})",
        R"({"a":1,})",
        R"({"a":1 "b":2})",
        R"({a:1})",
        R"({'a':1})",
        R"({"a":01})",
        R"({"a":1.})",
        R"({"a":.5})",
        R"({"a":1e})",
        R"({"a":+1})",
        R"({"a":-})",
        R"({"a":--1})",
        R"({"a":0x10})",
        R"({"a":NaN})",
        R"({"a":Infinity})",
        R"({"a":tru})",
        R"({"a":nul})",
        R"({"a":"\x"})",
        R"({"a":"\u12"})",
        R"({"a":"\u12G4"})",
        R"({"a":"\ud83d"})",
        R"({"a":"\ude00"})",
        R"({"a":"\ud83d\u0041"})",
        std::string("{\"a\":\"\x01\"}"),
        std::string("{\"a\":\"\t\"}"),
        R"({"a":"open})",
        R"({} {})",
        R"({}x)",
        R"({"a":1e400})",
        R"({"a":-1e400})",
        R"({"a":1e999999999999})",
        R"({"a":[1,]})",
        R"({"a":[,1]})",
        R"({"a":[1 2]})",
        "{/*c*/}",
        // valid JSON, not an object
        "[1]",
        "1",
        "\"text\"",
        "null",
        "true",
    };
    return all;
}

bool nlohmann_accepts_object(const std::string& text)
{
    try {
        return nlohmann::json::parse(text).is_object();
    } catch (const nlohmann::json::exception&) {
        return false;
    }
}

TEST(JsonSyntax, AcceptsAndRefusesWhatNlohmannDoes)
{
    for (const std::string& text : texts())
        EXPECT_EQ(json_object_problem(text).empty(), nlohmann_accepts_object(text))
            << "text: " << text << "\nproblem: " << json_object_problem(text);
}

TEST(JsonSyntax, NamesTheProblemAndWhereItIs)
{
    EXPECT_EQ(json_object_problem(R"({"a":1,})"), "not JSON text: expected a string key at byte 7");
    EXPECT_EQ(json_object_problem(R"({"a":"\q"})"), "not JSON text: invalid escape at byte 7");
    EXPECT_EQ(json_object_problem(R"({"a":1e400})"),
              "not JSON text: number overflow parsing '1e400' at byte 5");
    EXPECT_EQ(json_object_problem("[1]"), "must be a JSON object");
    // nlohmann stops at a NUL byte and ignores what follows; the text would not survive a round trip.
    EXPECT_EQ(json_object_problem(std::string("{}\0x", 4)),
              "not JSON text: unexpected text after the JSON value at byte 2");
    EXPECT_EQ(json_object_problem(R"({"a":1} 2)"),
              "not JSON text: unexpected text after the JSON value at byte 8");
}

TEST(JsonSyntax, RefusesARepeatedKeyEvenWhenSpeltWithAnEscape)
{
    EXPECT_EQ(json_object_problem(R"({"a": {"b": 1, "\u0062": 2}})"),
              R"(key "\u0062" appears twice in the same object)");
    EXPECT_EQ(json_object_problem(R"({"a": 1, "b": {"a": 2}})"), "");
}

TEST(JsonSyntax, RefusesDeepNestingAtTheOpeningBracket)
{
    const std::string at_limit = std::string(31, '[') + std::string(31, ']');
    EXPECT_EQ(json_object_problem("{\"a\":" + at_limit + "}"), "");
    const std::string deep = "{\"a\":" + std::string(100000, '[') + std::string(100000, ']') + "}";
    EXPECT_EQ(json_object_problem(deep), "JSON nested deeper than 32 levels at byte 36");
}

} // namespace
} // namespace meko::detail
