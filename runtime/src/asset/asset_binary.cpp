// The binary .meko form: a 32-byte header, a table of sections, then arrays of fixed-size
// little-endian records (layout in docs/formats.md). Decoding copies records; nothing is parsed.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>

#include "asset/asset_binary_detail.hpp"
#include "asset/little_endian.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/asset_fields.hpp"
#include "meko/internal/checksum.hpp"

namespace meko {
namespace {

using detail::LittleEndianWriter;

constexpr std::array<std::byte, 8> magic{std::byte{0x89}, std::byte{'M'},  std::byte{'E'},  std::byte{'K'},
                                         std::byte{'O'},  std::byte{0x0D}, std::byte{0x0A}, std::byte{0x1A}};
constexpr std::size_t header_bytes = 32;
constexpr std::size_t section_entry_bytes = 24;
constexpr std::size_t crc_offset = 12;
constexpr std::size_t checked_from = 16; // the CRC covers every byte from here to the end
constexpr std::size_t section_alignment = 8;

// The sections of version 1.3, in file order (1.0 had the first seven, with a shorter QUAL record;
// 1.2 added BODY; 1.3 added TXTR and TXUV, written only for a textured asset). QUAL and BODY records
// are laid out by their field tables (asset_fields.hpp).
enum class SectionId {
    text,
    info,
    metrics,
    particles,
    springs,
    hull,
    triangles,
    model,
    texture,
    texture_coords
};
struct SectionKind {
    SectionId id;
    const char tag[5];
    std::uint32_t record_bytes; // fixed records; QUAL and BODY: see record_bytes() below
    std::uint64_t max_count;
    const char* field;             // the field name used in error messages, as in the JSON form
    std::uint16_t since_minor = 0; // the minor version that added the section (older files lack it)
    bool optional = false;         // present only when the asset has what it holds
};
constexpr std::uint64_t max_text_section_bytes = 3ull * (4 + max_asset_text_bytes);
// TXTR: u32 width, u32 height, f64 metres_per_pixel, f64 skirt, u32 image path length, its bytes.
constexpr std::uint64_t texture_header_bytes = 28;
constexpr std::array<SectionKind, 10> section_kinds{{
    {SectionId::text, "TEXT", 1, max_text_section_bytes, "text"},
    {SectionId::info, "INFO", 16, 1, "info"},
    {SectionId::metrics, "QUAL", 0, 1, "metrics"},
    {SectionId::particles, "PART", 24, max_asset_particles, "particles"},
    {SectionId::springs, "SPRG", 56, max_asset_springs, "springs"},
    {SectionId::hull, "HULL", 4, max_asset_particles, "hull"},
    {SectionId::triangles, "TRIS", 12, max_asset_triangles, "triangles"},
    {SectionId::model, "BODY", 0, 1, "model", 2},
    {SectionId::texture, "TXTR", 1, texture_header_bytes + max_asset_text_bytes, "texture", 3, true},
    {SectionId::texture_coords, "TXUV", 16, max_asset_particles, "texture.coords", 3, true},
}};

// The sections this asset's file holds: every one but the optional sections it has nothing for.
bool writes_section(const SectionKind& kind, const Asset& a)
{
    return !kind.optional || a.texture.textured();
}

// BODY records are 32 bytes since 1.2, the fields' 24 and a reserved zero double.
constexpr std::size_t body_record_min_bytes = 32;

// The record size of a section in a file of minor version `minor` (at most this runtime's).
std::uint32_t record_bytes(const SectionKind& kind, std::uint16_t minor)
{
    switch (kind.id) {
    case SectionId::metrics:
        return static_cast<std::uint32_t>(fields::record_layout(fields::quality_metrics_fields, minor).bytes);
    case SectionId::model:
        return static_cast<std::uint32_t>(
            std::max(body_record_min_bytes, fields::record_layout(fields::body_model_fields, minor).bytes));
    default: return kind.record_bytes;
    }
}

// One field's value in the record's little-endian form.
template <class T>
void write_value(LittleEndianWriter& w, T v)
{
    if constexpr (std::is_same_v<T, double>)
        w.f64(v);
    else if constexpr (std::is_same_v<T, std::int32_t>)
        w.i32(v);
    else
        w.u32(v);
}

template <class T>
T load_value(const std::byte* p)
{
    if constexpr (std::is_same_v<T, double>)
        return detail::load_f64(p);
    else if constexpr (std::is_same_v<T, std::int32_t>)
        return detail::load_i32(p);
    else
        return detail::load_u32(p);
}

// Writes `record` as its table lays it out in this runtime's version, padded to `bytes`.
template <class Table, class Record>
void write_record(LittleEndianWriter& w, const Table& table, const Record& record, std::size_t bytes)
{
    const auto layout = fields::record_layout(table, asset_minor_version);
    const std::size_t start = w.size();
    std::size_t k = 0;
    fields::for_each_field(table, [&](const auto& field) {
        w.zeros(start + layout.offset[k++] - w.size());
        write_value(w, record.*field.member);
    });
    w.zeros(start + bytes - w.size());
}

// Reads the fields a record of `bytes` bytes holds (an older version's record is a prefix of this
// version's); the others keep their defaults (0).
template <class Table, class Record>
void read_record(const std::byte* r, std::size_t bytes, const Table& table, Record& record)
{
    const auto layout = fields::record_layout(table, asset_minor_version);
    std::size_t k = 0;
    fields::for_each_field(table, [&](const auto& field) {
        using T = typename std::remove_cvref_t<decltype(field)>::value_type;
        if (layout.offset[k] + sizeof(T) <= bytes) record.*field.member = load_value<T>(r + layout.offset[k]);
        ++k;
    });
}

std::span<const std::byte> text_bytes(const std::string& s)
{
    return std::as_bytes(std::span(s.data(), s.size()));
}

void write_text_section(LittleEndianWriter& w, const Asset& a)
{
    for (const std::string* s : {&a.name, &a.generator, &a.parameters}) {
        w.u32(static_cast<std::uint32_t>(s->size()));
        w.bytes(text_bytes(*s));
    }
}

void write_section(LittleEndianWriter& w, const SectionKind& kind, const Asset& a)
{
    const std::uint32_t bytes = record_bytes(kind, asset_minor_version);
    switch (kind.id) {
    case SectionId::text: write_text_section(w, a); break;
    case SectionId::info:
        w.u64(a.source_hash);
        w.u32(a.features);
        w.u32(0);
        break;
    case SectionId::metrics: write_record(w, fields::quality_metrics_fields, a.metrics, bytes); break;
    case SectionId::particles:
        for (std::size_t k = 0; k < a.positions.size(); ++k) {
            w.f64(a.positions[k].x);
            w.f64(a.positions[k].y);
            w.f64(a.masses[k]);
        }
        break;
    case SectionId::springs:
        for (const AssetSpring& s : a.springs) {
            w.u32(s.i);
            w.u32(s.j);
            w.u8(static_cast<std::uint8_t>(s.kind));
            w.zeros(7);
            for (double v : {s.rest_length, s.stiffness, s.damping, s.stretch_stiffness, s.stretch_damping})
                w.f64(v);
        }
        break;
    case SectionId::hull:
        for (std::uint32_t h : a.hull) w.u32(h);
        break;
    case SectionId::triangles:
        for (const AssetTriangle& t : a.triangles) {
            w.u32(t.a);
            w.u32(t.b);
            w.u32(t.c);
        }
        break;
    case SectionId::model: write_record(w, fields::body_model_fields, a.model, bytes); break;
    case SectionId::texture:
        w.u32(a.texture.width);
        w.u32(a.texture.height);
        w.f64(a.texture.metres_per_pixel);
        w.f64(a.texture.skirt);
        w.u32(static_cast<std::uint32_t>(a.texture.image.size()));
        w.bytes(text_bytes(a.texture.image));
        break;
    case SectionId::texture_coords:
        for (Vec2 uv : a.texture.coords) {
            w.f64(uv.x);
            w.f64(uv.y);
        }
        break;
    }
}

std::uint64_t record_count(SectionId id, const Asset& a)
{
    switch (id) {
    case SectionId::text: return 12 + a.name.size() + a.generator.size() + a.parameters.size();
    case SectionId::info:
    case SectionId::metrics:
    case SectionId::model: return 1;
    case SectionId::particles: return a.positions.size();
    case SectionId::springs: return a.springs.size();
    case SectionId::hull: return a.hull.size();
    case SectionId::triangles: return a.triangles.size();
    case SectionId::texture: return texture_header_bytes + a.texture.image.size();
    case SectionId::texture_coords: return a.texture.coords.size();
    }
    return 0;
}

// A section table entry as read from a file.
struct SectionEntry {
    std::uint32_t record_bytes = 0;
    std::uint64_t count = 0;
    std::uint64_t offset = 0;
};

std::string tag_text(const std::byte* p)
{
    std::string tag;
    for (int k = 0; k < 4; ++k) {
        const auto c = std::to_integer<unsigned char>(p[k]);
        if (c >= 0x20 && c < 0x7F) {
            tag += static_cast<char>(c);
        } else {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            tag += hex;
        }
    }
    return tag;
}

std::string hex32(std::uint32_t v)
{
    char text[11];
    std::snprintf(text, sizeof text, "0x%08x", v);
    return text;
}

// Reads and checks the header and section table of a binary image.
class BinaryReader {
public:
    BinaryReader(std::span<const std::byte> bytes, std::string_view source) : mBytes(bytes), mSource(source)
    {
    }

    Asset read()
    {
        check_header();
        read_section_table();
        Asset asset;
        read_text(asset);
        read_info(asset);
        read_metrics(asset.metrics);
        read_particles(asset);
        read_springs(asset);
        read_hull(asset);
        read_triangles(asset);
        read_model(asset.model);
        read_texture(asset.texture);
        return asset;
    }

private:
    [[noreturn]] void fail(const std::string& field, const std::string& problem) const
    {
        throw Error(std::string(mSource), field, problem);
    }

    void check_header()
    {
        const std::size_t n = mBytes.size();
        const std::size_t compared = std::min(n, magic.size());
        if (!std::equal(magic.begin(), magic.begin() + static_cast<std::ptrdiff_t>(compared), mBytes.begin()))
            fail("", "not a meko asset (wrong magic bytes)");
        if (n < header_bytes)
            fail("", "truncated: " + std::to_string(n) + " bytes, shorter than the " +
                         std::to_string(header_bytes) + "-byte header");
        const std::uint16_t major = detail::load_u16(at(8));
        mMinor = detail::load_u16(at(10));
        if (major != asset_major_version)
            fail("version", "unsupported major version " + std::to_string(major) + "." +
                                std::to_string(mMinor) + " (this runtime reads " +
                                std::to_string(asset_major_version) + ".x)");
        const std::uint64_t file_size = detail::load_u64(at(16));
        if (file_size > n)
            fail("", "truncated: the header says " + std::to_string(file_size) + " bytes, the file has " +
                         std::to_string(n));
        if (file_size < n)
            fail("", std::to_string(n - file_size) + " unexpected bytes after the end of the asset (" +
                         std::to_string(file_size) + " bytes)");
        const std::uint32_t stored = detail::load_u32(at(crc_offset));
        const std::uint32_t computed = crc32(mBytes.subspan(checked_from));
        if (stored != computed)
            fail("crc32", "checksum mismatch (stored " + hex32(stored) + ", computed " + hex32(computed) +
                              "): the file is corrupt");
    }

    bool newer_minor() const { return mMinor > asset_minor_version; }
    // The version whose fields this runtime reads from the file: its own, or an older file's.
    std::uint16_t known_minor() const { return std::min(mMinor, asset_minor_version); }

    void read_section_table()
    {
        const std::uint64_t count = detail::load_u32(at(24));
        if (count > (mBytes.size() - header_bytes) / section_entry_bytes)
            fail("sections", std::to_string(count) + " section table entries do not fit in the file");
        const std::uint64_t table_end = header_bytes + count * section_entry_bytes;
        for (std::uint64_t k = 0; k < count; ++k) {
            const std::byte* e = at(header_bytes + k * section_entry_bytes);
            const std::string tag = tag_text(e);
            const SectionKind* kind = find_kind(tag);
            if (kind == nullptr) {
                if (!newer_minor())
                    fail("sections[" + std::to_string(k) + "]", "unknown section '" + tag + "'");
                continue; // a section added by a newer minor version: skipped
            }
            SectionEntry entry{detail::load_u32(e + 4), detail::load_u64(e + 8), detail::load_u64(e + 16)};
            check_entry(*kind, entry, table_end);
            std::optional<SectionEntry>& slot = mSections[static_cast<std::size_t>(kind->id)];
            if (slot) fail(std::string("section ") + kind->tag, "appears twice");
            slot = entry;
        }
        for (const SectionKind& kind : section_kinds)
            if (!mSections[static_cast<std::size_t>(kind.id)] && mMinor >= kind.since_minor && !kind.optional)
                fail(std::string("section ") + kind.tag, "missing");
        if (has(SectionId::texture) != has(SectionId::texture_coords))
            fail(has(SectionId::texture) ? "section TXUV" : "section TXTR",
                 "missing (a textured asset has both TXTR and TXUV)");
    }

    static const SectionKind* find_kind(const std::string& tag)
    {
        for (const SectionKind& kind : section_kinds)
            if (tag == kind.tag) return &kind;
        return nullptr;
    }

    void check_entry(const SectionKind& kind, const SectionEntry& e, std::uint64_t table_end) const
    {
        const std::string field = std::string("section ") + kind.tag;
        // Newer minor versions may append fields to a record; the fields we know stay in front.
        const std::uint32_t expected = record_bytes(kind, known_minor());
        if (e.record_bytes < expected || (e.record_bytes > expected && !newer_minor()))
            fail(field, "record size " + std::to_string(e.record_bytes) + " bytes, expected " +
                            std::to_string(expected));
        if (kind.max_count == 1 && e.count != 1) fail(field, "must hold exactly one record");
        if (e.count > kind.max_count)
            fail(kind.field,
                 "count " + std::to_string(e.count) + " exceeds the limit " + std::to_string(kind.max_count));
        if (e.offset < table_end || e.offset > mBytes.size())
            fail(field, "offset " + std::to_string(e.offset) + " is outside the data area");
        if (e.count > (mBytes.size() - e.offset) / e.record_bytes)
            fail(field, std::to_string(e.count) + " records of " + std::to_string(e.record_bytes) +
                            " bytes extend past the end of the file");
    }

    const std::byte* at(std::uint64_t offset) const { return mBytes.data() + offset; }
    bool has(SectionId id) const { return mSections[static_cast<std::size_t>(id)].has_value(); }
    const SectionEntry& section(SectionId id) const { return *mSections[static_cast<std::size_t>(id)]; }
    const std::byte* record(SectionId id, std::uint64_t k) const
    {
        const SectionEntry& e = section(id);
        return at(e.offset + k * e.record_bytes);
    }

    void read_text(Asset& a) const
    {
        const SectionEntry& e = section(SectionId::text);
        std::uint64_t cursor = 0;
        const auto next = [&](const char* field) {
            if (e.count - cursor < 4) fail(field, "length is cut off by the end of the text section");
            const std::uint32_t length = detail::load_u32(at(e.offset + cursor));
            cursor += 4;
            if (length > max_asset_text_bytes)
                fail(field, "length " + std::to_string(length) + " exceeds the limit " +
                                std::to_string(max_asset_text_bytes));
            if (length > e.count - cursor)
                fail(field, std::to_string(length) + " bytes extend past the end of the text section");
            std::string s(reinterpret_cast<const char*>(at(e.offset + cursor)), length);
            cursor += length;
            return s;
        };
        a.name = next("name");
        a.generator = next("generator");
        a.parameters = next("parameters");
        if (cursor != e.count && !newer_minor())
            fail("section TEXT", std::to_string(e.count - cursor) + " unexpected bytes after the parameters");
    }

    void read_info(Asset& a) const
    {
        const std::byte* r = record(SectionId::info, 0);
        a.source_hash = detail::load_u64(r);
        a.features = detail::load_u32(r + 8);
    }

    void read_metrics(QualityMetrics& m) const
    {
        read_record(record(SectionId::metrics, 0), section(SectionId::metrics).record_bytes,
                    fields::quality_metrics_fields, m);
    }

    void read_model(BodyModel& m) const
    {
        if (!mSections[static_cast<std::size_t>(SectionId::model)]) return; // before 1.2: plain springs
        read_record(record(SectionId::model, 0), section(SectionId::model).record_bytes,
                    fields::body_model_fields, m);
    }

    void read_texture(AssetTexture& t) const
    {
        if (!has(SectionId::texture)) return; // untextured, or before 1.3
        const SectionEntry& e = section(SectionId::texture);
        if (e.count < texture_header_bytes)
            fail("section TXTR", std::to_string(e.count) + " bytes, shorter than its " +
                                     std::to_string(texture_header_bytes) + "-byte header");
        const std::byte* r = at(e.offset);
        t.width = detail::load_u32(r);
        t.height = detail::load_u32(r + 4);
        t.metres_per_pixel = detail::load_f64(r + 8);
        t.skirt = detail::load_f64(r + 16);
        const std::uint32_t length = detail::load_u32(r + 24);
        if (length > e.count - texture_header_bytes)
            fail("texture.image", std::to_string(length) + " bytes extend past the end of section TXTR");
        if (length != e.count - texture_header_bytes && !newer_minor())
            fail("section TXTR", std::to_string(e.count - texture_header_bytes - length) +
                                     " unexpected bytes after the image path");
        t.image.assign(reinterpret_cast<const char*>(r + texture_header_bytes), length);
        const Records uv = records(SectionId::texture_coords);
        t.coords.resize(uv.count);
        const std::byte* p = uv.first;
        for (std::uint64_t k = 0; k < uv.count; ++k, p += uv.stride)
            t.coords[k] = {detail::load_f64(p), detail::load_f64(p + 8)};
    }

    // Where a section's records start and how far apart they are (a newer minor version may
    // write longer records than the ones this runtime knows).
    struct Records {
        const std::byte* first;
        std::uint64_t count;
        std::uint32_t stride;
    };
    Records records(SectionId id) const
    {
        const SectionEntry& e = section(id);
        return {at(e.offset), e.count, e.record_bytes};
    }

    // Copies the whole section into `out` at once when its records are laid out exactly as T in
    // memory (packed little-endian u32s on a little-endian host); false when they must be read
    // one at a time.
    template <class T>
    static bool copy_packed(const Records& r, std::vector<T>& out)
    {
        if constexpr (!detail::host_is_little_endian) return false;
        if (r.stride != sizeof(T)) return false;
        if (r.count != 0) std::memcpy(out.data(), r.first, r.count * sizeof(T));
        return true;
    }

    void read_particles(Asset& a) const
    {
        const Records r = records(SectionId::particles);
        a.positions.resize(r.count);
        a.masses.resize(r.count);
        const std::byte* p = r.first;
        for (std::uint64_t k = 0; k < r.count; ++k, p += r.stride) {
            a.positions[k] = {detail::load_f64(p), detail::load_f64(p + 8)};
            a.masses[k] = detail::load_f64(p + 16);
        }
    }

    static AssetSpring spring_record(const std::byte* p)
    {
        AssetSpring s;
        s.i = detail::load_u32(p);
        s.j = detail::load_u32(p + 4);
        s.kind = static_cast<SpringKind>(std::to_integer<std::uint8_t>(p[8]));
        s.rest_length = detail::load_f64(p + 16);
        s.stiffness = detail::load_f64(p + 24);
        s.damping = detail::load_f64(p + 32);
        s.stretch_stiffness = detail::load_f64(p + 40);
        s.stretch_damping = detail::load_f64(p + 48);
        return s;
    }

    void read_springs(Asset& a) const
    {
        const Records r = records(SectionId::springs);
        a.springs.resize(r.count);
        const std::byte* p = r.first;
        for (std::uint64_t k = 0; k < r.count; ++k, p += r.stride) a.springs[k] = spring_record(p);
    }

    void read_hull(Asset& a) const
    {
        const Records r = records(SectionId::hull);
        a.hull.resize(r.count);
        if (copy_packed(r, a.hull)) return;
        const std::byte* p = r.first;
        for (std::uint64_t k = 0; k < r.count; ++k, p += r.stride) a.hull[k] = detail::load_u32(p);
    }

    // In memory a triangle is three u32 in a row, as in the file.
    static_assert(sizeof(AssetTriangle) == 12 && offsetof(AssetTriangle, b) == 4 &&
                  offsetof(AssetTriangle, c) == 8);

    void read_triangles(Asset& a) const
    {
        const Records r = records(SectionId::triangles);
        a.triangles.resize(r.count);
        if (copy_packed(r, a.triangles)) return;
        const std::byte* p = r.first;
        for (std::uint64_t k = 0; k < r.count; ++k, p += r.stride)
            a.triangles[k] = {detail::load_u32(p), detail::load_u32(p + 4), detail::load_u32(p + 8)};
    }

    std::span<const std::byte> mBytes;
    std::string_view mSource;
    std::uint16_t mMinor = 0;
    std::array<std::optional<SectionEntry>, section_kinds.size()> mSections;
};

} // namespace

namespace detail {

std::vector<std::byte> encode_asset_binary_unchecked(const Asset& asset)
{
    std::vector<std::byte> out;
    LittleEndianWriter w(out);
    w.bytes(magic);
    w.u16(asset_major_version);
    w.u16(asset_minor_version);
    w.u32(0); // CRC, filled in last
    w.u64(0); // file size, filled in last
    std::vector<const SectionKind*> written;
    for (const SectionKind& kind : section_kinds)
        if (writes_section(kind, asset)) written.push_back(&kind);
    w.u32(static_cast<std::uint32_t>(written.size()));
    w.u32(0);
    const std::size_t table_at = w.size();
    w.zeros(written.size() * section_entry_bytes);
    for (std::size_t k = 0; k < written.size(); ++k) {
        const SectionKind& kind = *written[k];
        w.pad_to(section_alignment);
        const std::size_t offset = w.size();
        write_section(w, kind, asset);
        const std::size_t entry = table_at + k * section_entry_bytes;
        for (int c = 0; c < 4; ++c) out[entry + c] = static_cast<std::byte>(kind.tag[c]);
        store_u32(out, entry + 4, record_bytes(kind, asset_minor_version));
        store_u64(out, entry + 8, record_count(kind.id, asset));
        store_u64(out, entry + 16, offset);
    }
    w.pad_to(section_alignment);
    store_u64(out, 16, out.size());
    store_u32(out, crc_offset, crc32(std::span<const std::byte>(out).subspan(checked_from)));
    return out;
}

bool looks_like_binary_asset(std::span<const std::byte> bytes)
{
    return !bytes.empty() && bytes[0] == magic[0];
}

} // namespace detail

std::vector<std::byte> encode_asset_binary(const Asset& asset)
{
    validate_asset(asset, "asset \"" + asset.name + "\"");
    return detail::encode_asset_binary_unchecked(asset);
}

Asset decode_asset_binary(std::span<const std::byte> bytes, std::string_view source)
{
    Asset asset = BinaryReader(bytes, source).read();
    validate_asset(asset, source);
    return asset;
}

} // namespace meko
