// write_file_atomically and write_asset: a failed write never leaves a partial file, never destroys
// the previous one, and leaves no temporary behind.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sys/resource.h>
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
