// write_file_atomically and write_asset: a failed write never leaves a partial file, never destroys
// the previous one, and leaves no temporary behind.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sys/resource.h>
#include <tuple>
#include <unistd.h>

#include "asset_test_support.hpp"

#include "meko/internal/file_io.hpp"

namespace meko::format_test {
namespace {

namespace fs = std::filesystem;

class AtomicWrite : public ::testing::Test {
protected:
    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        mDir = fs::temp_directory_path() /
               ("meko-atomic-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        fs::remove_all(mDir);
        fs::create_directories(mDir);
    }
    void TearDown() override { fs::remove_all(mDir); }

    // Names of everything in the folder, to see that no temporary was left behind.
    std::vector<std::string> listing() const
    {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(mDir))
            names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    fs::path mDir;
};

TEST_F(AtomicWrite, WritesAndReplacesWithoutLeavingTemporaries)
{
    const fs::path file = mDir / "out.txt";
    write_file_atomically(file, std::string_view("first"));
    EXPECT_EQ(read_text(file), "first");
    write_file_atomically(file, std::string_view("second, longer"));
    EXPECT_EQ(read_text(file), "second, longer");
    write_file_atomically(file, std::string_view(""));
    EXPECT_EQ(read_text(file), "");
    EXPECT_EQ(listing(), std::vector<std::string>{"out.txt"});
}

// What an observer was shown, and what the temporary held at each stage.
struct Seen {
    WriteStage stage;
    std::size_t written;
    std::size_t total;
    std::uintmax_t temporary_bytes; // the size of the temporary beside the output, or 0 without one
};
std::vector<Seen> seen;
fs::path observed_folder;

void remember(const WriteProgress& progress)
{
    std::uintmax_t bytes = 0;
    for (const auto& entry : fs::directory_iterator(observed_folder))
        if (entry.path().extension() == ".tmp") bytes = entry.file_size();
    seen.push_back({progress.stage, progress.written, progress.total, bytes});
}

TEST_F(AtomicWrite, AnObserverSeesEveryStageWithItsBytesInTheTemporary)
{
    observed_folder = mDir;
    seen.clear();
    set_write_observer(remember);
    const std::string text(2 * atomic_write_chunk + 100, 'x');
    write_file_atomically(mDir / "out.txt", text);
    write_file_atomically(mDir / "empty.txt", std::string_view(""));
    set_write_observer(nullptr);
    write_file_atomically(mDir / "unseen.txt", std::string_view("no observer"));
    const std::size_t n = text.size();
    const std::size_t c = atomic_write_chunk;
    const std::vector<std::tuple<WriteStage, std::size_t, std::uintmax_t>> expected{
        {WriteStage::before_temporary, 0, 0},
        {WriteStage::temporary_growing, c, c},
        {WriteStage::temporary_growing, 2 * c, 2 * c},
        {WriteStage::temporary_growing, n, n},
        {WriteStage::before_rename, n, n},
        {WriteStage::after_rename, n, 0},
        {WriteStage::before_temporary, 0, 0},
        {WriteStage::before_rename, 0, 0},
        {WriteStage::after_rename, 0, 0}};
    ASSERT_EQ(seen.size(), expected.size());
    for (std::size_t k = 0; k < seen.size(); ++k) {
        EXPECT_EQ(seen[k].stage, std::get<0>(expected[k])) << k;
        EXPECT_EQ(seen[k].written, std::get<1>(expected[k])) << k;
        EXPECT_EQ(seen[k].total, k < 6 ? n : 0u) << k;
        EXPECT_EQ(seen[k].temporary_bytes, std::get<2>(expected[k])) << k;
    }
    EXPECT_EQ(read_text(mDir / "out.txt"), text);
    EXPECT_EQ(listing(), (std::vector<std::string>{"empty.txt", "out.txt", "unseen.txt"}));
}

TEST_F(AtomicWrite, AFailedWriteKeepsThePreviousFile)
{
    const fs::path file = mDir / "asset.meko";
    write_asset(square_asset(), file, AssetFormat::binary);
    const std::vector<std::byte> before = read_file_bytes(file);

    // Files may not grow past 4 KiB: writing 1 MiB fails part way through, as a full disk would.
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    rlimit small = old;
    small.rlim_cur = 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const std::vector<std::byte> big(1 << 20, std::byte{0x42});
    const Error e = expect_error([&] { write_file_atomically(file, big); });
    ::setrlimit(RLIMIT_FSIZE, &old);

    EXPECT_EQ(e.source(), file.string());
    EXPECT_EQ(e.problem().rfind("cannot write: ", 0), 0u) << e.what();
    EXPECT_EQ(read_file_bytes(file), before);
    EXPECT_EQ(listing(), std::vector<std::string>{"asset.meko"});
}

TEST_F(AtomicWrite, AFailedRenameRemovesTheTemporary)
{
    // A non-empty folder where the file should go: the rename onto it fails.
    const fs::path target = mDir / "taken";
    fs::create_directories(target / "inside");
    const Error e = expect_error([&] { write_file_atomically(target, std::string_view("text")); });
    EXPECT_EQ(e.source(), target.string());
    EXPECT_EQ(e.problem().rfind("cannot replace: ", 0), 0u) << e.what();
    EXPECT_EQ(listing(), std::vector<std::string>{"taken"});
    EXPECT_TRUE(fs::is_directory(target / "inside"));
}

TEST_F(AtomicWrite, AMissingFolderIsNamed)
{
    const fs::path file = mDir / "no-such-folder" / "a.meko";
    EXPECT_EQ(
        std::string(expect_error([&] { write_asset(square_asset(), file, AssetFormat::binary); }).what()),
        file.string() + ": cannot create a temporary file beside it: No such file or directory");
}

TEST_F(AtomicWrite, AnInvalidAssetIsNotWrittenAndThePreviousOneStays)
{
    const fs::path file = mDir / "asset.meko.json";
    write_asset(square_asset(), file, AssetFormat::json);
    const std::string before = read_text(file);
    Asset broken = square_asset();
    broken.springs[0].rest_length = 0.0;
    const Error e = expect_error([&] { write_asset(broken, file, AssetFormat::json); });
    EXPECT_EQ(e.source(), file.string());
    EXPECT_EQ(e.field(), "springs[0].rest_length");
    EXPECT_EQ(read_text(file), before);
    EXPECT_EQ(listing(), std::vector<std::string>{"asset.meko.json"});
}

TEST_F(AtomicWrite, ReadAssetTellsTheFormsApartByContent)
{
    const Asset square = square_asset();
    // Deliberately swapped extensions: the content decides.
    write_asset(square, mDir / "binary.meko.json", AssetFormat::binary);
    write_asset(square, mDir / "text.meko", AssetFormat::json);
    expect_same_asset(read_asset(mDir / "binary.meko.json"), square);
    expect_same_asset(read_asset(mDir / "text.meko"), square);
    write_file_atomically(mDir / "empty.meko", std::string_view(""));
    EXPECT_EQ(expect_error([&] { read_asset(mDir / "empty.meko"); }).problem(),
              "truncated: 0 bytes, shorter than the 32-byte header");
    write_file_atomically(mDir / "garbage.meko", std::string_view("hello"));
    EXPECT_EQ(expect_error([&] { read_asset(mDir / "garbage.meko"); }).problem(),
              "not a meko asset (wrong magic bytes)");
}

TEST_F(AtomicWrite, ReadingAMissingFileNamesIt)
{
    const fs::path file = mDir / "absent.meko";
    EXPECT_EQ(std::string(expect_error([&] { read_asset(file); }).what()),
              file.string() + ": cannot open: No such file or directory");
    EXPECT_EQ(std::string(expect_error([&] { read_file_bytes(mDir); }).what()),
              mDir.string() + ": is a directory, not a file");
}

} // namespace
} // namespace meko::format_test
