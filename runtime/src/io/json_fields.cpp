#include "meko/internal/json_fields.hpp"

#include <cmath>
#include <set>
#include <vector>

#include "asset/json_syntax.hpp"
#include "meko/error.hpp"

namespace meko::detail {

namespace {

constexpr std::size_t max_json_bytes = std::size_t{256} << 20;
constexpr int max_json_depth = max_json_nesting;

} // namespace

void check_json_shape(std::string_view text, std::string_view source, std::string_view form,
                      std::string_view advice)
{
    if (text.size() > max_json_bytes)
        throw Error(std::string(source), "",
                    std::to_string(text.size()) + " bytes of JSON, more than the " +
                        std::to_string(max_json_bytes >> 20) + " MiB a " + std::string(form) + " may have" +
                        std::string(advice));
    int depth = 0;
    bool in_string = false;
    bool escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                in_string = false;
            continue;
        }
        if (c == '"') in_string = true;
        if (c == ']' || c == '}') --depth;
        if ((c == '[' || c == '{') && ++depth > max_json_depth)
            throw Error(std::string(source), "",
                        "JSON nested deeper than " + std::to_string(max_json_depth) + " levels at byte " +
                            std::to_string(i));
    }
}

namespace {

const char* type_words(const nlohmann::ordered_json& value)
{
    switch (value.type()) {
    case nlohmann::ordered_json::value_t::null: return "null";
    case nlohmann::ordered_json::value_t::object: return "an object";
    case nlohmann::ordered_json::value_t::array: return "an array";
    case nlohmann::ordered_json::value_t::string: return "a string";
    case nlohmann::ordered_json::value_t::boolean: return "a boolean";
    case nlohmann::ordered_json::value_t::number_integer:
    case nlohmann::ordered_json::value_t::number_unsigned:
    case nlohmann::ordered_json::value_t::number_float: return "a number";
    default: return "an unsupported value";
    }
}

// nlohmann's messages start with "[json.exception.parse_error.101] "; users need only the rest.
std::string without_exception_prefix(const char* what)
{
    std::string text(what);
    if (!text.empty() && text.front() == '[') {
        const std::size_t end = text.find("] ");
        if (end != std::string::npos) text.erase(0, end + 2);
    }
    return text;
}

void write_compact(std::string& out, const nlohmann::ordered_json& value)
{
    if (value.is_object()) {
        out += '{';
        bool first = true;
        for (const auto& [key, member] : value.items()) {
            if (!first) out += ", ";
            first = false;
            out += nlohmann::ordered_json(key).dump();
            out += ": ";
            write_compact(out, member);
        }
        out += '}';
    } else if (value.is_array()) {
        out += '[';
        for (std::size_t k = 0; k < value.size(); ++k) {
            if (k > 0) out += ", ";
            write_compact(out, value[k]);
        }
        out += ']';
    } else {
        out += value.dump();
    }
}

void write_laid_out(std::string& out, const nlohmann::ordered_json& value, int depth)
{
    const std::string inner(static_cast<std::size_t>(2 * (depth + 1)), ' ');
    const std::string outer(static_cast<std::size_t>(2 * depth), ' ');
    if (value.is_object() && !value.empty()) {
        out += "{\n";
        bool first = true;
        for (const auto& [key, member] : value.items()) {
            if (!first) out += ",\n";
            first = false;
            out += inner + nlohmann::ordered_json(key).dump() + ": ";
            write_laid_out(out, member, depth + 1);
        }
        out += "\n" + outer + "}";
        return;
    }
    bool holds_containers = false;
    if (value.is_array())
        for (const auto& element : value) holds_containers = holds_containers || element.is_structured();
    if (!holds_containers) {
        write_compact(out, value);
        return;
    }
    out += "[\n";
    for (std::size_t k = 0; k < value.size(); ++k) {
        if (k > 0) out += ",\n";
        out += inner;
        write_compact(out, value[k]);
    }
    out += "\n" + outer + "]";
}

// Builds the document as nlohmann's own parser does, refusing a key repeated in one object
// (nlohmann keeps the last silently; a repeated key is almost always a mistake). Events go straight
// to the DOM builder, with one set of keys per open object: linear in the text (nlohmann's
// callback parser, used before, rescans the enclosing array at every object's end: quadratic).
class RepeatedKeyGuard {
public:
    using Json = nlohmann::ordered_json;
    RepeatedKeyGuard(Json& root, std::string_view source) : mBuilder(root), mSource(source) {}

    bool null() { return mBuilder.null(); }
    bool boolean(bool v) { return mBuilder.boolean(v); }
    bool number_integer(Json::number_integer_t v) { return mBuilder.number_integer(v); }
    bool number_unsigned(Json::number_unsigned_t v) { return mBuilder.number_unsigned(v); }
    bool number_float(Json::number_float_t v, const Json::string_t& text)
    {
        return mBuilder.number_float(v, text);
    }
    bool string(Json::string_t& v) { return mBuilder.string(v); }
    bool binary(Json::binary_t& v) { return mBuilder.binary(v); }
    bool start_object(std::size_t n)
    {
        mKeys.emplace_back();
        return mBuilder.start_object(n);
    }
    bool key(Json::string_t& k)
    {
        if (!mKeys.back().insert(k).second)
            throw Error(std::string(mSource), k, "key appears twice in the same object");
        return mBuilder.key(k);
    }
    bool end_object()
    {
        mKeys.pop_back();
        return mBuilder.end_object();
    }
    bool start_array(std::size_t n) { return mBuilder.start_array(n); }
    bool end_array() { return mBuilder.end_array(); }
    bool parse_error(std::size_t position, const std::string& last, const nlohmann::detail::exception& e)
    {
        return mBuilder.parse_error(position, last, e);
    }

private:
    nlohmann::detail::json_sax_dom_parser<Json> mBuilder;
    std::string_view mSource;
    std::vector<std::set<std::string>> mKeys;
};

} // namespace

nlohmann::ordered_json parse_json(std::string_view text, std::string_view source)
{
    nlohmann::ordered_json root;
    RepeatedKeyGuard guard(root, source);
    try {
        nlohmann::ordered_json::sax_parse(text.begin(), text.end(), &guard);
    } catch (const nlohmann::ordered_json::exception& e) {
        throw Error(std::string(source), "", "invalid JSON: " + without_exception_prefix(e.what()));
    }
    return root;
}

void JsonFields::fail(const std::string& field, const std::string& problem) const
{
    throw Error(std::string(mSource), field, problem);
}

void JsonFields::expect_object(const nlohmann::ordered_json& value, const std::string& path) const
{
    if (!value.is_object()) fail(path, std::string("expected an object, got ") + type_words(value));
}

void JsonFields::expect_array(const nlohmann::ordered_json& value, const std::string& path) const
{
    if (!value.is_array()) fail(path, std::string("expected an array, got ") + type_words(value));
}

void JsonFields::reject_unknown_keys(const nlohmann::ordered_json& object,
                                     std::initializer_list<std::string_view> known,
                                     const std::string& path) const
{
    reject_unknown_keys(object, std::span<const std::string_view>(known.begin(), known.size()), path);
}

void JsonFields::reject_unknown_keys(const nlohmann::ordered_json& object,
                                     std::span<const std::string_view> known, const std::string& path) const
{
    for (const auto& [key, member] : object.items()) {
        bool is_known = false;
        for (std::string_view k : known) is_known = is_known || key == k;
        if (!is_known) fail(member_path(path, key), "unknown key (misspelt?)");
    }
}

const nlohmann::ordered_json& JsonFields::require(const nlohmann::ordered_json& object, std::string_view key,
                                                  const std::string& path) const
{
    const nlohmann::ordered_json* member = find(object, key);
    if (member == nullptr) fail(member_path(path, key), "missing");
    return *member;
}

const nlohmann::ordered_json* JsonFields::find(const nlohmann::ordered_json& object, std::string_view key)
{
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

double JsonFields::number(const nlohmann::ordered_json& value, const std::string& path) const
{
    if (!value.is_number()) fail(path, std::string("expected a number, got ") + type_words(value));
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(path, "not a finite number");
    return v;
}

std::int64_t JsonFields::integer(const nlohmann::ordered_json& value, const std::string& path,
                                 std::int64_t min, std::int64_t max) const
{
    if (value.is_number_float()) fail(path, "expected an integer, got " + value.dump());
    if (!value.is_number_integer()) fail(path, std::string("expected an integer, got ") + type_words(value));
    std::int64_t v = 0;
    bool in_range = false;
    if (value.is_number_unsigned()) {
        const std::uint64_t u = value.get<std::uint64_t>();
        in_range = u <= static_cast<std::uint64_t>(max);
        v = in_range ? static_cast<std::int64_t>(u) : 0;
        in_range = in_range && v >= min;
    } else {
        v = value.get<std::int64_t>();
        in_range = v >= min && v <= max;
    }
    if (!in_range)
        fail(path,
             "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + value.dump());
    return v;
}

std::uint32_t JsonFields::u32(const nlohmann::ordered_json& value, const std::string& path) const
{
    return static_cast<std::uint32_t>(integer(value, path, 0, 0xFFFFFFFFll));
}

std::string JsonFields::string(const nlohmann::ordered_json& value, const std::string& path) const
{
    if (!value.is_string()) fail(path, std::string("expected a string, got ") + type_words(value));
    return value.get<std::string>();
}

bool JsonFields::boolean(const nlohmann::ordered_json& value, const std::string& path) const
{
    if (!value.is_boolean()) fail(path, std::string("expected true or false, got ") + type_words(value));
    return value.get<bool>();
}

Vec2 JsonFields::vec2(const nlohmann::ordered_json& value, const std::string& path) const
{
    if (!value.is_array() || value.size() != 2) fail(path, "expected [x, y]");
    return {number(value[0], index_path(path, 0)), number(value[1], index_path(path, 1))};
}

std::string layout_json(const nlohmann::ordered_json& value)
{
    std::string out;
    try {
        write_laid_out(out, value, 0);
    } catch (const nlohmann::ordered_json::exception& e) {
        // Only text that is not UTF-8 (e.g. a file name) can fail to encode.
        throw Error("JSON output", "", "cannot encode: " + without_exception_prefix(e.what()));
    }
    out += '\n';
    return out;
}

} // namespace meko::detail
