#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "asset/asset_validate.hpp"
#include "asset/json_syntax.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/asset_fields.hpp"
#include "meko/internal/field_path.hpp"

namespace meko {
namespace {

// True when `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool is_utf8(std::string_view text)
{
    std::size_t k = 0;
    while (k < text.size()) {
        const auto c = static_cast<unsigned char>(text[k]);
        int extra = 0;
        std::uint32_t cp = 0;
        if (c < 0x80) {
            ++k;
            continue;
        } else if ((c & 0xE0) == 0xC0) {
            extra = 1;
            cp = c & 0x1Fu;
        } else if ((c & 0xF0) == 0xE0) {
            extra = 2;
            cp = c & 0x0Fu;
        } else if ((c & 0xF8) == 0xF0) {
            extra = 3;
            cp = c & 0x07u;
        } else {
            return false;
        }
        if (text.size() - k <= static_cast<std::size_t>(extra)) return false;
        for (int e = 1; e <= extra; ++e) {
            const auto cc = static_cast<unsigned char>(text[k + static_cast<std::size_t>(e)]);
            if ((cc & 0xC0) != 0x80) return false;
            cp = (cp << 6) | (cc & 0x3Fu);
        }
        static constexpr std::uint32_t smallest[] = {0, 0x80, 0x800, 0x10000};
        if (cp < smallest[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
        k += static_cast<std::size_t>(extra) + 1;
    }
    return true;
}

std::string number_text(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

// Branch-free tests of one value, written as comparisons (false for NaN) so that a loop over many
// values has no branch and no call and can be vectorised.
bool is_finite(double v)
{
    return std::abs(v) <= std::numeric_limits<double>::max();
}
bool is_positive_finite(double v)
{
    return (v > 0.0) & (v <= std::numeric_limits<double>::max());
}
bool is_non_negative_finite(double v)
{
    return (v >= 0.0) & (v <= std::numeric_limits<double>::max());
}

// Checks one asset; every problem names the field as the JSON form spells it.
class AssetValidator {
public:
    // `seen`: scratch for the hull check, kept by the caller so that validating allocates nothing.
    AssetValidator(const Asset& asset, std::string_view source, std::vector<std::uint8_t>& seen)
        : a(asset), mSource(source), mSeen(seen)
    {
    }

    void run() const
    {
        check_texts();
        run_for_world();
    }

    // Everything a World reads: all but the text fields (name, generator, parameters).
    void run_for_world() const
    {
        check_features();
        check_metrics();
        check_particles();
        check_springs();
        check_hull();
        check_hull_orientation();
        check_triangles();
        check_model();
        check_texture();
    }

private:
    [[noreturn]] void fail(const std::string& field, const std::string& problem) const
    {
        throw Error(std::string(mSource), field, problem);
    }

    void check_text(const std::string& text, const char* field) const
    {
        if (text.size() > max_asset_text_bytes)
            fail(field, std::to_string(text.size()) + " bytes exceed the limit " +
                            std::to_string(max_asset_text_bytes));
        if (!is_utf8(text)) fail(field, "not valid UTF-8");
    }

    void check_texts() const
    {
        check_text(a.name, "name");
        check_text(a.generator, "generator");
        check_text(a.parameters, "parameters");
        // Checked here without a parser, so that runtime_core needs none (docs/formats.md).
        const std::string problem = detail::json_object_problem(a.parameters);
        if (!problem.empty()) fail("parameters", problem);
    }

    void check_features() const
    {
        const std::uint32_t unknown = a.features & ~feature::all;
        if (unknown != 0) {
            char hex[11];
            std::snprintf(hex, sizeof hex, "0x%08x", unknown);
            fail("features", std::string("unknown feature flags ") + hex + " (from a newer meko?)");
        }
    }

    [[noreturn]] void fail_not_finite(double v, const std::string& field) const
    {
        fail(field, "not a finite number (" + number_text(v) + ")");
    }

    void check_finite(double v, const std::string& field) const
    {
        if (!is_finite(v)) fail_not_finite(v, field);
    }

    // A floating-point field against its table row's range; the message follows from the bounds.
    // The field's path is put together only for a message.
    void check_in_range(double v, const fields::Range& range, std::string_view prefix,
                        std::string_view name) const
    {
        const auto field = [&] { return std::string(prefix) + std::string(name); };
        if (range.hi == fields::any_finite.hi) {
            if (!is_finite(v)) fail_not_finite(v, field());
            if (v < range.lo)
                fail(field(), "must be >= " + number_text(range.lo) + ", got " + number_text(v));
        } else if (!(v >= range.lo && v <= range.hi)) {
            fail(field(), "must be in [" + number_text(range.lo) + ", " + number_text(range.hi) + "], got " +
                              number_text(v));
        }
    }

    // Every floating-point field of a record against its table (integers need no check).
    template <class Table, class Record>
    void check_record(const Table& table, const Record& record, const char* prefix) const
    {
        fields::for_each_field(table, [&](const auto& field) {
            if constexpr (std::is_same_v<typename std::remove_cvref_t<decltype(field)>::value_type, double>)
                check_in_range(record.*field.member, field.range, prefix, field.name);
        });
    }

    void check_metrics() const { check_record(fields::quality_metrics_fields, a.metrics, "metrics."); }

    std::string particle(std::size_t k) const { return detail::index_path("particles", k); }

    void check_particles() const
    {
        const std::size_t n = a.positions.size();
        if (n > max_asset_particles)
            fail("particles",
                 "count " + std::to_string(n) + " exceeds the limit " + std::to_string(max_asset_particles));
        if (a.masses.size() != n)
            fail("particles",
                 std::to_string(a.masses.size()) + " masses for " + std::to_string(n) + " positions");
        if (!all_particles_valid()) check_each_particle();
        check_centred();
    }

    bool particle_is_valid(std::size_t k) const
    {
        // Named first: `&` of plain bools, with no call on its right, stays branch-free and unwarned.
        const bool x = is_finite(a.positions[k].x);
        const bool y = is_finite(a.positions[k].y);
        const bool mass = is_positive_finite(a.masses[k]);
        return x & y & mass;
    }

    // The fast pass over a whole array: counting the valid records (rather than stopping at the
    // first invalid one) keeps the loop free of branches. The same holds for springs and triangles.
    bool all_particles_valid() const
    {
        std::size_t valid = 0;
        for (std::size_t k = 0; k < a.positions.size(); ++k) valid += particle_is_valid(k);
        return valid == a.positions.size();
    }

    // The detailed checks, run only once the fast pass has found a problem: they throw naming the
    // first one. Particles the fast test passes are skipped without building their field names.
    void check_each_particle() const
    {
        for (std::size_t k = 0; k < a.positions.size(); ++k) {
            if (particle_is_valid(k)) continue;
            check_finite(a.positions[k].x, particle(k) + ".position[0]");
            check_finite(a.positions[k].y, particle(k) + ".position[1]");
            const double m = a.masses[k];
            check_finite(m, particle(k) + ".mass");
            if (!(m > 0.0)) fail(particle(k) + ".mass", "must be positive, got " + number_text(m));
        }
    }

    // Rest positions are centred on the centre of mass, so a body's position places that centre.
    void check_centred() const
    {
        double total_mass = 0.0;
        Vec2 moment;
        double extent = 0.0;
        for (std::size_t k = 0; k < a.positions.size(); ++k) {
            const double m = a.masses[k];
            total_mass += m;
            moment += m * a.positions[k];
            extent = std::max({extent, std::abs(a.positions[k].x), std::abs(a.positions[k].y)});
        }
        if (total_mass <= 0.0 || !std::isfinite(total_mass)) return;
        const Vec2 centre = moment / total_mass;
        // Summing m*p over millions of particles loses about n*eps of the extent; 1e-8 leaves room for that.
        const double tolerance = 1e-8 * extent;
        if (!(std::abs(centre.x) <= tolerance && std::abs(centre.y) <= tolerance))
            fail("particles", "centre of mass (" + number_text(centre.x) + ", " + number_text(centre.y) +
                                  ") is not at the origin");
    }

    // The particle count as an index: check_particles, which runs first, bounds it by
    // max_asset_particles. Comparing indices in their own width lets the index loops vectorise.
    std::uint32_t particle_count() const { return static_cast<std::uint32_t>(a.positions.size()); }

    void check_index(std::uint32_t index, const std::string& field) const
    {
        if (index >= a.positions.size())
            fail(field, "particle index " + std::to_string(index) + " out of range (" +
                            std::to_string(a.positions.size()) + " particles)");
    }

    void check_coefficient(double v, const std::string& field) const
    {
        check_finite(v, field);
        if (v < 0.0) fail(field, "must be >= 0, got " + number_text(v));
    }

    void check_springs() const
    {
        if (a.springs.size() > max_asset_springs)
            fail("springs", "count " + std::to_string(a.springs.size()) + " exceeds the limit " +
                                std::to_string(max_asset_springs));
        if (!all_springs_valid()) check_each_spring();
    }

    bool spring_is_valid(const AssetSpring& s) const
    {
        const std::uint32_t n = particle_count();
        // Named first, as for particles: `&` of plain bools stays branch-free and unwarned.
        const bool ends = (s.i < n) & (s.j < n) & (s.i != s.j);
        const bool rest = is_positive_finite(s.rest_length);
        const bool stiffness = is_non_negative_finite(s.stiffness);
        const bool damping = is_non_negative_finite(s.damping);
        const bool stretch_stiffness = is_non_negative_finite(s.stretch_stiffness);
        const bool stretch_damping = is_non_negative_finite(s.stretch_damping);
        const bool kind = static_cast<int>(s.kind) < spring_kind_count;
        return ends & rest & stiffness & damping & stretch_stiffness & stretch_damping & kind;
    }

    bool all_springs_valid() const
    {
        std::size_t valid = 0;
        for (const AssetSpring& s : a.springs) valid += spring_is_valid(s);
        return valid == a.springs.size();
    }

    // The detailed checks, run only once the fast pass has found a problem (see check_each_particle).
    void check_each_spring() const
    {
        for (std::size_t k = 0; k < a.springs.size(); ++k) {
            const AssetSpring& s = a.springs[k];
            if (spring_is_valid(s)) continue;
            const std::string at = detail::index_path("springs", k);
            check_index(s.i, at + ".i");
            check_index(s.j, at + ".j");
            if (s.i == s.j) fail(at, "joins particle " + std::to_string(s.i) + " to itself");
            check_finite(s.rest_length, at + ".rest_length");
            if (!(s.rest_length > 0.0))
                fail(at + ".rest_length", "must be positive, got " + number_text(s.rest_length));
            check_coefficient(s.stiffness, at + ".stiffness");
            check_coefficient(s.damping, at + ".damping");
            check_coefficient(s.stretch_stiffness, at + ".stretch_stiffness");
            check_coefficient(s.stretch_damping, at + ".stretch_damping");
            if (static_cast<int>(s.kind) >= spring_kind_count)
                fail(at + ".kind", "unknown spring kind " + std::to_string(static_cast<int>(s.kind)));
        }
    }

    void check_hull() const
    {
        if (a.hull.size() < 3)
            fail("hull", "a hull loop needs at least 3 particles, got " + std::to_string(a.hull.size()));
        if (a.hull.size() > a.positions.size())
            fail("hull", std::to_string(a.hull.size()) + " entries for " +
                             std::to_string(a.positions.size()) + " particles");
        std::vector<std::uint8_t>& seen = mSeen;
        seen.assign(a.positions.size(), 0);
        for (std::size_t k = 0; k < a.hull.size(); ++k) {
            const std::uint32_t index = a.hull[k];
            if (index >= seen.size() || seen[index]) name_bad_hull_entry(k);
            seen[index] = true;
        }
    }

    // A clockwise loop would put the body's inside on the right of its edges: contacts, pressure and
    // area keeping would all work inside out. Bake writes counter-clockwise hulls; a hand edit may not.
    void check_hull_orientation() const
    {
        const Vec2 origin = a.positions[a.hull[0]];
        double twice = 0.0;
        for (std::size_t k = 1; k + 1 < a.hull.size(); ++k)
            twice += cross(a.positions[a.hull[k]] - origin, a.positions[a.hull[k + 1]] - origin);
        if (twice < 0.0)
            fail("hull", "runs clockwise (signed area " + number_text(0.5 * twice) +
                             " m^2): list the loop counter-clockwise");
        if (!(twice > 0.0)) fail("hull", "encloses no area");
    }

    void check_model() const { check_record(fields::body_model_fields, a.model, "model."); }

    // A textured asset names its picture (a relative path), gives its size and a coordinate per
    // particle; an untextured one carries no texture data at all.
    void check_texture() const
    {
        const AssetTexture& t = a.texture;
        if (!t.textured()) {
            if (!t.coords.empty() || t.width != 0 || t.height != 0 || t.skirt != 0.0 ||
                t.metres_per_pixel != 0.0)
                fail("texture.image",
                     "is empty, but the texture has coordinates, a size, a pixel size or a skirt");
            return;
        }
        check_text(t.image, "texture.image");
        check_texture_path(t.image);
        if (t.width == 0 || t.height == 0 || t.width > max_texture_side || t.height > max_texture_side)
            fail("texture.size", "must be in [1, " + std::to_string(max_texture_side) + "] pixels, got " +
                                     std::to_string(t.width) + " x " + std::to_string(t.height));
        check_finite(t.metres_per_pixel, "texture.metres_per_pixel");
        if (!(t.metres_per_pixel > 0.0))
            fail("texture.metres_per_pixel", "must be positive, got " + number_text(t.metres_per_pixel));
        check_finite(t.skirt, "texture.skirt");
        if (t.skirt < 0.0) fail("texture.skirt", "must be >= 0, got " + number_text(t.skirt));
        if (t.coords.size() != a.positions.size())
            fail("texture.coords", std::to_string(t.coords.size()) + " coordinates for " +
                                       std::to_string(a.positions.size()) + " particles");
        // A fast pass; the field names are only built once it has found a problem.
        bool finite = true;
        for (const Vec2 uv : t.coords) finite = finite && is_finite(uv.x) && is_finite(uv.y);
        if (finite) return;
        for (std::size_t k = 0; k < t.coords.size(); ++k) {
            check_finite(t.coords[k].x, detail::index_path("texture.coords", k) + "[0]");
            check_finite(t.coords[k].y, detail::index_path("texture.coords", k) + "[1]");
        }
    }

    void check_texture_path(const std::string& image) const
    {
        const bool absolute = image.front() == '/' || (image.size() > 1 && image[1] == ':');
        if (absolute)
            fail("texture.image",
                 "\"" + image + "\" is absolute: give a path relative to the asset's folder");
        for (char c : image)
            if (c == '\\' || static_cast<unsigned char>(c) < 0x20)
                fail("texture.image", "\"" + image + "\" has a backslash or a control character (use '/')");
    }

    // Throws naming what is wrong with hull entry k: out of range, or (else) a repeat.
    [[noreturn]] void name_bad_hull_entry(std::size_t k) const
    {
        const std::string at = detail::index_path("hull", k);
        check_index(a.hull[k], at);
        fail(at, "particle " + std::to_string(a.hull[k]) + " appears twice in the hull loop");
    }

    void check_triangles() const
    {
        if (a.triangles.size() > max_asset_triangles)
            fail("triangles", "count " + std::to_string(a.triangles.size()) + " exceeds the limit " +
                                  std::to_string(max_asset_triangles));
        if (!all_triangles_valid()) check_each_triangle();
    }

    bool triangle_is_valid(const AssetTriangle& t) const
    {
        const std::uint32_t n = particle_count();
        return (t.a < n) & (t.b < n) & (t.c < n) & (t.a != t.b) & (t.b != t.c) & (t.a != t.c);
    }

    bool all_triangles_valid() const
    {
        std::size_t valid = 0;
        for (const AssetTriangle& t : a.triangles) valid += triangle_is_valid(t);
        return valid == a.triangles.size();
    }

    // The detailed checks, run only once the fast pass has found a problem (see check_each_particle).
    void check_each_triangle() const
    {
        for (std::size_t k = 0; k < a.triangles.size(); ++k) {
            const AssetTriangle& t = a.triangles[k];
            if (triangle_is_valid(t)) continue;
            const std::string at = detail::index_path("triangles", k);
            check_index(t.a, at + "[0]");
            check_index(t.b, at + "[1]");
            check_index(t.c, at + "[2]");
            if (t.a == t.b || t.b == t.c || t.a == t.c) fail(at, "repeats a particle");
        }
    }

    const Asset& a;
    std::string_view mSource;
    std::vector<std::uint8_t>& mSeen;
};

} // namespace

const char* to_string(SpringKind kind)
{
    switch (kind) {
    case SpringKind::hull: return "hull";
    case SpringKind::internal: return "internal";
    case SpringKind::external: return "external";
    }
    return "unknown";
}

const char* asset_extension(AssetFormat format)
{
    return format == AssetFormat::binary ? ".meko" : ".meko.json";
}

void validate_asset(const Asset& asset, std::string_view source)
{
    std::vector<std::uint8_t> seen;
    AssetValidator(asset, source, seen).run();
}

void detail::validate_asset_for_world(const Asset& asset, std::string_view source,
                                      std::vector<std::uint8_t>& seen)
{
    AssetValidator(asset, source, seen).run_for_world();
}

} // namespace meko
