#include <array>

#include "asset/little_endian.hpp"
#include "meko/internal/checksum.hpp"

namespace meko {
namespace {

// Slicing-by-16 tables for the reflected CRC-32 of the IEEE polynomial 0x04C11DB7 (0xEDB88320
// reversed). Table 0 is the classic byte-at-a-time table; table s advances a byte's contribution
// past s more zero bytes, so sixteen bytes are folded in with sixteen independent look-ups (the
// values are those of the byte-at-a-time loop; only the work per byte shrinks).
constexpr std::size_t crc32_block_bytes = 16;
using Crc32Tables = std::array<std::array<std::uint32_t, 256>, crc32_block_bytes>;

constexpr Crc32Tables make_crc32_tables()
{
    Crc32Tables tables{};
    for (std::uint32_t n = 0; n < 256; ++n) {
        std::uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        tables[0][n] = c;
    }
    for (std::size_t s = 1; s < tables.size(); ++s)
        for (std::uint32_t n = 0; n < 256; ++n)
            tables[s][n] = (tables[s - 1][n] >> 8) ^ tables[0][tables[s - 1][n] & 0xFFu];
    return tables;
}

constexpr Crc32Tables crc32_tables = make_crc32_tables();

std::uint32_t crc32_byte(std::uint32_t c, std::byte b)
{
    return crc32_tables[0][(c ^ std::to_integer<std::uint32_t>(b)) & 0xFFu] ^ (c >> 8);
}

// The contribution of the four bytes of `word` (lowest byte first) that are followed by
// `after` more bytes of the block.
std::uint32_t crc32_word(std::uint32_t word, std::size_t after)
{
    const auto& t = crc32_tables;
    return t[after + 3][word & 0xFFu] ^ t[after + 2][(word >> 8) & 0xFFu] ^
           t[after + 1][(word >> 16) & 0xFFu] ^ t[after][word >> 24];
}

// Folds the sixteen bytes at p into c. The words are read little-endian whatever the host, so the
// block's first byte is always the lowest byte of the first word.
std::uint32_t crc32_block(std::uint32_t c, const std::byte* p)
{
    return crc32_word(c ^ detail::load_u32(p), 12) ^ crc32_word(detail::load_u32(p + 4), 8) ^
           crc32_word(detail::load_u32(p + 8), 4) ^ crc32_word(detail::load_u32(p + 12), 0);
}

} // namespace

std::uint32_t crc32(std::span<const std::byte> bytes)
{
    std::uint32_t c = 0xFFFFFFFFu;
    const std::byte* p = bytes.data();
    std::size_t left = bytes.size();
    for (; left >= crc32_block_bytes; left -= crc32_block_bytes, p += crc32_block_bytes)
        c = crc32_block(c, p);
    for (; left > 0; --left, ++p) c = crc32_byte(c, *p);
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
