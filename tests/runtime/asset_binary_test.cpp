// The binary .meko form: round trips, the documented container, and every malformed case.
#include <gtest/gtest.h>

#include <bit>

#include <random>
#include <set>

#include "asset_test_support.hpp"

#include "meko/internal/checksum.hpp"

namespace meko::format_test {
namespace {

std::span<const std::byte> bytes_of(std::string_view s)
{
    return std::as_bytes(std::span(s.data(), s.size()));
}

TEST(Checksum, Crc32MatchesTheStandardCheckValues)
{
    // Check values of CRC-32/ISO-HDLC (zlib's crc32), from the CRC catalogue.
    EXPECT_EQ(crc32(bytes_of("")), 0x00000000u);
    EXPECT_EQ(crc32(bytes_of("123456789")), 0xCBF43926u);
    EXPECT_EQ(crc32(bytes_of("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

// CRC-32 one bit at a time, straight from its definition (reflected polynomial 0xEDB88320).
std::uint32_t crc32_bitwise(std::span<const std::byte> bytes)
{
    std::uint32_t c = 0xFFFFFFFFu;
    for (const std::byte b : bytes) {
        c ^= std::to_integer<std::uint32_t>(b);
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
}

TEST(Checksum, Crc32AgreesWithTheBitwiseDefinitionAtEveryLengthAndAlignment)
{
    // crc32 folds in whole blocks of bytes and then the rest one by one: every split of a buffer
    // into blocks and a tail, from every start address, gives the definition's value.
    std::mt19937 random(7);
    std::vector<std::byte> data(4096 + 100);
    for (std::byte& b : data) b = std::byte(static_cast<unsigned char>(random()));
    const std::span<const std::byte> all(data);
    for (std::size_t start = 0; start < 16; ++start)
        for (std::size_t n = 0; n <= 100; ++n)
            EXPECT_EQ(crc32(all.subspan(start, n)), crc32_bitwise(all.subspan(start, n)))
                << start << ", " << n;
    EXPECT_EQ(crc32(all), crc32_bitwise(all));
}

TEST(Checksum, Fnv1a64MatchesTheReferenceValues)
{
    // Values from the FNV reference test suite.
    EXPECT_EQ(fnv1a64(bytes_of("")), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64(bytes_of("a")), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(fnv1a64(bytes_of("foobar")), 0x85944171f73967e8ull);
}

TEST(AssetBinary, RoundTripsTheSquare)
{
    const Asset square = square_asset();
    expect_same_asset(decode_asset_binary(encode_asset_binary(square), "square"), square);
}

TEST(AssetBinary, RoundTripsAGridWithEveryKindOfSpring)
{
    const Asset grid = grid_asset(9);
    const std::vector<std::byte> image = encode_asset_binary(grid);
    expect_same_asset(decode_asset_binary(image, "grid"), grid);
    // binary -> struct -> json -> struct -> binary gives the same bytes.
    const Asset through_json =
        decode_asset_json(encode_asset_json(decode_asset_binary(image, "grid")), "grid");
    EXPECT_EQ(encode_asset_binary(through_json), image);
}

TEST(AssetBinary, IsLittleEndianWithTheDocumentedHeader)
{
    const std::vector<std::byte> image = encode_asset_binary(square_asset());
    EXPECT_EQ(get_le(image, 8, 2), asset_major_version);
    EXPECT_EQ(get_le(image, 10, 2), asset_minor_version);
    EXPECT_EQ(get_le(image, 16, 8), image.size());
    EXPECT_EQ(get_le(image, 24, 4), 8u);
    // The first particle's x, -0.5, is 0xBFE0000000000000 stored low byte first.
    EXPECT_EQ(get_le(image, section_offset(image, "PART"), 8), 0xBFE0000000000000ull);
    // The image rebuilt from its own sections by the test's independent layout is identical.
    EXPECT_EQ(build_image(1, asset_minor_version, split_sections(image)), image);
}

TEST(AssetBinary, RejectsEveryTruncation)
{
    const std::vector<std::byte> image = encode_asset_binary(square_asset());
    for (std::size_t n = 0; n < image.size(); ++n) {
        const std::span<const std::byte> cut(image.data(), n);
        const Error e = expect_error([&] { decode_asset_binary(cut, "cut.meko"); });
        EXPECT_EQ(e.problem().rfind("truncated", 0), 0u) << n << " bytes: " << e.what();
        EXPECT_EQ(e.source(), "cut.meko");
    }
}

TEST(AssetBinary, RejectsWrongMagic)
{
    std::vector<std::byte> image = encode_asset_binary(square_asset());
    image[1] = std::byte{'X'};
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(image, "a.meko"); }).what(),
                 "a.meko: not a meko asset (wrong magic bytes)");
    const std::string text = "PK\x03\x04 a zip file";
    EXPECT_EQ(expect_error([&] { decode_asset_binary(bytes_of(text), "b.meko"); }).problem(),
              "not a meko asset (wrong magic bytes)");
}

TEST(AssetBinary, RejectsAnUnknownMajorVersion)
{
    std::vector<std::byte> image = encode_asset_binary(square_asset());
    put_le(image, 8, 2, 2);
    reseal(image);
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(image, "a.meko"); }).what(),
                 "a.meko: version: unsupported major version 2.3 (this runtime reads 1.x)");
}

TEST(AssetBinary, AcceptsANewerMinorVersionWithExtraSectionsAndLongerRecords)
{
    const Asset square = square_asset();
    std::vector<Section> sections = split_sections(encode_asset_binary(square));
    // A future writer appends 8 bytes to every spring record and adds a section we do not know.
    for (Section& s : sections)
        if (s.tag == "SPRG") {
            std::vector<std::byte> longer;
            for (std::uint64_t k = 0; k < s.count; ++k) {
                longer.insert(longer.end(), s.payload.begin() + k * 56, s.payload.begin() + (k + 1) * 56);
                longer.insert(longer.end(), 8, std::byte{0x5A});
            }
            s.payload = longer;
            s.record_bytes = 64;
        }
    sections.push_back({"XTRA", 1, 3, {std::byte{1}, std::byte{2}, std::byte{3}}});
    const auto future = static_cast<std::uint16_t>(asset_minor_version + 1);
    expect_same_asset(decode_asset_binary(build_image(1, future, sections), "future.meko"), square);
    // The same image claiming to be this version is rejected: then those are errors, not extensions.
    EXPECT_EQ(expect_error([&] {
                  decode_asset_binary(build_image(1, asset_minor_version, sections), "a.meko");
              }).problem(),
              "record size 64 bytes, expected 56");
}

TEST(AssetBinary, ReadsVersion1_0WhoseMetricsLackTheCriticalMode)
{
    Asset square = square_asset();
    square.metrics.critical_omega2 = 4.0e4;
    square.metrics.critical_damping = 30.0;
    std::vector<Section> sections = split_sections(encode_asset_binary(square));
    for (Section& s : sections)
        if (s.tag == "QUAL") { // version 1.0 wrote 96 bytes: no critical mode
            s.payload.resize(96);
            s.record_bytes = 96;
        }
    Asset expected = square;
    expected.metrics.critical_omega2 = expected.metrics.critical_damping = 0.0;
    expect_same_asset(decode_asset_binary(build_image(1, 0, sections), "old.meko"), expected);
    // A 1.2 file must carry the whole record.
    EXPECT_EQ(expect_error([&] { decode_asset_binary(build_image(1, 2, sections), "a.meko"); }).problem(),
              "record size 96 bytes, expected 112");
}

TEST(AssetBinary, CarriesTheBodyModelAndReadsVersion1_1WithoutIt)
{
    Asset square = square_asset();
    square.model = {250.0, 0.4, 0.25};
    const std::vector<std::byte> image = encode_asset_binary(square);
    expect_same_asset(decode_asset_binary(image, "square"), square);
    EXPECT_EQ(decode_asset_binary(image, "square").model.shape_linear, 0.25);
    // The BODY record: pressure, shape_stiffness, shape_linear, then a reserved zero, as f64.
    const std::size_t body = section_offset(image, "BODY");
    EXPECT_EQ(get_le(image, body, 8), std::bit_cast<std::uint64_t>(250.0));
    EXPECT_EQ(get_le(image, body + 24, 8), 0u);
    // Version 1.1 had no BODY section: plain springs.
    std::vector<Section> sections = split_sections(image);
    sections.pop_back();
    const Asset old = decode_asset_binary(build_image(1, 1, sections), "old.meko");
    EXPECT_EQ(old.model.pressure, 0.0);
    EXPECT_EQ(old.model.shape_stiffness, 0.0);
    // From 1.2 on it is required.
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(build_image(1, 2, sections), "a.meko"); }).what(),
                 "a.meko: section BODY: missing");
}

TEST(AssetBinary, CarriesATextureInTwoSectionsThatAnUntexturedAssetLacks)
{
    const Asset textured = textured_square_asset();
    const std::vector<std::byte> image = encode_asset_binary(textured);
    expect_same_asset(decode_asset_binary(image, "square"), textured);
    // TXTR: width, height, metres per pixel, skirt, the path's length and bytes; TXUV: (u, v) per particle as
    // f64.
    const std::size_t txtr = section_offset(image, "TXTR");
    EXPECT_EQ(get_le(image, txtr, 4), 64u);
    EXPECT_EQ(get_le(image, txtr + 4, 4), 32u);
    EXPECT_EQ(get_le(image, txtr + 8, 8), std::bit_cast<std::uint64_t>(1.0 / 64.0));
    EXPECT_EQ(get_le(image, txtr + 16, 8), std::bit_cast<std::uint64_t>(0.015625));
    EXPECT_EQ(get_le(image, txtr + 24, 4), 10u);
    EXPECT_EQ(get_le(image, section_offset(image, "TXUV") + 16, 8), std::bit_cast<std::uint64_t>(1.0));
    // An untextured asset writes neither: its file is what it was before textures existed, but for
    // the minor version in the header.
    std::set<std::string> tags;
    for (const Section& s : split_sections(encode_asset_binary(square_asset()))) tags.insert(s.tag);
    EXPECT_EQ(tags.count("TXTR") + tags.count("TXUV"), 0u);
}

TEST(AssetBinary, RefusesHalfATexture)
{
    std::vector<Section> sections = split_sections(encode_asset_binary(textured_square_asset()));
    std::vector<Section> without_coords;
    for (const Section& s : sections)
        if (s.tag != "TXUV") without_coords.push_back(s);
    EXPECT_STREQ(expect_error([&] {
                     decode_asset_binary(build_image(1, asset_minor_version, without_coords), "a.meko");
                 }).what(),
                 "a.meko: section TXUV: missing (a textured asset has both TXTR and TXUV)");
    // Coordinates for three of the four particles.
    Asset short_coords = textured_square_asset();
    short_coords.texture.coords.pop_back();
    EXPECT_EQ(expect_error([&] { encode_asset_binary(short_coords); }).problem(),
              "3 coordinates for 4 particles");
    Asset absolute = textured_square_asset();
    absolute.texture.image = "/home/me/square.png";
    EXPECT_EQ(expect_error([&] { encode_asset_binary(absolute); }).field(), "texture.image");
    Asset stray = square_asset();
    stray.texture.width = 3;
    EXPECT_EQ(expect_error([&] { encode_asset_binary(stray); }).problem(),
              "is empty, but the texture has coordinates, a size, a pixel size or a skirt");
}

TEST(AssetBinary, ReadsTheVersion1_2GoldenSquare)
{
    // Committed before textures: still loads, untextured.
    const Asset old = read_asset(data_path("assets/square-1.2.meko"));
    expect_same_asset(old, square_asset());
}

TEST(AssetBinary, ReadsLongerRecordsOfEverySectionFromANewerMinorVersion)
{
    // Records exactly as this runtime writes them are copied a section at a time; longer ones
    // (fields appended by a newer minor version) are read one record at a time. Both give the same.
    const Asset grid = grid_asset(6);
    std::vector<Section> sections = split_sections(encode_asset_binary(grid));
    for (Section& s : sections) {
        if (s.tag == "TEXT") continue; // bytes, not records
        std::vector<std::byte> longer;
        for (std::uint64_t k = 0; k < s.count; ++k) {
            const auto record = s.payload.begin() + static_cast<std::ptrdiff_t>(k * s.record_bytes);
            longer.insert(longer.end(), record, record + s.record_bytes);
            longer.insert(longer.end(), 4, std::byte{0xA5});
        }
        s.payload = longer;
        s.record_bytes += 4;
    }
    expect_same_asset(decode_asset_binary(build_image(1, asset_minor_version + 1, sections), "future.meko"),
                      grid);
}

TEST(AssetBinary, RejectsABadChecksum)
{
    std::vector<std::byte> image = encode_asset_binary(square_asset());
    image[section_offset(image, "PART") + 3] ^= std::byte{0x10};
    const Error e = expect_error([&] { decode_asset_binary(image, "a.meko"); });
    EXPECT_EQ(e.field(), "crc32");
    EXPECT_EQ(e.problem().rfind("checksum mismatch (stored 0x", 0), 0u) << e.what();
}

TEST(AssetBinary, RejectsTrailingBytes)
{
    std::vector<std::byte> image = encode_asset_binary(square_asset());
    image.push_back(std::byte{0});
    EXPECT_EQ(expect_error([&] { decode_asset_binary(image, "a.meko"); }).problem(),
              "1 unexpected bytes after the end of the asset (864 bytes)");
}

// Patches the count of section `tag` (table entry k) and reseals the CRC.
std::vector<std::byte> with_count(std::vector<std::byte> image, const std::string& tag, std::uint64_t count)
{
    for (std::size_t k = 0; k < get_le(image, 24, 4); ++k)
        if (std::memcmp(&image[32 + 24 * k], tag.data(), 4) == 0) put_le(image, 32 + 24 * k + 8, count, 8);
    reseal(image);
    return image;
}

TEST(AssetBinary, RejectsAbsurdCountsBeforeAllocating)
{
    const std::vector<std::byte> image = encode_asset_binary(square_asset());
    EXPECT_STREQ(
        expect_error([&] { decode_asset_binary(with_count(image, "PART", 1ull << 40), "a.meko"); }).what(),
        "a.meko: particles: count 1099511627776 exceeds the limit 4194304");
    EXPECT_STREQ(
        expect_error([&] { decode_asset_binary(with_count(image, "SPRG", ~0ull), "a.meko"); }).what(),
        "a.meko: springs: count 18446744073709551615 exceeds the limit 16777216");
    EXPECT_EQ(
        expect_error([&] { decode_asset_binary(with_count(image, "TRIS", 1u << 24), "a.meko"); }).field(),
        "triangles");
    // Within the limit but more than the file holds.
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(with_count(image, "HULL", 1000), "a.meko"); }).what(),
                 "a.meko: section HULL: 1000 records of 4 bytes extend past the end of the file");
    std::vector<std::byte> many_sections = image;
    put_le(many_sections, 24, 0xFFFFFFFFu, 4);
    reseal(many_sections);
    EXPECT_EQ(expect_error([&] { decode_asset_binary(many_sections, "a.meko"); }).problem(),
              "4294967295 section table entries do not fit in the file");
}

TEST(AssetBinary, RejectsMissingDuplicateAndUnknownSections)
{
    const std::vector<Section> sections = split_sections(encode_asset_binary(square_asset()));
    std::vector<Section> missing = sections;
    missing.erase(missing.begin() + 6);
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(build_image(1, 2, missing), "a.meko"); }).what(),
                 "a.meko: section TRIS: missing");
    std::vector<Section> twice = sections;
    twice.push_back(sections[3]);
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(build_image(1, 2, twice), "a.meko"); }).what(),
                 "a.meko: section PART: appears twice");
    std::vector<Section> unknown = sections;
    unknown.push_back({"XTRA", 1, 1, {std::byte{7}}});
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(build_image(1, 2, unknown), "a.meko"); }).what(),
                 "a.meko: sections[8]: unknown section 'XTRA'");
    std::vector<Section> short_records = sections;
    short_records[4].record_bytes = 40;
    short_records[4].count = 5;
    short_records[4].payload.resize(200);
    EXPECT_STREQ(
        expect_error([&] { decode_asset_binary(build_image(1, 2, short_records), "a.meko"); }).what(),
        "a.meko: section SPRG: record size 40 bytes, expected 56");
    std::vector<Section> two_infos = sections;
    two_infos[1].count = 2;
    two_infos[1].payload.resize(32);
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(build_image(1, 2, two_infos), "a.meko"); }).what(),
                 "a.meko: section INFO: must hold exactly one record");
}

TEST(AssetBinary, RejectsBadStrings)
{
    const std::vector<std::byte> image = encode_asset_binary(square_asset());
    const std::size_t text = section_offset(image, "TEXT");
    std::vector<std::byte> long_name = image;
    put_le(long_name, text, max_asset_text_bytes + 1, 4);
    reseal(long_name);
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(long_name, "a.meko"); }).what(),
                 "a.meko: name: length 1048577 exceeds the limit 1048576");
    std::vector<std::byte> past_end = image;
    put_le(past_end, text + 4 + 6, 1000, 4); // the generator's length
    reseal(past_end);
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(past_end, "a.meko"); }).what(),
                 "a.meko: generator: 1000 bytes extend past the end of the text section");
    std::vector<std::byte> bad_utf8 = image;
    bad_utf8[text + 4] = std::byte{0xFF};
    reseal(bad_utf8);
    EXPECT_STREQ(expect_error([&] { decode_asset_binary(bad_utf8, "a.meko"); }).what(),
                 "a.meko: name: not valid UTF-8");
}

TEST(AssetBinary, RejectsBadValuesNamingTheRecord)
{
    const std::vector<std::byte> image = encode_asset_binary(square_asset());
    const std::size_t part = section_offset(image, "PART"), sprg = section_offset(image, "SPRG");
    const auto patched = [&](const std::function<void(std::vector<std::byte>&)>& patch) {
        std::vector<std::byte> copy = image;
        patch(copy);
        reseal(copy);
        return expect_error([&] { decode_asset_binary(copy, "a.meko"); });
    };
    EXPECT_STREQ(patched([&](auto& b) { put_le(b, sprg + 56 + 4, 99, 4); }).what(),
                 "a.meko: springs[1].j: particle index 99 out of range (4 particles)");
    EXPECT_STREQ(patched([&](auto& b) { put_f64(b, part + 24 + 8, std::nan("")); }).what(),
                 "a.meko: particles[1].position[1]: not a finite number (nan)");
    EXPECT_STREQ(patched([&](auto& b) { put_f64(b, part + 48 + 16, -0.25); }).what(),
                 "a.meko: particles[2].mass: must be positive, got -0.25");
    EXPECT_STREQ(patched([&](auto& b) { put_f64(b, sprg + 3 * 56 + 16, 0.0); }).what(),
                 "a.meko: springs[3].rest_length: must be positive, got 0");
    EXPECT_STREQ(patched([&](auto& b) { b[sprg + 2 * 56 + 8] = std::byte{9}; }).what(),
                 "a.meko: springs[2].kind: unknown spring kind 9");
    EXPECT_STREQ(patched([&](auto& b) { put_le(b, section_offset(b, "INFO") + 8, 0x6, 4); }).what(),
                 "a.meko: features: unknown feature flags 0x00000006 (from a newer meko?)");
    EXPECT_STREQ(patched([&](auto& b) { put_le(b, section_offset(b, "HULL") + 8, 0, 4); }).what(),
                 "a.meko: hull[2]: particle 0 appears twice in the hull loop");
    EXPECT_STREQ(patched([&](auto& b) { put_le(b, section_offset(b, "TRIS") + 12 + 8, 4, 4); }).what(),
                 "a.meko: triangles[1][2]: particle index 4 out of range (4 particles)");
}

// Decoding arbitrary bytes either gives an asset that passes validation or throws meko::Error.
void expect_valid_or_error(std::span<const std::byte> bytes, std::set<std::string>& problems)
{
    try {
        const Asset a = decode_asset_binary(bytes, "fuzz");
        validate_asset(a, "fuzz");
        problems.insert("(decoded)");
    } catch (const Error& e) {
        problems.insert(e.problem().substr(0, 20));
    }
}

TEST(AssetBinary, SurvivesRandomCorruption)
{
    const std::vector<std::byte> image = encode_asset_binary(grid_asset(3));
    std::mt19937 random(20261213);
    std::uniform_int_distribution<std::size_t> position(0, image.size() - 1);
    std::uniform_int_distribution<int> value(0, 255);
    std::set<std::string> problems;
    for (int round = 0; round < 3000; ++round) {
        std::vector<std::byte> bytes = image;
        const int flips = 1 + round % 4;
        for (int k = 0; k < flips; ++k)
            bytes[position(random)] = std::byte(static_cast<unsigned char>(value(random)));
        // Resealing most of the time gets past the CRC, so the checks after it see the damage.
        if (round % 5 != 0) reseal(bytes);
        if (round % 7 == 0) bytes.resize(position(random));
        expect_valid_or_error(bytes, problems);
    }
    // The corruption reached many different checks, not just the first one.
    EXPECT_GE(problems.size(), 8u);
}

} // namespace
} // namespace meko::format_test
