#pragma once

// Whole-file reads and atomic writes, for the runtime's asset and scene files and for the layers
// above it (meshgen's hull files, raster's PNGs, the editor's projects). Internal: not installed.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace meko {

// Reads a whole file; throws meko::Error naming the path when it cannot.
std::vector<std::byte> read_file_bytes(const std::filesystem::path& path);
// Writes a file atomically (temporary file in the same folder, flush, rename): a failed write
// leaves any previous file untouched and no temporary behind.
void write_file_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes);
// Writes a text file atomically.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

} // namespace meko
