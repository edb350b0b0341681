// The text .meko.json form: the same content as the binary form, laid out one record per line.
#include <cstdio>
#include <string>

#include "asset/asset_binary_detail.hpp"
#include "io/json_fields.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"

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

Json metrics_json(const QualityMetrics& m)
{
    return Json{{"hull_particles", m.hull_particles},
                {"added_particles", m.added_particles},
                {"hull_springs", m.hull_springs},
                {"internal_springs", m.internal_springs},
                {"external_springs", m.external_springs},
                {"triangles", m.triangles},
                {"floppy_modes", m.floppy_modes},
                {"min_spring_angle_deg", m.min_spring_angle_deg},
                {"max_spring_angle_deg", m.max_spring_angle_deg},
                {"min_triangle_angle_deg", m.min_triangle_angle_deg},
                {"max_triangle_angle_deg", m.max_triangle_angle_deg},
                {"p5_min_angle_deg", m.p5_min_angle_deg},
                {"worst_radius_edge", m.worst_radius_edge},
                {"stable_dt", m.stable_dt},
                {"build_ms", m.build_ms},
                {"critical_omega2", m.critical_omega2},
                {"critical_damping", m.critical_damping}};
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
    return Json{{"format", format_name},
                {"version", asset_major_version},
                {"minor_version", asset_minor_version},
                {"name", a.name},
                {"generator", a.generator},
                {"parameters", Json::parse(a.parameters)},
                {"source_hash", hash_text(a.source_hash)},
                {"features", features},
                {"metrics", metrics_json(a.metrics)},
                {"model",
                 {{"pressure", a.model.pressure},
                  {"shape_stiffness", a.model.shape_stiffness},
                  {"shape_linear", a.model.shape_linear}}},
                {"particles", particles},
                {"springs", springs},
                {"hull", a.hull},
                {"triangles", triangles}};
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
                    "features", "metrics", "model", "particles", "springs", "hull", "triangles"},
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
        if (const Json* v = f.find(doc, "metrics")) a.metrics = read_metrics(*v);
        if (const Json* v = f.find(doc, "model")) a.model = read_model(*v);
        read_particles(f.require(doc, "particles", ""), a);
        read_springs(f.require(doc, "springs", ""), a);
        read_hull(f.require(doc, "hull", ""), a);
        if (const Json* v = f.find(doc, "triangles")) read_triangles(*v, a);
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

    BodyModel read_model(const Json& v)
    {
        f.expect_object(v, "model");
        known_keys(v, {"pressure", "shape_stiffness", "shape_linear"}, "model");
        BodyModel m;
        if (const Json* p = f.find(v, "pressure")) m.pressure = f.number(*p, "model.pressure");
        if (const Json* s = f.find(v, "shape_stiffness"))
            m.shape_stiffness = f.number(*s, "model.shape_stiffness");
        if (const Json* s = f.find(v, "shape_linear")) m.shape_linear = f.number(*s, "model.shape_linear");
        return m;
    }

    QualityMetrics read_metrics(const Json& v)
    {
        f.expect_object(v, "metrics");
        QualityMetrics m;
        const std::pair<const char*, std::uint32_t*> counts[] = {
            {"hull_particles", &m.hull_particles},     {"added_particles", &m.added_particles},
            {"hull_springs", &m.hull_springs},         {"internal_springs", &m.internal_springs},
            {"external_springs", &m.external_springs}, {"triangles", &m.triangles}};
        const std::pair<const char*, double*> reals[] = {
            {"min_spring_angle_deg", &m.min_spring_angle_deg},
            {"max_spring_angle_deg", &m.max_spring_angle_deg},
            {"min_triangle_angle_deg", &m.min_triangle_angle_deg},
            {"max_triangle_angle_deg", &m.max_triangle_angle_deg},
            {"p5_min_angle_deg", &m.p5_min_angle_deg},
            {"worst_radius_edge", &m.worst_radius_edge},
            {"stable_dt", &m.stable_dt},
            {"critical_omega2", &m.critical_omega2},
            {"critical_damping", &m.critical_damping},
            {"build_ms", &m.build_ms}};
        for (const auto& [key, member] : v.items()) {
            const std::string at = member_path("metrics", key);
            bool known = false;
            for (const auto& [name, target] : counts)
                if (key == name) {
                    *target = f.u32(member, at);
                    known = true;
                }
            for (const auto& [name, target] : reals)
                if (key == name) {
                    *target = f.number(member, at);
                    known = true;
                }
            if (key == "floppy_modes") {
                m.floppy_modes = static_cast<std::int32_t>(f.integer(member, at, INT32_MIN, INT32_MAX));
                known = true;
            }
            if (!known && !mNewerMinor) f.fail(at, "unknown key (misspelt?)");
        }
        return m;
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
