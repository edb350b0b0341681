#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "meko/raster/image.hpp"

namespace meko::raster {

// Encodes an image as PNG bytes (8-bit RGB when every pixel is opaque, RGBA otherwise; zlib
// deflate, per-row adaptive filters).
std::vector<std::byte> encode_png(const Image& image);
// Decodes an 8-bit non-interlaced grey, RGB or RGBA PNG; throws meko::Error naming `source`.
Image decode_png(std::span<const std::byte> bytes, std::string_view source);

// Writes an image as a PNG file atomically (a failed write leaves any previous file untouched).
void write_png(const std::filesystem::path& path, const Image& image);
// Reads a PNG file; throws meko::Error naming the path.
Image read_png(const std::filesystem::path& path);

} // namespace meko::raster
