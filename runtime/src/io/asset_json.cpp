// The text .meko.json form: the same content as the binary form, laid out one record per line.
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>

#include "asset/asset_binary_detail.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/asset_fields.hpp"
#include "meko/internal/json_fields.hpp"

namespace meko {
namespace {

using Json = nlohmann::ordered_json;
using detail::index_path;
using detail::member_path;

constexpr const char* format_name = "meko-asset";

struct FeatureName {
    std::uint32_t flag;
    const char* name;
};
constexpr FeatureName feature_names[] = {{feature::stretch_limit, "stretch_limit"}};

std::string hash_text(std::uint64_t hash)
{
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

// A record as a JSON object, one member per row of its field table, in table order.
template <class Table, class Record>
Json record_json(const Table& table, const Record& record)
{
    Json out = Json::object();
    fields::for_each_field(table,
                           [&](const auto& field) { out[std::string(field.name)] = record.*field.member; });
    return out;
}

// Written only for a textured asset (an untextured one reads as before 1.3).
Json texture_json(const AssetTexture& t)
{
    Json coords = Json::array();
    for (Vec2 uv : t.coords) coords.push_back(Json::array({uv.x, uv.y}));
    return Json{{"image", t.image},
                {"size", {t.width, t.height}},
                {"metres_per_pixel", t.metres_per_pixel},
                {"skirt", t.skirt},
                {"coords", coords}};
}

Json asset_json(const Asset& a)
{
    Json features = Json::array();
    for (const FeatureName& f : feature_names)
        if (a.features & f.flag) features.push_back(f.name);
    Json particles = Json::array();
    for (std::size_t k = 0; k < a.positions.size(); ++k)
        particles.push_back(Json{{"position", {a.positions[k].x, a.positions[k].y}}, {"mass", a.masses[k]}});
    Json springs = Json::array();
    for (const AssetSpring& s : a.springs)
        springs.push_back(Json{{"i", s.i},
                               {"j", s.j},
                               {"kind", to_string(s.kind)},
                               {"rest_length", s.rest_length},
                               {"stiffness", s.stiffness},
                               {"damping", s.damping},
                               {"stretch_stiffness", s.stretch_stiffness},
                               {"stretch_damping", s.stretch_damping}});
    Json triangles = Json::array();
    for (const AssetTriangle& t : a.triangles) triangles.push_back(Json::array({t.a, t.b, t.c}));
    Json doc{{"format", format_name},
             {"version", asset_major_version},
             {"minor_version", asset_minor_version},
             {"name", a.name},
             {"generator", a.generator},
             {"parameters", Json::parse(a.parameters)},
             {"source_hash", hash_text(a.source_hash)},
             {"features", features},
             {"metrics", record_json(fields::quality_metrics_fields, a.metrics)},
             {"model", record_json(fields::body_model_fields, a.model)},
             {"particles", particles},
             {"springs", springs},
             {"hull", a.hull},
             {"triangles", triangles}};
    if (a.texture.textured()) doc["texture"] = texture_json(a.texture);
    return doc;
}

// Reads the fields of a parsed .meko.json document into an asset.
class JsonAssetReader {
public:
    explicit JsonAssetReader(std::string_view source) : f(source) {}

    Asset read(const Json& doc)
    {
        f.expect_object(doc, "");
        check_format(doc);
        known_keys(doc,
                   {"format", "version", "minor_version", "name", "generator", "parameters", "source_hash",
                    "features", "metrics", "model", "particles", "springs", "hull", "triangles", "texture"},
                   "");
        Asset a;
        if (const Json* v = f.find(doc, "name")) a.name = f.string(*v, "name");
        if (const Json* v = f.find(doc, "generator")) a.generator = f.string(*v, "generator");
        if (const Json* v = f.find(doc, "parameters")) {
            f.expect_object(*v, "parameters");
            a.parameters = v->dump();
        }
        if (const Json* v = f.find(doc, "source_hash")) a.source_hash = read_hash(*v);
        if (const Json* v = f.find(doc, "features")) a.features = read_features(*v);
        if (const Json* v = f.find(doc, "metrics"))
            read_record(*v, fields::quality_metrics_fields, "metrics", a.metrics);
        if (const Json* v = f.find(doc, "model"))
            read_record(*v, fields::body_model_fields, "model", a.model);
        read_particles(f.require(doc, "particles", ""), a);
        read_springs(f.require(doc, "springs", ""), a);
        read_hull(f.require(doc, "hull", ""), a);
        if (const Json* v = f.find(doc, "triangles")) read_triangles(*v, a);
        if (const Json* v = f.find(doc, "texture")) read_texture(*v, a.texture);
        return a;
    }

private:
    void check_format(const Json& doc)
    {
        const std::string format = f.string(f.require(doc, "format", ""), "format");
        if (format != format_name) f.fail("format", "expected \"meko-asset\", got \"" + format + "\"");
        const auto major = f.integer(f.require(doc, "version", ""), "version", 0, 0xFFFF);
        if (major != asset_major_version)
            f.fail("version", "unsupported major version " + std::to_string(major) + " (this runtime reads " +
                                  std::to_string(asset_major_version) + ")");
        if (const Json* v = f.find(doc, "minor_version"))
            mNewerMinor = f.integer(*v, "minor_version", 0, 0xFFFF) > asset_minor_version;
    }

    // Keys from a newer minor version are skipped; for ours and older ones an unknown key is a typo.
    void known_keys(const Json& object, std::initializer_list<std::string_view> known,
                    const std::string& path)
    {
        if (!mNewerMinor) f.reject_unknown_keys(object, known, path);
    }

    std::uint64_t read_hash(const Json& v)
    {
        const std::string text = f.string(v, "source_hash");
        const bool hex = text.size() == 16 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
        if (!hex) f.fail("source_hash", "expected 16 lowercase hexadecimal digits, got \"" + text + "\"");
        return std::stoull(text, nullptr, 16);
    }

    std::uint32_t read_features(const Json& v)
    {
        f.expect_array(v, "features");
        std::uint32_t flags = 0;
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string name = f.string(v[k], index_path("features", k));
            bool known = false;
            for (const FeatureName& fn : feature_names)
                if (name == fn.name) {
                    flags |= fn.flag;
                    known = true;
                }
            if (!known) f.fail(index_path("features", k), "unknown feature \"" + name + "\"");
        }
        return flags;
    }

    // One member as its field's type: a finite number, or an integer in the type's range.
    template <class T>
    T value_of(const Json& v, const std::string& at)
    {
        if constexpr (std::is_same_v<T, double>)
            return f.number(v, at);
        else if constexpr (std::is_same_v<T, std::int32_t>)
            return static_cast<std::int32_t>(f.integer(v, at, INT32_MIN, INT32_MAX));
        else
            return f.u32(v, at);
    }

    // A record's members, each optional (default 0), read by its field table; other keys are typos
    // unless the file is of a newer minor version.
    template <class Table, class Record>
    void read_record(const Json& v, const Table& table, const char* path, Record& record)
    {
        f.expect_object(v, path);
        for (const auto& item : v.items()) {
            // Named copies, not structured bindings: Clang 14 cannot capture those in the lambda.
            const std::string& key = item.key();
            const Json& member = item.value();
            const std::string at = member_path(path, key);
            bool known = false;
            fields::for_each_field(table, [&](const auto& field) {
                using T = typename std::remove_cvref_t<decltype(field)>::value_type;
                if (key != field.name) return;
                record.*field.member = value_of<T>(member, at);
                known = true;
            });
            if (!known && !mNewerMinor) f.fail(at, "unknown key (misspelt?)");
        }
    }

    // Checks an array's size against a limit before anything is allocated for it.
    void check_count(const Json& v, const char* field, std::uint32_t limit)
    {
        f.expect_array(v, field);
        if (v.size() > limit)
            f.fail(field,
                   "count " + std::to_string(v.size()) + " exceeds the limit " + std::to_string(limit));
    }

    void read_particles(const Json& v, Asset& a)
    {
        check_count(v, "particles", max_asset_particles);
        a.positions.reserve(v.size());
        a.masses.reserve(v.size());
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string at = index_path("particles", k);
            f.expect_object(v[k], at);
            known_keys(v[k], {"position", "mass"}, at);
            a.positions.push_back(f.vec2(f.require(v[k], "position", at), member_path(at, "position")));
            a.masses.push_back(f.number(f.require(v[k], "mass", at), member_path(at, "mass")));
        }
    }

    double optional_number(const Json& object, const char* key, const std::string& at)
    {
        const Json* v = f.find(object, key);
        return v ? f.number(*v, member_path(at, key)) : 0.0;
    }

    SpringKind read_kind(const Json& v, const std::string& at)
    {
        const std::string name = f.string(v, at);
        for (int k = 0; k < spring_kind_count; ++k)
            if (name == to_string(static_cast<SpringKind>(k))) return static_cast<SpringKind>(k);
        f.fail(at, "unknown spring kind \"" + name + "\" (expected hull, internal or external)");
    }

    void read_springs(const Json& v, Asset& a)
    {
        check_count(v, "springs", max_asset_springs);
        a.springs.reserve(v.size());
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string at = index_path("springs", k);
            const Json& s = v[k];
            f.expect_object(s, at);
            known_keys(s,
                       {"i", "j", "kind", "rest_length", "stiffness", "damping", "stretch_stiffness",
                        "stretch_damping"},
                       at);
            AssetSpring spring;
            spring.i = f.u32(f.require(s, "i", at), member_path(at, "i"));
            spring.j = f.u32(f.require(s, "j", at), member_path(at, "j"));
            spring.kind = read_kind(f.require(s, "kind", at), member_path(at, "kind"));
            spring.rest_length = f.number(f.require(s, "rest_length", at), member_path(at, "rest_length"));
            spring.stiffness = f.number(f.require(s, "stiffness", at), member_path(at, "stiffness"));
            spring.damping = optional_number(s, "damping", at);
            spring.stretch_stiffness = optional_number(s, "stretch_stiffness", at);
            spring.stretch_damping = optional_number(s, "stretch_damping", at);
            a.springs.push_back(spring);
        }
    }

    void read_hull(const Json& v, Asset& a)
    {
        check_count(v, "hull", max_asset_particles);
        a.hull.reserve(v.size());
        for (std::size_t k = 0; k < v.size(); ++k) a.hull.push_back(f.u32(v[k], index_path("hull", k)));
    }

    void read_triangles(const Json& v, Asset& a)
    {
        check_count(v, "triangles", max_asset_triangles);
        a.triangles.reserve(v.size());
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string at = index_path("triangles", k);
            if (!v[k].is_array() || v[k].size() != 3) f.fail(at, "expected [a, b, c]");
            a.triangles.push_back({f.u32(v[k][0], index_path(at, 0)), f.u32(v[k][1], index_path(at, 1)),
                                   f.u32(v[k][2], index_path(at, 2))});
        }
    }

    void read_texture(const Json& v, AssetTexture& t)
    {
        f.expect_object(v, "texture");
        known_keys(v, {"image", "size", "metres_per_pixel", "skirt", "coords"}, "texture");
        t.image = f.string(f.require(v, "image", "texture"), "texture.image");
        const Json& size = f.require(v, "size", "texture");
        if (!size.is_array() || size.size() != 2)
            f.fail("texture.size", "expected [width, height] in pixels");
        t.width = f.u32(size[0], "texture.size[0]");
        t.height = f.u32(size[1], "texture.size[1]");
        t.metres_per_pixel =
            f.number(f.require(v, "metres_per_pixel", "texture"), "texture.metres_per_pixel");
        t.skirt = optional_number(v, "skirt", "texture");
        const Json& coords = f.require(v, "coords", "texture");
        check_count(coords, "texture.coords", max_asset_particles);
        t.coords.reserve(coords.size());
        for (std::size_t k = 0; k < coords.size(); ++k)
            t.coords.push_back(f.vec2(coords[k], index_path("texture.coords", k)));
    }

    detail::JsonFields f;
    bool mNewerMinor = false;
};

} // namespace

namespace detail {

std::string encode_asset_json_unchecked(const Asset& asset)
{
    return layout_json(asset_json(asset));
}

} // namespace detail

std::string encode_asset_json(const Asset& asset)
{
    validate_asset(asset, "asset \"" + asset.name + "\"");
    return detail::encode_asset_json_unchecked(asset);
}

Asset decode_asset_json(std::string_view text, std::string_view source)
{
    detail::check_json_shape(text, source, ".meko.json", " (use the binary form)");
    Asset asset = JsonAssetReader(source).read(detail::parse_json(text, source));
    validate_asset(asset, source);
    return asset;
}

} // namespace meko
