#pragma once

// Reading JSON documents field by field, with one-line meko::Error messages that name the source,
// the field path ("bodies[2].position") and the problem: the runtime's asset and scene readers and
// meshgen's hull reader share it, so every JSON file meko reads has the same guards (size, depth,
// repeated keys). Internal (meko::runtime_internal); implemented in runtime/src/io/json_fields.cpp,
// part of meko::runtime, never of meko::runtime_core.

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "meko/internal/field_path.hpp"
#include "meko/vec2.hpp"

namespace meko::detail {

// Refuses untrusted text before nlohmann builds a document of it (docs/formats.md, "Limits"): the
// document takes up to ~25 times the text's size, so text over 256 MiB is refused, and so is nesting
// deeper than 32 levels (an asset or a scene needs 4), at the byte where it happens, before the
// parser recurses into it. `form` names the file form in the message (".meko.json"), `advice` is
// appended to the size message.
void check_json_shape(std::string_view text, std::string_view source, std::string_view form,
                      std::string_view advice = "");

// Parses JSON text; syntax errors and duplicate keys become meko::Error naming `source`.
nlohmann::ordered_json parse_json(std::string_view text, std::string_view source);

// Field-by-field reader over one parsed document.
class JsonFields {
public:
    explicit JsonFields(std::string_view source) : mSource(source) {}

    [[noreturn]] void fail(const std::string& field, const std::string& problem) const;

    // Throws unless `value` is an object; `path` names it.
    void expect_object(const nlohmann::ordered_json& value, const std::string& path) const;
    // Throws unless `value` is an array; `path` names it.
    void expect_array(const nlohmann::ordered_json& value, const std::string& path) const;
    // Throws naming the first member of `object` that is not in `known`.
    void reject_unknown_keys(const nlohmann::ordered_json& object,
                             std::initializer_list<std::string_view> known, const std::string& path) const;
    void reject_unknown_keys(const nlohmann::ordered_json& object, std::span<const std::string_view> known,
                             const std::string& path) const;
    // The member `key` of `object`; throws when it is missing.
    const nlohmann::ordered_json& require(const nlohmann::ordered_json& object, std::string_view key,
                                          const std::string& path) const;
    // The member `key` of `object`, or nullptr when it is missing.
    static const nlohmann::ordered_json* find(const nlohmann::ordered_json& object, std::string_view key);

    // A finite number.
    double number(const nlohmann::ordered_json& value, const std::string& path) const;
    // A whole number in [min, max].
    std::int64_t integer(const nlohmann::ordered_json& value, const std::string& path, std::int64_t min,
                         std::int64_t max) const;
    // A non-negative whole number that fits in 32 bits.
    std::uint32_t u32(const nlohmann::ordered_json& value, const std::string& path) const;
    // A string.
    std::string string(const nlohmann::ordered_json& value, const std::string& path) const;
    // true or false.
    bool boolean(const nlohmann::ordered_json& value, const std::string& path) const;
    // [x, y] with two finite numbers.
    Vec2 vec2(const nlohmann::ordered_json& value, const std::string& path) const;

private:
    std::string_view mSource;
};

// Writes JSON laid out for diffs: objects one member per line, arrays whose elements are containers
// one element per line, everything deeper on a single line. Ends with a newline.
std::string layout_json(const nlohmann::ordered_json& value);

} // namespace meko::detail
