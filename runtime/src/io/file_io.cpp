#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <system_error>

#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"

namespace meko {
namespace {

std::string errno_text(int code)
{
    return std::generic_category().message(code);
}

// Closes a C stream on every path out of a scope.
struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

// A hidden name beside `path`, unique per call: the target's name (shortened so the temporary name
// stays within NAME_MAX) plus a random suffix.
std::filesystem::path temporary_beside(const std::filesystem::path& path)
{
    static std::atomic<std::uint64_t> counter{0};
    static const std::uint64_t seed = [] {
        std::random_device device;
        return (std::uint64_t{device()} << 32) ^ device();
    }();
    const std::uint64_t salt = seed ^ (counter.fetch_add(1) * 0x9E3779B97F4A7C15ull);
    char suffix[24];
    std::snprintf(suffix, sizeof suffix, ".%016llx.tmp", static_cast<unsigned long long>(salt));
    std::string stem = path.filename().string().substr(0, 100);
    return path.parent_path() / ("." + stem + suffix);
}

// Opens a new temporary file beside `path`, never reusing an existing name.
std::pair<FileHandle, std::filesystem::path> create_temporary(const std::filesystem::path& path)
{
    int last_error = 0;
    for (int attempt = 0; attempt < 16; ++attempt) {
        std::filesystem::path temporary = temporary_beside(path);
        errno = 0;
        // "x": fail rather than reuse a file someone else created under the same name.
        FileHandle file(std::fopen(temporary.c_str(), "wbx"));
        if (file) return {std::move(file), std::move(temporary)};
        last_error = errno;
        if (last_error != EEXIST) break;
    }
    throw Error(path.string(), "", "cannot create a temporary file beside it: " + errno_text(last_error));
}

// The observer of every atomic write in the process: nobody unless a program installs one.
std::atomic<WriteObserver> write_observer{nullptr};

void observe(WriteStage stage, std::size_t written, std::size_t total)
{
    if (const WriteObserver observer = write_observer.load(std::memory_order_relaxed))
        observer(WriteProgress{stage, written, total});
}

} // namespace

void set_write_observer(WriteObserver observer)
{
    write_observer.store(observer);
}

std::vector<std::byte> read_file_bytes(const std::filesystem::path& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw Error(path.string(), "", "is a directory, not a file");
    errno = 0;
    FileHandle file(std::fopen(path.c_str(), "rb"));
    if (!file) throw Error(path.string(), "", "cannot open: " + errno_text(errno));
    std::vector<std::byte> bytes;
    std::byte chunk[65536];
    for (;;) {
        const std::size_t got = std::fread(chunk, 1, sizeof chunk, file.get());
        bytes.insert(bytes.end(), chunk, chunk + got);
        if (got < sizeof chunk) break;
    }
    if (std::ferror(file.get())) throw Error(path.string(), "", "cannot read: " + errno_text(errno));
    return bytes;
}

void write_file_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes)
{
    observe(WriteStage::before_temporary, 0, bytes.size());
    // Named variables, not a structured binding: C++20 lets a lambda capture bindings, clang 14 does not.
    std::pair<FileHandle, std::filesystem::path> created = create_temporary(path);
    FileHandle& file = created.first;
    const std::filesystem::path& temporary = created.second;
    const auto fail = [&](const std::string& problem) {
        file.reset();
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error(path.string(), "", problem);
    };
    errno = 0;
    // A chunk at a time, flushed, so that what an observer is shown is in the temporary file.
    for (std::size_t at = 0; at < bytes.size(); at += atomic_write_chunk) {
        const std::span<const std::byte> chunk =
            bytes.subspan(at, std::min(atomic_write_chunk, bytes.size() - at));
        if (std::fwrite(chunk.data(), 1, chunk.size(), file.get()) != chunk.size() ||
            std::fflush(file.get()) != 0)
            fail("cannot write: " + errno_text(errno));
        observe(WriteStage::temporary_growing, at + chunk.size(), bytes.size());
    }
    const int close_result = std::fclose(file.release());
    if (close_result != 0) fail("cannot write: " + errno_text(errno));
    observe(WriteStage::before_rename, bytes.size(), bytes.size());
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) fail("cannot replace: " + ec.message());
    observe(WriteStage::after_rename, bytes.size(), bytes.size());
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text)
{
    write_file_atomically(path, std::as_bytes(std::span(text.data(), text.size())));
}

} // namespace meko
