#include <array>

#include "meko/asset_io.hpp"

namespace meko {
namespace {

// Reflected CRC-32 table for the IEEE polynomial 0x04C11DB7 (0xEDB88320 reversed).
constexpr std::array<std::uint32_t, 256> make_crc32_table()
{
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t n = 0; n < 256; ++n) {
        std::uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        table[n] = c;
    }
    return table;
}

constexpr std::array<std::uint32_t, 256> crc32_table = make_crc32_table();

} // namespace

std::uint32_t crc32(std::span<const std::byte> bytes)
{
    std::uint32_t c = 0xFFFFFFFFu;
    for (const std::byte b : bytes)
        c = crc32_table[(c ^ std::to_integer<std::uint32_t>(b)) & 0xFFu] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

std::uint64_t fnv1a64(std::span<const std::byte> bytes)
{
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const std::byte b : bytes) {
        h ^= std::to_integer<std::uint64_t>(b);
        h *= 0x100000001b3ull;
    }
    return h;
}

} // namespace meko
