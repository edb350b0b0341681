#pragma once

// Checksums of byte ranges. Internal: not installed.

#include <cstddef>
#include <cstdint>
#include <span>

namespace meko {

// CRC-32 (IEEE 802.3, as zlib), used by the binary asset format.
std::uint32_t crc32(std::span<const std::byte> bytes);
// FNV-1a 64-bit hash, used for source hashes.
std::uint64_t fnv1a64(std::span<const std::byte> bytes);

} // namespace meko
