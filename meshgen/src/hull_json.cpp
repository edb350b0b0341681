// .hull.json reading and writing (format documented in docs/formats.md, "Hull source"). Read with
// the runtime's guarded JSON reader (size, depth and repeated-key guards; meko/internal/json_fields.hpp),
// field by field from the settings tables (settings_fields.hpp).

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/checksum.hpp"
#include "meko/internal/file_io.hpp"
#include "meko/internal/json_fields.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "settings_fields.hpp"

namespace meko::meshgen {
namespace {

using Json = nlohmann::ordered_json;
using detail::JsonFields;
using detail::member_path;

constexpr const char* format_tag = "meko-hull";
constexpr int format_version = 1;

std::string number_text(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", v);
    return text;
}

// The keys of a settings table, for the unknown-key check.
template <class Table>
constexpr auto key_names(const Table& table)
{
    std::array<std::string_view, std::tuple_size_v<Table>> names{};
    std::size_t k = 0;
    fields::for_each_field(table, [&](const auto& field) { names[k++] = field.name; });
    return names;
}

template <class Table, class Record>
void read_settings(const JsonFields& f, const Json& object, const std::string& path, const Table& table,
                   Record& record);

void read_value(const JsonFields& f, const Json& v, const std::string& at, const fields::Range& range,
                double& out)
{
    const double x = f.number(v, at);
    if (x < range.lo || x > range.hi)
        f.fail(at,
               "must be in [" + number_text(range.lo) + ", " + number_text(range.hi) + "], got " + v.dump());
    out = x;
}

void read_value(const JsonFields& f, const Json& v, const std::string& at, const fields::Range& range,
                int& out)
{
    out = static_cast<int>(
        f.integer(v, at, static_cast<std::int64_t>(range.lo), static_cast<std::int64_t>(range.hi)));
}

void read_value(const JsonFields& f, const Json& v, const std::string& at, const fields::Range&, bool& out)
{
    out = f.boolean(v, at);
}

void read_value(const JsonFields& f, const Json& v, const std::string& at, const fields::Range&,
                CoefficientMode& out)
{
    const auto parsed = v.is_string() ? parse_coefficient_mode(v.get<std::string>()) : std::nullopt;
    if (!parsed) f.fail(at, "must be \"raw\", \"calibrated\" or \"preset\", got " + v.dump());
    out = *parsed;
}

void read_value(const JsonFields& f, const Json& v, const std::string& at, const fields::Range&,
                MaterialPreset& out)
{
    const auto parsed = v.is_string() ? parse_material_preset(v.get<std::string>()) : std::nullopt;
    if (!parsed) f.fail(at, "must be \"jelly\", \"rubber\" or \"firm\", got " + v.dump());
    out = *parsed;
}

void read_value(const JsonFields& f, const Json& v, const std::string& at, const fields::Range&,
                GreedyFinish& out)
{
    const auto parsed = v.is_string() ? parse_greedy_finish(v.get<std::string>()) : std::nullopt;
    if (!parsed) f.fail(at, "must be \"none\", \"greedy\" or \"cdt\", got " + v.dump());
    out = *parsed;
}

void read_value(const JsonFields& f, const Json& v, const std::string& at, const fields::Range&,
                SpringCoefficients& out)
{
    read_settings(f, v, at, settings::spring_coefficients_fields, out);
}

// A settings object: every key optional (the struct's default stays), unknown keys refused.
template <class Table, class Record>
void read_settings(const JsonFields& f, const Json& object, const std::string& path, const Table& table,
                   Record& record)
{
    f.expect_object(object, path);
    const auto known = key_names(table);
    f.reject_unknown_keys(object, known, path);
    fields::for_each_field(table, [&](const auto& field) {
        if (const Json* v = JsonFields::find(object, field.name))
            read_value(f, *v, member_path(path, field.name), field.range, record.*field.member);
    });
}

template <class Table, class Record>
nlohmann::json settings_json(const Table& table, const Record& record);

template <class T>
nlohmann::json value_json(const T& v)
{
    if constexpr (std::is_same_v<T, CoefficientMode> || std::is_same_v<T, MaterialPreset> ||
                  std::is_same_v<T, GreedyFinish>)
        return to_string(v);
    else if constexpr (std::is_same_v<T, SpringCoefficients>)
        return settings_json(settings::spring_coefficients_fields, v);
    else
        return v;
}

// A settings object with every key, so that a file round-trips exactly.
template <class Table, class Record>
nlohmann::json settings_json(const Table& table, const Record& record)
{
    nlohmann::json out = nlohmann::json::object();
    fields::for_each_field(
        table, [&](const auto& field) { out[std::string(field.name)] = value_json(record.*field.member); });
    return out;
}

void check_name(const std::string& name, std::string_view source)
{
    if (name.empty()) throw Error(std::string(source), "name", "must not be empty");
    if (name.size() > 200) throw Error(std::string(source), "name", "is longer than 200 characters");
    for (char c : name) {
        // The name becomes part of output file names.
        if (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20)
            throw Error(std::string(source), "name",
                        "must not contain path separators or control characters");
    }
    if (name == "." || name == "..") throw Error(std::string(source), "name", "must not be . or ..");
}

std::vector<Vec2> read_vertices(const Json& array, std::string_view source)
{
    if (!array.is_array()) throw Error(std::string(source), "hull", "must be an array of [x, y] pairs");
    if (array.size() > max_hull_vertices)
        throw Error(std::string(source), "hull",
                    "has more than " + std::to_string(max_hull_vertices) + " vertices");
    std::vector<Vec2> vertices;
    vertices.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
        const Json& v = array[i];
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
            throw Error(std::string(source), "hull[" + std::to_string(i) + "]",
                        "must be a pair of numbers [x, y]");
        vertices.push_back({v[0].get<double>(), v[1].get<double>()});
    }
    return vertices;
}

// A picture path as an asset may carry it: relative, '/' separators, no control characters.
void check_image_path(const JsonFields& f, const std::string& image)
{
    if (image.empty()) f.fail("texture.image", "must not be empty");
    if (image.front() == '/' || (image.size() > 1 && image[1] == ':'))
        f.fail("texture.image", "\"" + image + "\" is absolute: give a path relative to the hull file");
    for (char c : image)
        if (c == '\\' || static_cast<unsigned char>(c) < 0x20)
            f.fail("texture.image", "\"" + image + "\" has a backslash or a control character (use '/')");
}

HullTexture read_texture(const JsonFields& f, const Json& v)
{
    f.expect_object(v, "texture");
    f.reject_unknown_keys(v, {"image", "size", "metres_per_pixel", "origin", "skirt"}, "texture");
    HullTexture t;
    t.image = f.string(f.require(v, "image", "texture"), "texture.image");
    check_image_path(f, t.image);
    const Json& size = f.require(v, "size", "texture");
    if (!size.is_array() || size.size() != 2) f.fail("texture.size", "expected [width, height] in pixels");
    t.width = static_cast<std::uint32_t>(f.integer(size[0], "texture.size[0]", 1, max_texture_side));
    t.height = static_cast<std::uint32_t>(f.integer(size[1], "texture.size[1]", 1, max_texture_side));
    t.metres_per_pixel = f.number(f.require(v, "metres_per_pixel", "texture"), "texture.metres_per_pixel");
    if (!(t.metres_per_pixel > 0.0))
        f.fail("texture.metres_per_pixel", "must be positive, got " + number_text(t.metres_per_pixel));
    t.origin = f.vec2(f.require(v, "origin", "texture"), "texture.origin");
    if (const Json* skirt = JsonFields::find(v, "skirt")) {
        t.skirt = f.number(*skirt, "texture.skirt");
        if (t.skirt < 0.0) f.fail("texture.skirt", "must be >= 0, got " + number_text(t.skirt));
    }
    return t;
}

nlohmann::json texture_json(const HullTexture& t)
{
    return {{"image", t.image},
            {"size", {t.width, t.height}},
            {"metres_per_pixel", t.metres_per_pixel},
            {"origin", {t.origin.x, t.origin.y}},
            {"skirt", t.skirt}};
}

} // namespace

Vec2 texture_coordinate(const HullTexture& texture, Vec2 p)
{
    const double px = (p.x - texture.origin.x) / texture.metres_per_pixel;
    const double py = (texture.origin.y - p.y) / texture.metres_per_pixel;
    return {px / texture.width, py / texture.height};
}

void validate_settings(const Material& material, const MeshOptions& options, std::string_view source)
{
    // Re-reading the encoded settings applies exactly the range checks a hull file gets.
    const Json root =
        detail::parse_json(encode_hull_json({"settings", {}, material, options, 0, {}}), source);
    const JsonFields f(source);
    Material m;
    MeshOptions o;
    read_settings(f, root.at("material"), "material", settings::material_fields, m);
    read_settings(f, root.at("meshing"), "meshing", settings::mesh_options_fields, o);
}

HullSource decode_hull_json(std::string_view text, std::string_view source)
{
    detail::check_json_shape(text, source, ".hull.json");
    const Json root = detail::parse_json(text, source);
    const JsonFields f(source);
    f.expect_object(root, "");
    f.reject_unknown_keys(root, {"format", "version", "name", "hull", "material", "meshing", "texture"}, "");
    const std::string format = f.string(f.require(root, "format", ""), "format");
    if (format != format_tag) f.fail("format", "expected \"meko-hull\", got \"" + format + "\"");
    const std::int64_t version = f.integer(f.require(root, "version", ""), "version", INT32_MIN, INT32_MAX);
    if (version != format_version)
        f.fail("version", "unsupported version " + std::to_string(version) + ", expected 1");
    HullSource hull;
    hull.name = f.string(f.require(root, "name", ""), "name");
    check_name(hull.name, source);
    hull.hull = read_vertices(f.require(root, "hull", ""), source);
    if (const Json* material = JsonFields::find(root, "material"))
        read_settings(f, *material, "material", settings::material_fields, hull.material);
    if (const Json* meshing = JsonFields::find(root, "meshing"))
        read_settings(f, *meshing, "meshing", settings::mesh_options_fields, hull.options);
    if (const Json* texture = JsonFields::find(root, "texture")) hull.texture = read_texture(f, *texture);
    normalised_hull(hull.hull, source);
    const auto* bytes = reinterpret_cast<const std::byte*>(text.data());
    hull.source_hash = fnv1a64({bytes, text.size()});
    return hull;
}

HullSource read_hull_file(const std::filesystem::path& path)
{
    const std::vector<std::byte> bytes = read_file_bytes(path);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return decode_hull_json(text, path.string());
}

std::string encode_hull_json(const HullSource& source)
{
    nlohmann::json hull = nlohmann::json::array();
    for (Vec2 p : source.hull) hull.push_back({p.x, p.y});
    nlohmann::json root = {
        {"format", format_tag},
        {"version", format_version},
        {"name", source.name},
        {"hull", hull},
        {"material", settings_json(settings::material_fields, source.material)},
        {"meshing", settings_json(settings::mesh_options_fields, source.options)},
    };
    if (source.texture.textured()) root["texture"] = texture_json(source.texture);
    return root.dump(2) + "\n";
}

} // namespace meko::meshgen
