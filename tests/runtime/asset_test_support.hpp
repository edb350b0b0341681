#pragma once

// Shared by the asset format tests: the golden square asset, an independent re-implementation of
// the documented binary container (to craft malformed and future-version images), and checks.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/checksum.hpp"
#include "meko/internal/file_io.hpp"

namespace meko::format_test {

// The hull source text the golden square was "baked" from; its FNV-1a 64 is the asset's source hash.
inline constexpr std::string_view square_hull_source =
    R"({"format": "meko-hull", "version": 1, "name": "square", "hull": [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]})";

// The asset stored in tests/data/assets/square.meko and square.meko.json.
inline Asset square_asset()
{
    Asset a;
    a.name = "square";
    a.generator = "greedy";
    a.parameters = R"({"max_edge":1.0,"resample":false})";
    a.source_hash = fnv1a64(std::as_bytes(std::span(square_hull_source.data(), square_hull_source.size())));
    a.features = feature::stretch_limit;
    a.positions = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
    a.masses = {0.25, 0.25, 0.25, 0.25};
    for (std::uint32_t k = 0; k < 4; ++k)
        a.springs.push_back({k, (k + 1) % 4, 1.0, 120.0, 1.5, 480.0, 3.0, SpringKind::hull});
    a.springs.push_back({0, 2, std::sqrt(2.0), 60.0, 0.75, 240.0, 1.5, SpringKind::internal});
    a.hull = {0, 1, 2, 3};
    a.triangles = {{0, 1, 2}, {0, 2, 3}};
    a.metrics = {4, 0, 4, 1, 0, 2, 0, 45.0, 90.0, 45.0, 90.0, 45.0, std::sqrt(0.5), 0.05, 0.125, 960.0, 12.0};
    a.model = {150.0, 0.5, 0.25};
    return a;
}

// The golden square with a picture: each corner at the matching corner of a 64 x 32 sprite.
inline Asset textured_square_asset()
{
    Asset a = square_asset();
    a.texture.image = "square.png";
    a.texture.width = 64;
    a.texture.height = 32;
    a.texture.metres_per_pixel = 1.0 / 64.0;
    a.texture.skirt = 0.015625;
    a.texture.coords = {{0.0, 1.0}, {1.0, 1.0}, {1.0, 0.0}, {0.0, 0.0}};
    return a;
}

// A centred n x n grid of particles with hull, internal and external springs and fill triangles.
inline Asset grid_asset(std::uint32_t n)
{
    Asset a;
    a.name = "grid";
    a.generator = "test-grid";
    a.parameters = R"({"n":)" + std::to_string(n) + "}";
    const double half = 0.5 * (n - 1);
    const auto id = [n](std::uint32_t x, std::uint32_t y) { return y * n + x; };
    for (std::uint32_t y = 0; y < n; ++y)
        for (std::uint32_t x = 0; x < n; ++x) {
            a.positions.push_back({x - half, y - half});
            // A checkerboard of masses is point-symmetric, so the centre of mass stays at the origin.
            a.masses.push_back(0.5 + 0.25 * ((x + y) % 2));
        }
    const auto add = [&](std::uint32_t i, std::uint32_t j, SpringKind kind) {
        const Vec2 d = a.positions[i] - a.positions[j];
        a.springs.push_back({i, j, length(d), 100.0 + i, 0.5 * j, 200.0, 1.0, kind});
    };
    for (std::uint32_t y = 0; y < n; ++y)
        for (std::uint32_t x = 0; x < n; ++x) {
            const bool edge_row = y == 0 || y == n - 1, edge_column = x == 0 || x == n - 1;
            if (x + 1 < n) add(id(x, y), id(x + 1, y), edge_row ? SpringKind::hull : SpringKind::internal);
            if (y + 1 < n) add(id(x, y), id(x, y + 1), edge_column ? SpringKind::hull : SpringKind::internal);
            if (x + 1 < n && y + 1 < n) {
                add(id(x, y), id(x + 1, y + 1), SpringKind::internal);
                a.triangles.push_back({id(x, y), id(x + 1, y), id(x + 1, y + 1)});
                a.triangles.push_back({id(x, y), id(x + 1, y + 1), id(x, y + 1)});
            }
            if (x + 2 < n && y == 0) add(id(x, y), id(x + 2, y), SpringKind::external);
        }
    for (std::uint32_t x = 0; x + 1 < n; ++x) a.hull.push_back(id(x, 0));
    for (std::uint32_t y = 0; y + 1 < n; ++y) a.hull.push_back(id(n - 1, y));
    for (std::uint32_t x = n - 1; x > 0; --x) a.hull.push_back(id(x, n - 1));
    for (std::uint32_t y = n - 1; y > 0; --y) a.hull.push_back(id(0, y));
    a.metrics.hull_particles = static_cast<std::uint32_t>(a.hull.size());
    a.metrics.stable_dt = 0.01;
    return a;
}

// Every field compared exactly (doubles bit for bit through ==).
inline void expect_same_asset(const Asset& a, const Asset& b)
{
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.generator, b.generator);
    EXPECT_EQ(a.parameters, b.parameters);
    EXPECT_EQ(a.source_hash, b.source_hash);
    EXPECT_EQ(a.features, b.features);
    EXPECT_EQ(a.model.pressure, b.model.pressure);
    EXPECT_EQ(a.model.shape_stiffness, b.model.shape_stiffness);
    EXPECT_EQ(a.model.shape_linear, b.model.shape_linear);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (std::size_t k = 0; k < a.positions.size(); ++k) {
        EXPECT_EQ(a.positions[k], b.positions[k]) << "particle " << k;
        EXPECT_EQ(a.masses[k], b.masses[k]) << "particle " << k;
    }
    ASSERT_EQ(a.springs.size(), b.springs.size());
    for (std::size_t k = 0; k < a.springs.size(); ++k) {
        const AssetSpring &s = a.springs[k], &t = b.springs[k];
        EXPECT_TRUE(s.i == t.i && s.j == t.j && s.rest_length == t.rest_length &&
                    s.stiffness == t.stiffness && s.damping == t.damping &&
                    s.stretch_stiffness == t.stretch_stiffness && s.stretch_damping == t.stretch_damping &&
                    s.kind == t.kind)
            << "spring " << k;
    }
    EXPECT_EQ(a.hull, b.hull);
    EXPECT_EQ(a.texture, b.texture);
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    for (std::size_t k = 0; k < a.triangles.size(); ++k)
        EXPECT_TRUE(a.triangles[k].a == b.triangles[k].a && a.triangles[k].b == b.triangles[k].b &&
                    a.triangles[k].c == b.triangles[k].c)
            << "triangle " << k;
    const QualityMetrics &m = a.metrics, &n = b.metrics;
    EXPECT_TRUE(m.hull_particles == n.hull_particles && m.added_particles == n.added_particles &&
                m.hull_springs == n.hull_springs && m.internal_springs == n.internal_springs &&
                m.external_springs == n.external_springs && m.triangles == n.triangles &&
                m.floppy_modes == n.floppy_modes && m.min_spring_angle_deg == n.min_spring_angle_deg &&
                m.max_spring_angle_deg == n.max_spring_angle_deg &&
                m.min_triangle_angle_deg == n.min_triangle_angle_deg &&
                m.max_triangle_angle_deg == n.max_triangle_angle_deg &&
                m.p5_min_angle_deg == n.p5_min_angle_deg && m.worst_radius_edge == n.worst_radius_edge &&
                m.stable_dt == n.stable_dt && m.critical_omega2 == n.critical_omega2 &&
                m.critical_damping == n.critical_damping && m.build_ms == n.build_ms);
}

// Runs `f`, which must throw meko::Error; returns it for further checks (fails the test if not).
inline Error expect_error(const std::function<void()>& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e;
    }
    ADD_FAILURE() << "expected meko::Error";
    return Error("", "", "no error");
}

// Little-endian helpers written independently of the runtime's.
inline std::uint64_t get_le(const std::vector<std::byte>& b, std::size_t at, int width)
{
    std::uint64_t v = 0;
    for (int k = 0; k < width; ++k) v |= std::uint64_t(std::to_integer<unsigned>(b[at + k])) << (8 * k);
    return v;
}
inline void put_le(std::vector<std::byte>& b, std::size_t at, std::uint64_t v, int width)
{
    for (int k = 0; k < width; ++k) b[at + k] = std::byte(static_cast<unsigned char>(v >> (8 * k)));
}
inline void put_f64(std::vector<std::byte>& b, std::size_t at, double v)
{
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    put_le(b, at, bits, 8);
}

// Recomputes the CRC of a patched image, so that the check under test is the one after the CRC.
inline void reseal(std::vector<std::byte>& image)
{
    const std::span<const std::byte> checked = std::span<const std::byte>(image).subspan(16);
    put_le(image, 12, crc32(checked), 4);
}

// One section of the documented container: a tag, record size, record count and payload bytes.
struct Section {
    std::string tag;
    std::uint32_t record_bytes = 0;
    std::uint64_t count = 0;
    std::vector<std::byte> payload;
};

// Splits an image into its sections (documented layout: 32-byte header, 24-byte table entries).
inline std::vector<Section> split_sections(const std::vector<std::byte>& image)
{
    std::vector<Section> sections;
    const std::uint64_t n = get_le(image, 24, 4);
    for (std::uint64_t k = 0; k < n; ++k) {
        const std::size_t e = 32 + 24 * k;
        Section s;
        for (int c = 0; c < 4; ++c) s.tag += static_cast<char>(image[e + c]);
        s.record_bytes = static_cast<std::uint32_t>(get_le(image, e + 4, 4));
        s.count = get_le(image, e + 8, 8);
        const std::uint64_t offset = get_le(image, e + 16, 8);
        s.payload.assign(image.begin() + offset, image.begin() + offset + s.count * s.record_bytes);
        sections.push_back(std::move(s));
    }
    return sections;
}

// Lays sections out as the documentation describes (8-byte aligned, zero padded) and seals the CRC.
inline std::vector<std::byte> build_image(std::uint16_t major, std::uint16_t minor,
                                          const std::vector<Section>& sections)
{
    static const unsigned char magic[8] = {0x89, 'M', 'E', 'K', 'O', 0x0D, 0x0A, 0x1A};
    std::vector<std::byte> image(32 + 24 * sections.size());
    for (int k = 0; k < 8; ++k) image[k] = std::byte(magic[k]);
    put_le(image, 8, major, 2);
    put_le(image, 10, minor, 2);
    put_le(image, 24, sections.size(), 4);
    for (std::size_t k = 0; k < sections.size(); ++k) {
        while (image.size() % 8) image.push_back(std::byte{0});
        const std::size_t e = 32 + 24 * k;
        for (int c = 0; c < 4; ++c) image[e + c] = std::byte(static_cast<unsigned char>(sections[k].tag[c]));
        put_le(image, e + 4, sections[k].record_bytes, 4);
        put_le(image, e + 8, sections[k].count, 8);
        put_le(image, e + 16, image.size(), 8);
        image.insert(image.end(), sections[k].payload.begin(), sections[k].payload.end());
    }
    while (image.size() % 8) image.push_back(std::byte{0});
    put_le(image, 16, image.size(), 8);
    reseal(image);
    return image;
}

// Byte offset of the payload of the section tagged `tag`.
inline std::size_t section_offset(const std::vector<std::byte>& image, const std::string& tag)
{
    const std::uint64_t n = get_le(image, 24, 4);
    for (std::uint64_t k = 0; k < n; ++k) {
        const std::size_t e = 32 + 24 * k;
        if (std::memcmp(&image[e], tag.data(), 4) == 0) return get_le(image, e + 16, 8);
    }
    ADD_FAILURE() << "no section " << tag;
    return 0;
}

// Path of a file under tests/data.
inline std::filesystem::path data_path(const std::string& relative)
{
    return std::filesystem::path(MEKO_TEST_DATA_DIR) / relative;
}

// Reads a whole text file.
inline std::string read_text(const std::filesystem::path& path)
{
    const std::vector<std::byte> bytes = read_file_bytes(path);
    return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

} // namespace meko::format_test
