#pragma once

// Helpers shared by the libFuzzer targets: turning fuzz bytes into inputs and failing loudly.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string_view>
#include <vector>

#include "meko/asset.hpp"
#include "meko/internal/checksum.hpp"

namespace meko::fuzz {

// A property the target checks failed: print it and abort, so libFuzzer (and the replay) report a
// crash with this input.
[[noreturn]] inline void fail(const char* what)
{
    std::fprintf(stderr, "fuzz property violated: %s\n", what);
    std::abort();
}

inline void check(bool ok, const char* what)
{
    if (!ok) fail(what);
}

inline std::span<const std::byte> as_bytes(const std::uint8_t* data, std::size_t size)
{
    return {reinterpret_cast<const std::byte*>(data), size};
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size)
{
    return {reinterpret_cast<const char*>(data), size};
}

// The binary format's CRC-32 (at byte 12, over bytes 16..end) made to match the bytes, so that a
// mutation reaches the section parser instead of stopping at the checksum. Layout from
// docs/formats.md.
inline std::vector<std::byte> with_valid_crc(std::span<const std::byte> bytes)
{
    std::vector<std::byte> fixed(bytes.begin(), bytes.end());
    constexpr std::size_t crc_offset = 12;
    constexpr std::size_t checked_from = 16;
    if (fixed.size() < checked_from) return fixed;
    const std::uint32_t crc = crc32(std::span<const std::byte>(fixed).subspan(checked_from));
    for (std::size_t b = 0; b < 4; ++b)
        fixed[crc_offset + b] = static_cast<std::byte>((crc >> (8 * b)) & 0xffu);
    return fixed;
}

} // namespace meko::fuzz
