#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "bake_cli.hpp"

namespace meko::cli::test {
namespace {

std::vector<std::string> lines_of(const std::string& text)
{
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::vector<std::string> words_of(const std::string& line)
{
    std::vector<std::string> words;
    std::istringstream in(line);
    for (std::string w; in >> w;) words.push_back(w);
    return words;
}

TEST(CompareCli, PrintsEveryAlgorithmSideBySide)
{
    const auto dir = scratch_dir("compare");
    const CliRun run = run_meko("compare '" + samples_hulls() + "/plus.hull.json'", dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto lines = lines_of(run.out);
    ASSERT_GE(lines.size(), 17u);
    EXPECT_EQ(lines[0].rfind("plus (", 0), 0u);
    EXPECT_EQ(words_of(lines[1]),
              (std::vector<std::string>{"metric", "greedy", "cdt", "cdt-hull", "refined", "all-pairs"}));
    // Right-aligned columns: every row ends at the header's width.
    for (std::size_t k = 3; k < lines.size(); ++k) EXPECT_EQ(lines[k].size(), lines[1].size()) << lines[k];
    bool found = false;
    for (const std::string& line : lines) {
        if (line.rfind("floppy modes", 0) != 0) continue;
        found = true;
        const auto words = words_of(line);
        ASSERT_EQ(words.size(), 7u);
        EXPECT_EQ(words[3], "0"); // cdt
        EXPECT_EQ(words[4], "0"); // cdt-hull
        EXPECT_EQ(words[5], "0"); // refined
    }
    EXPECT_TRUE(found);
    for (const std::string& line : lines) {
        if (line.rfind("external springs", 0) == 0) {
            EXPECT_EQ(words_of(line)[3], "0"); // cdt has none
        }
    }
}

// The greedy column of the floppy modes row of `meko compare` on a sample hull.
std::string greedy_floppy_modes(const std::string& arguments)
{
    const auto dir = scratch_dir("compare_finish");
    const CliRun run = run_meko("compare '" + samples_hulls() + "/circle200.hull.json' " + arguments, dir);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    for (const std::string& line : lines_of(run.out))
        if (line.rfind("floppy modes", 0) == 0) return words_of(line)[2];
    return "missing";
}

TEST(CompareCli, GreedyFinishFlagShowsThePaperAlgorithmFolding)
{
    EXPECT_EQ(greedy_floppy_modes(""), "0");
    EXPECT_NE(greedy_floppy_modes("--greedy-finish none"), "0");
    EXPECT_EQ(greedy_floppy_modes("--greedy-finish greedy"), "0");
}

TEST(CompareCli, RejectsAnInvalidHull)
{
    const auto dir = scratch_dir("compare_bad");
    write_text(dir / "bad.hull.json", R"({"format": "meko-hull", "version": 3, "name": "b", "hull": []})");
    const CliRun run = run_meko("compare '" + (dir / "bad.hull.json").string() + "'", dir);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_EQ(line_count(run.err), 1u);
    EXPECT_NE(run.err.find("bad.hull.json: version"), std::string::npos) << run.err;
    EXPECT_EQ(run.out, "");
}

} // namespace
} // namespace meko::cli::test
