#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/checksum.hpp"

// A file's size bounds what decoding it may allocate (docs/formats.md, "Limits"): every live byte
// allocated in this executable is tracked, and the peak while decoding hostile inputs is compared
// with the stated factor times the input's size. Hostile means built to make the decoder allocate:
// binary sections that all overlap the whole file, JSON of nothing but empty arrays or one-digit
// numbers, nesting a megabyte deep, and a document over the size limit.

namespace {
long live = 0;
long peak = 0;
constexpr std::size_t header = 16; // keeps the block 16-byte aligned
} // namespace

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size)
{
    auto* p = static_cast<unsigned char*>(std::malloc(size + header));
    if (!p) throw std::bad_alloc();
    std::memcpy(p, &size, sizeof size);
    live += static_cast<long>(size);
    peak = std::max(peak, live);
    return p + header;
}
void* operator new[](std::size_t size)
{
    return operator new(size);
}
void operator delete(void* q) noexcept
{
    if (!q) return;
    auto* p = static_cast<unsigned char*>(q) - header;
    std::size_t size = 0;
    std::memcpy(&size, p, sizeof size);
    live -= static_cast<long>(size);
    std::free(p);
}
void operator delete[](void* q) noexcept
{
    operator delete(q);
}
void operator delete(void* q, std::size_t) noexcept
{
    operator delete(q);
}
void operator delete[](void* q, std::size_t) noexcept
{
    operator delete(q);
}
#pragma GCC diagnostic pop

namespace meko {
namespace {

// The factors docs/formats.md states.
constexpr double binary_factor = 5.0;
constexpr double json_factor = 32.0;
constexpr long slack = 1 << 20; // fixed costs: error messages, small tables

// Peak bytes allocated while `decode` runs, above what was live before it.
template <class Decode>
long peak_while(Decode decode)
{
    const long before = live;
    peak = live;
    try {
        decode();
    } catch (const Error&) {
        // refused: fine, what counts is what it took to get there
    }
    return peak - before;
}

void store_u32(std::vector<std::byte>& out, std::size_t at, std::uint32_t v)
{
    for (int b = 0; b < 4; ++b) out[at + b] = static_cast<std::byte>((v >> (8 * b)) & 0xffu);
}

void store_u64(std::vector<std::byte>& out, std::size_t at, std::uint64_t v)
{
    for (int b = 0; b < 8; ++b) out[at + b] = static_cast<std::byte>((v >> (8 * b)) & 0xffu);
}

// A .meko image whose every section claims the whole data area (layout in docs/formats.md): each
// section's records fit in the file, so only overlap can multiply what is allocated.
std::vector<std::byte> overlapping_sections(std::size_t size)
{
    std::vector<std::byte> image =
        encode_asset_binary(read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/square.greedy.meko"));
    const std::uint32_t sections = static_cast<std::uint32_t>(image[24]);
    // Past the original sections (kept: text, info, metrics), data that passes for particles:
    // every double 1.0 (positive masses, finite positions).
    const std::size_t data = (image.size() + 7) / 8 * 8;
    image.resize(size, std::byte{0});
    for (std::size_t at = data; at + 8 <= size; at += 8) store_u64(image, at, 0x3FF0000000000000ull);
    for (std::uint32_t k = 0; k < sections; ++k) {
        const std::size_t entry = 32 + 24 * std::size_t{k};
        const std::string tag(reinterpret_cast<const char*>(&image[entry]), 4);
        if (tag != "PART" && tag != "SPRG" && tag != "HULL" && tag != "TRIS") continue; // one record, or text
        std::uint32_t record = 0;
        std::memcpy(&record, &image[entry + 4], 4);
        store_u64(image, entry + 8, (size - data) / record); // count
        store_u64(image, entry + 16, data);                  // offset
    }
    store_u64(image, 16, size);
    store_u32(image, 12, crc32(std::span<const std::byte>(image).subspan(16)));
    return image;
}

TEST(DecodeAllocation, BinaryAllocatesAtMostFiveTimesItsSize)
{
    const std::size_t size = std::size_t{4} << 20;
    const std::vector<std::byte> hostile = overlapping_sections(size);
    const long used = peak_while([&] { (void)decode_asset_binary(hostile, "hostile.meko"); });
    std::printf("binary: peak %ld bytes for %zu (%.2f x)\n", used, size,
                static_cast<double>(used) / static_cast<double>(size));
    EXPECT_GT(used, static_cast<long>(size / 2)) << "the sections were meant to be decoded";
    EXPECT_LT(used, binary_factor * static_cast<double>(size) + slack) << used << " bytes for " << size;
}

std::string repeated(const std::string& head, const std::string& item, const std::string& tail,
                     std::size_t size)
{
    std::string text = head;
    while (text.size() + item.size() + tail.size() < size) text += item;
    if (text.back() == ',') text.pop_back();
    return text + tail;
}

TEST(DecodeAllocation, JsonAllocatesAtMostThirtyTwoTimesItsSize)
{
    const std::size_t size = std::size_t{1} << 20;
    // Arrays of objects stay at 64 KiB: nlohmann's callback parser (detail::parse_json) scans the
    // enclosing array at every object's end, quadratic in their number (docs/reliability.md).
    const std::size_t objects = std::size_t{64} << 10;
    const std::vector<std::string> hostile{
        repeated("{\"positions\": [", "[],", "]}", size),
        repeated("{\"positions\": [", "0,", "]}", size),
        repeated("{\"name\": \"", "\\u0041", "\"}", size),
        repeated("[", "{},", "]", objects),
        repeated("{\"springs\": [", "{\"i\":0},", "]}", objects),
    };
    for (const std::string& text : hostile) {
        const long used = peak_while([&] { (void)decode_asset_json(text, "hostile.meko.json"); });
        std::printf("json %.12s...: peak %ld bytes for %zu (%.2f x)\n", text.c_str(), used, text.size(),
                    static_cast<double>(used) / static_cast<double>(text.size()));
        EXPECT_LT(used, json_factor * static_cast<double>(text.size()) + slack)
            << used << " bytes for " << text.size() << ": " << text.substr(0, 20);
    }
    // A real asset, for scale.
    const std::string real =
        encode_asset_json(read_asset(std::string(MEKO_SAMPLES_DIR) + "/assets/circle200.greedy.meko"));
    const long used = peak_while([&] { (void)decode_asset_json(real, "circle200.meko.json"); });
    EXPECT_LT(used, json_factor * static_cast<double>(real.size()) + slack);
}

TEST(DecodeAllocation, DeepOrHugeJsonIsRefusedBeforeParsing)
{
    const std::string deep = std::string(1 << 20, '[') + std::string(1 << 20, ']');
    long used = 0;
    try {
        used = peak_while([&] { (void)decode_asset_json(deep, "deep.meko.json"); });
        (void)decode_asset_json(deep, "deep.meko.json");
        ADD_FAILURE() << "deep nesting accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("nested deeper than 32 levels"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("deep.meko.json"), std::string::npos) << e.what();
    }
    EXPECT_LT(used, 1 << 16) << "refused before a document was built";
    // A string holding brackets is not nesting.
    const std::string quoted = "{\"name\": \"" + std::string(100, '[') + "\"}";
    try {
        (void)decode_asset_json(quoted, "quoted.meko.json");
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).find("nested deeper"), std::string::npos) << e.what();
    }
    const std::string huge(std::size_t{257} << 20, ' ');
    used = peak_while([&] { (void)decode_asset_json(huge, "huge.meko.json"); });
    EXPECT_LT(used, 1 << 16);
    try {
        (void)decode_asset_json(huge, "huge.meko.json");
        ADD_FAILURE() << "257 MiB of JSON accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("more than the 256 MiB"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace meko
