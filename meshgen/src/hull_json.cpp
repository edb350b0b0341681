// .hull.json reading and writing (format documented in docs/formats.md, "Hull source").

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <string>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/checksum.hpp"
#include "meko/internal/file_io.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen {
namespace {

using nlohmann::json;

constexpr const char* format_tag = "meko-hull";
constexpr int format_version = 1;

// Reads the fields of one JSON object, rejecting unknown keys and wrong types with the field path.
class ObjectReader {
public:
    ObjectReader(const json& object, std::string path, std::string_view source)
        : mObject(object), mPath(std::move(path)), mSource(source)
    {
        if (!mObject.is_object()) fail(mPath, "must be an object");
    }

    [[noreturn]] void fail(const std::string& field, const std::string& problem) const
    {
        throw Error(std::string(mSource), field, problem);
    }

    std::string field(std::string_view key) const
    {
        return mPath.empty() ? std::string(key) : mPath + "." + std::string(key);
    }

    const json* find(std::string_view key)
    {
        mKnown.insert(std::string(key));
        const auto it = mObject.find(key);
        return it == mObject.end() ? nullptr : &*it;
    }

    const json& require(std::string_view key)
    {
        const json* value = find(key);
        if (value == nullptr) fail(field(key), "is missing");
        return *value;
    }

    void number(std::string_view key, double& out, double lo, double hi)
    {
        const json* value = find(key);
        if (value == nullptr) return;
        if (!value->is_number()) fail(field(key), "must be a number");
        const double v = value->get<double>();
        if (!std::isfinite(v) || v < lo || v > hi)
            fail(field(key),
                 "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + value->dump());
        out = v;
    }

    void integer(std::string_view key, int& out, int lo, int hi)
    {
        const json* value = find(key);
        if (value == nullptr) return;
        if (!value->is_number_integer()) fail(field(key), "must be an integer");
        const auto v = value->get<long long>();
        if (v < lo || v > hi)
            fail(field(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                 std::to_string(v));
        out = static_cast<int>(v);
    }

    void boolean(std::string_view key, bool& out)
    {
        const json* value = find(key);
        if (value == nullptr) return;
        if (!value->is_boolean()) fail(field(key), "must be true or false");
        out = value->get<bool>();
    }

    // Call last: every key the caller did not ask about is unknown.
    void reject_unknown_keys() const
    {
        for (const auto& [key, value] : mObject.items())
            if (mKnown.count(key) == 0) fail(field(key), "unknown key");
    }

private:
    const json& mObject;
    std::string mPath;
    std::string_view mSource;
    std::set<std::string> mKnown;
};

constexpr double max_coefficient = 1e12;

void read_coefficients(ObjectReader& parent, std::string_view key, SpringCoefficients& out,
                       std::string_view source)
{
    const json* value = parent.find(key);
    if (value == nullptr) return;
    ObjectReader reader(*value, parent.field(key), source);
    reader.number("stiffness", out.stiffness, 0.0, max_coefficient);
    reader.number("damping", out.damping, 0.0, max_coefficient);
    reader.reject_unknown_keys();
}

Material read_material(const json& object, std::string_view source)
{
    Material m;
    ObjectReader reader(object, "material", source);
    if (const json* mode = reader.find("mode")) {
        if (*mode == "raw")
            m.mode = CoefficientMode::raw;
        else if (*mode == "calibrated")
            m.mode = CoefficientMode::calibrated;
        else
            reader.fail("material.mode", "must be \"raw\" or \"calibrated\", got " + mode->dump());
    }
    read_coefficients(reader, "hull", m.hull, source);
    read_coefficients(reader, "internal", m.internal, source);
    reader.number("particle_mass", m.particle_mass, 1e-9, 1e9);
    reader.number("stiffness", m.stiffness, 0.0, max_coefficient);
    reader.number("damping_ratio", m.damping_ratio, 0.0, 10.0);
    reader.number("density", m.density, 1e-9, 1e9);
    reader.number("external_factor", m.external_factor, 0.0, 1.0);
    reader.boolean("stretch_limit", m.stretch_limit);
    reader.number("stretch_stiffness_factor", m.stretch_stiffness_factor, 1.0, 1e6);
    reader.number("stretch_damping_factor", m.stretch_damping_factor, 1.0, 1e6);
    reader.number("pressure", m.pressure, 0.0, max_coefficient);
    reader.number("shape_stiffness", m.shape_stiffness, 0.0, 1.0);
    reader.number("shape_linear", m.shape_linear, 0.0, 1.0);
    reader.reject_unknown_keys();
    return m;
}

MeshOptions read_options(const json& object, std::string_view source)
{
    MeshOptions o;
    ObjectReader reader(object, "meshing", source);
    reader.number("min_angle_deg", o.min_angle_deg, 0.0, 60.0);
    if (const json* finish = reader.find("greedy_finish")) {
        const auto parsed =
            finish->is_string() ? parse_greedy_finish(finish->get<std::string>()) : std::nullopt;
        if (!parsed)
            reader.fail("meshing.greedy_finish",
                        "must be \"none\", \"greedy\" or \"cdt\", got " + finish->dump());
        o.greedy_finish = *parsed;
    }
    reader.number("refine_min_angle_deg", o.refine_min_angle_deg, 1.0, 34.0);
    reader.number("refine_max_edge", o.refine_max_edge, 0.0, max_mesh_length);
    reader.integer("lloyd_iterations", o.lloyd_iterations, 0, 1000);
    reader.number("resample_spacing", o.resample_spacing, 0.0, max_mesh_length);
    reader.reject_unknown_keys();
    return o;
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

std::vector<Vec2> read_vertices(const json& array, std::string_view source)
{
    if (!array.is_array()) throw Error(std::string(source), "hull", "must be an array of [x, y] pairs");
    if (array.size() > max_hull_vertices)
        throw Error(std::string(source), "hull",
                    "has more than " + std::to_string(max_hull_vertices) + " vertices");
    std::vector<Vec2> vertices;
    vertices.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
        const json& v = array[i];
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
            throw Error(std::string(source), "hull[" + std::to_string(i) + "]",
                        "must be a pair of numbers [x, y]");
        vertices.push_back({v[0].get<double>(), v[1].get<double>()});
    }
    return vertices;
}

json coefficients_json(const SpringCoefficients& c)
{
    return {{"stiffness", c.stiffness}, {"damping", c.damping}};
}

} // namespace

void validate_settings(const Material& material, const MeshOptions& options, std::string_view source)
{
    // Re-reading the encoded settings applies exactly the range checks a hull file gets.
    const json root = json::parse(encode_hull_json({"settings", {}, material, options, 0}));
    read_material(root.at("material"), source);
    read_options(root.at("meshing"), source);
}

HullSource decode_hull_json(std::string_view text, std::string_view source)
{
    json root;
    try {
        root = json::parse(text);
    } catch (const json::exception& e) { // a syntax error, or a number out of range (1e333)
        throw Error(std::string(source), "", std::string("not valid JSON: ") + e.what());
    }
    ObjectReader reader(root, "", source);
    const json& format = reader.require("format");
    if (format != format_tag)
        throw Error(std::string(source), "format", "expected \"meko-hull\", got " + format.dump());
    const json& version = reader.require("version");
    if (version != format_version)
        throw Error(std::string(source), "version", "unsupported version " + version.dump() + ", expected 1");
    HullSource hull;
    const json& name = reader.require("name");
    if (!name.is_string()) throw Error(std::string(source), "name", "must be a string");
    hull.name = name.get<std::string>();
    check_name(hull.name, source);
    hull.hull = read_vertices(reader.require("hull"), source);
    if (const json* material = reader.find("material")) hull.material = read_material(*material, source);
    if (const json* meshing = reader.find("meshing")) hull.options = read_options(*meshing, source);
    reader.reject_unknown_keys();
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
    json hull = json::array();
    for (Vec2 p : source.hull) hull.push_back({p.x, p.y});
    const Material& m = source.material;
    const MeshOptions& o = source.options;
    const json root = {
        {"format", format_tag},
        {"version", format_version},
        {"name", source.name},
        {"hull", hull},
        {"material",
         {{"mode", m.mode == CoefficientMode::raw ? "raw" : "calibrated"},
          {"hull", coefficients_json(m.hull)},
          {"internal", coefficients_json(m.internal)},
          {"particle_mass", m.particle_mass},
          {"stiffness", m.stiffness},
          {"damping_ratio", m.damping_ratio},
          {"density", m.density},
          {"external_factor", m.external_factor},
          {"stretch_limit", m.stretch_limit},
          {"stretch_stiffness_factor", m.stretch_stiffness_factor},
          {"stretch_damping_factor", m.stretch_damping_factor},
          {"pressure", m.pressure},
          {"shape_stiffness", m.shape_stiffness},
          {"shape_linear", m.shape_linear}}},
        {"meshing",
         {{"min_angle_deg", o.min_angle_deg},
          {"greedy_finish", to_string(o.greedy_finish)},
          {"refine_min_angle_deg", o.refine_min_angle_deg},
          {"refine_max_edge", o.refine_max_edge},
          {"lloyd_iterations", o.lloyd_iterations},
          {"resample_spacing", o.resample_spacing}}},
    };
    return root.dump(2) + "\n";
}

} // namespace meko::meshgen
