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

// The points of one atomic write, in the order they are passed.
enum class WriteStage {
    before_temporary,  // nothing is created yet
    temporary_growing, // after each chunk (atomic_write_chunk bytes, flushed) written to the temporary
    before_rename,     // the temporary is whole and closed; the old file is still in place
    after_rename,      // the new file is in place
};

// An atomic write writes and flushes its bytes this many at a time.
inline constexpr std::size_t atomic_write_chunk = 4096;

// Where a write is: its stage and how many of its bytes are in the temporary.
struct WriteProgress {
    WriteStage stage;
    std::size_t written;
    std::size_t total;
};

// Called at every stage of every atomic write in the process, from the writing thread. The runtime
// installs none: only programs do (the meko and meko-editor mains, through meko::faults, and the
// tests), so that a fault test can stop a real process at a chosen point of a write. nullptr
// removes it. The bytes written and the system calls made are the same with or without one.
using WriteObserver = void (*)(const WriteProgress& progress);
void set_write_observer(WriteObserver observer);

} // namespace meko
