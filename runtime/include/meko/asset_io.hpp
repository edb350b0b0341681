#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meko/asset.hpp"

namespace meko {

// Binary format version this runtime writes; it reads any minor version of this major.
inline constexpr std::uint16_t asset_major_version = 1;
inline constexpr std::uint16_t asset_minor_version = 2;

// Limits enforced on load so that a corrupt count cannot request absurd memory.
inline constexpr std::uint32_t max_asset_particles = 1u << 22;
inline constexpr std::uint32_t max_asset_springs = 1u << 24;
inline constexpr std::uint32_t max_asset_triangles = 1u << 23;
inline constexpr std::uint32_t max_asset_text_bytes = 1u << 20;

// On-disk form of an asset.
enum class AssetFormat { binary, json };

// Checks every field of an asset (counts, indices, finite numbers, positive masses and rest
// lengths, known feature flags); throws meko::Error naming `source` and the field.
void validate_asset(const Asset& asset, std::string_view source);

// Encodes an asset as a binary .meko file image (little-endian, CRC32-checked).
std::vector<std::byte> encode_asset_binary(const Asset& asset);
// Decodes and validates a binary .meko image; throws meko::Error naming `source`.
Asset decode_asset_binary(std::span<const std::byte> bytes, std::string_view source);

// Encodes an asset as .meko.json text.
std::string encode_asset_json(const Asset& asset);
// Decodes and validates .meko.json text; throws meko::Error naming `source`.
Asset decode_asset_json(std::string_view text, std::string_view source);

// Reads an asset file in either form (told apart by content, not extension).
Asset read_asset(const std::filesystem::path& path);
// Writes an asset atomically: a failed write leaves any previous file untouched.
void write_asset(const Asset& asset, const std::filesystem::path& path, AssetFormat format);

// The conventional file name suffix: ".meko" or ".meko.json".
const char* asset_extension(AssetFormat format);

// Reads a whole file; throws meko::Error naming the path when it cannot.
std::vector<std::byte> read_file_bytes(const std::filesystem::path& path);
// Writes a file atomically (temporary file in the same folder, flush, rename).
void write_file_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes);
// Writes a text file atomically.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

// CRC-32 (IEEE 802.3, as zlib), used by the binary asset format.
std::uint32_t crc32(std::span<const std::byte> bytes);
// FNV-1a 64-bit hash, used for source hashes.
std::uint64_t fnv1a64(std::span<const std::byte> bytes);

} // namespace meko
