// meko import: the real binary on sprites and SVG files the test writes; every bad input gives one
// line on stderr, a non-zero exit and no output file.

#include <gtest/gtest.h>

#include <cmath>

#include "bake_cli.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "meko/raster/canvas.hpp"
#include "meko/raster/png.hpp"

namespace meko::cli::test {
namespace {

namespace fs = std::filesystem;

double area_of(const std::vector<Vec2>& p)
{
    double twice = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        twice += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
    return 0.5 * twice;
}

fs::path write_sprite(const fs::path& dir)
{
    raster::Image image(128, 128, {0, 0, 0, 0});
    raster::Canvas(image).fill_polygon(
        std::vector<Vec2>{{20, 20}, {110, 20}, {110, 50}, {50, 110}, {20, 110}}, {90, 160, 40, 255});
    raster::write_png(dir / "leaf.png", image);
    return dir / "leaf.png";
}

TEST(ImportCli, HelpNamesTheOptions)
{
    const auto dir = scratch_dir("import_help");
    const CliRun run = run_meko("import --help", dir);
    EXPECT_EQ(run.exit_code, 0);
    for (const char* option : {"--threshold", "--tolerance", "--scale", "--name", "--all", "--output",
                               "--no-texture", "--texture-size"})
        EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

TEST(ImportCli, SpriteToHullThatBakes)
{
    const auto dir = scratch_dir("import_sprite");
    const fs::path png = write_sprite(dir);
    const CliRun run = run_meko("import '" + png.string() + "' -o '" + (dir / "leaf.hull.json").string() +
                                    "' --scale 0.01 --name leafy",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("scale 0.01 m per pixel"), std::string::npos) << run.out;
    const meshgen::HullSource hull = meshgen::read_hull_file(dir / "leaf.hull.json");
    EXPECT_EQ(hull.name, "leafy");
    // 90 x 90 square less the 60 x 60 / 2 corner cut, at 1 cm per pixel.
    EXPECT_NEAR(area_of(hull.hull), (8100.0 - 1800.0) * 1e-4, 0.01 * 0.63);
    const CliRun bake =
        run_meko("bake '" + (dir / "leaf.hull.json").string() + "' -a cdt -o '" + dir.string() + "'", dir);
    EXPECT_EQ(bake.exit_code, 0) << bake.err;
    EXPECT_TRUE(fs::exists(dir / "leafy.cdt.meko"));
}

TEST(ImportCli, DefaultScaleIsPrintedAndSuffixAdded)
{
    const auto dir = scratch_dir("import_default");
    write_sprite(dir);
    const CliRun here =
        run_meko("import '" + (dir / "leaf.png").string() + "' -o '" + (dir / "out").string() + "'", dir);
    ASSERT_EQ(here.exit_code, 0) << here.err;
    EXPECT_NE(here.out.find("(chosen: 1 m across)"), std::string::npos) << here.out;
    EXPECT_TRUE(fs::exists(dir / "out.hull.json"));
}

TEST(ImportCli, SvgCircleAndHoleWarning)
{
    const auto dir = scratch_dir("import_svg");
    write_text(dir / "ring.svg",
               "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M 0 0 H 100 V 100 H 0 Z "
               "M 30 30 V 70 H 70 V 30 Z\"/></svg>");
    const CliRun run = run_meko(
        "import '" + (dir / "ring.svg").string() + "' -o '" + (dir / "ring.hull.json").string() + "'", dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(line_count(run.err), 1u) << run.err;
    EXPECT_NE(run.err.find("1 hole(s) dropped"), std::string::npos) << run.err;
    EXPECT_NE(run.out.find("m per SVG unit"), std::string::npos) << run.out;
    EXPECT_NEAR(area_of(meshgen::read_hull_file(dir / "ring.hull.json").hull), 1.0, 0.01); // traced
}

TEST(ImportCli, AllWritesOneHullPerShape)
{
    const auto dir = scratch_dir("import_all");
    write_text(dir / "two.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"10\" height=\"10\"/>"
                                "<rect x=\"20\" width=\"5\" height=\"5\"/></svg>");
    const CliRun run = run_meko("import '" + (dir / "two.svg").string() + "' --all -o '" +
                                    (dir / "two.hull.json").string() + "'",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(meshgen::read_hull_file(dir / "two-1.hull.json").name, "two-1");
    EXPECT_EQ(meshgen::read_hull_file(dir / "two-2.hull.json").name, "two-2");
}

// One bad input: one line naming it, a non-zero exit, no output file.
void expect_refused(const fs::path& dir, const fs::path& input, const std::string& words)
{
    const fs::path out = dir / "out.hull.json";
    const CliRun run = run_meko("import '" + input.string() + "' -o '" + out.string() + "'", dir);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_EQ(line_count(run.err), 1u) << run.err;
    EXPECT_NE(run.err.find(input.filename().string()), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(words), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename().string().find("out.hull.json"), std::string::npos) << entry.path();
}

TEST(ImportCli, BadInputsAreRefused)
{
    const auto dir = scratch_dir("import_bad");
    write_text(dir / "notes.png", "these are notes, not pixels\n");
    expect_refused(dir, dir / "notes.png", "not an image");
    write_text(dir / "empty.png", "");
    expect_refused(dir, dir / "empty.png", "is empty");
    raster::write_png(dir / "clear.png", raster::Image(32, 32, {0, 0, 0, 0}));
    expect_refused(dir, dir / "clear.png", "fully transparent");
    raster::write_png(dir / "blank.png", raster::Image(32, 32, {255, 255, 255, 255}));
    expect_refused(dir, dir / "blank.png", "blank");
    write_text(
        dir / "invisible.svg",
        "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"9\" height=\"9\" fill=\"none\"/></svg>");
    expect_refused(dir, dir / "invisible.svg", "draws nothing visible");
    write_text(dir / "broken.svg", "<svg><path d=\"M 0 0 L 1 1\"");
    expect_refused(dir, dir / "broken.svg", "XML");
    expect_refused(dir, dir / "missing.png", "cannot be read");
    fs::create_directories(dir / "folder.png");
    expect_refused(dir, dir / "folder.png", "is a directory");
}

TEST(ImportCli, BadOptionIsRefused)
{
    const auto dir = scratch_dir("import_bad_option");
    const fs::path png = write_sprite(dir);
    const CliRun run = run_meko(
        "import '" + png.string() + "' --threshold 1.5 -o '" + (dir / "o.hull.json").string() + "'", dir);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_NE(run.err.find("--threshold"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir / "o.hull.json"));
}

TEST(ImportCli, SpriteIsTheHullsPicture)
{
    const auto dir = scratch_dir("import_sprite_texture");
    const fs::path png = write_sprite(dir);
    const CliRun run = run_meko("import '" + png.string() + "' --scale 0.01 -o '" +
                                    (dir / "hulls" / "leaf.hull.json").string() + "'",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const meshgen::HullTexture texture = meshgen::read_hull_file(dir / "hulls" / "leaf.hull.json").texture;
    EXPECT_EQ(texture.image, "../leaf.png");
    EXPECT_EQ(texture.width, 128u);
    EXPECT_EQ(texture.height, 128u);
    EXPECT_DOUBLE_EQ(texture.metres_per_pixel, 0.01);
    EXPECT_DOUBLE_EQ(texture.origin.y, 1.28); // the image's top-left corner, y up from its bottom
}

TEST(ImportCli, SvgPictureIsWrittenBesideTheHull)
{
    const auto dir = scratch_dir("import_svg_texture");
    write_text(dir / "tile.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"40\" height=\"20\" "
                                 "fill=\"#3080c0\"/></svg>");
    const CliRun run = run_meko("import '" + (dir / "tile.svg").string() + "' --texture-size 64 -o '" +
                                    (dir / "out" / "tile.hull.json").string() + "'",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const meshgen::HullTexture texture = meshgen::read_hull_file(dir / "out" / "tile.hull.json").texture;
    EXPECT_EQ(texture.image, "tile.png");
    EXPECT_EQ(texture.width, 64u);
    const raster::Image picture = raster::read_png(dir / "out" / "tile.png");
    EXPECT_EQ(picture.width(), 64);
    EXPECT_EQ(static_cast<std::uint32_t>(picture.height()), texture.height);
}

TEST(ImportCli, NoTextureWritesTheOutlineOnly)
{
    const auto dir = scratch_dir("import_no_texture");
    write_text(dir / "tile.svg",
               "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"40\" height=\"20\"/></svg>");
    const CliRun run = run_meko("import '" + (dir / "tile.svg").string() + "' --no-texture -o '" +
                                    (dir / "tile.hull.json").string() + "'",
                                dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_FALSE(meshgen::read_hull_file(dir / "tile.hull.json").texture.textured());
    EXPECT_EQ(slurp(dir / "tile.hull.json").find("texture"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "tile.png"));
}

TEST(ImportCli, BadTextureSizeIsRefused)
{
    const auto dir = scratch_dir("import_bad_texture_size");
    write_text(dir / "tile.svg",
               "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"40\" height=\"20\"/></svg>");
    for (const char* size : {"8", "9000"}) {
        const CliRun run = run_meko("import '" + (dir / "tile.svg").string() + "' --texture-size " + size +
                                        " -o '" + (dir / "tile.hull.json").string() + "'",
                                    dir);
        EXPECT_NE(run.exit_code, 0);
        EXPECT_EQ(line_count(run.err), 1u) << run.err;
        EXPECT_NE(run.err.find("--texture-size"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find(std::string("got ") + size), std::string::npos) << run.err;
        std::size_t files = 0;
        for (const auto& entry : fs::directory_iterator(dir)) {
            const std::string name = entry.path().filename().string();
            files += name != "tile.svg" && name != "stdout.txt" && name != "stderr.txt";
        }
        EXPECT_EQ(files, 0u); // no hull, no picture, no temporary
    }
}

TEST(ImportCli, FailedImportKeepsAnExistingOutput)
{
    const auto dir = scratch_dir("import_keep");
    write_text(dir / "out.hull.json", "precious");
    write_text(dir / "empty.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>");
    const CliRun run = run_meko(
        "import '" + (dir / "empty.svg").string() + "' -o '" + (dir / "out.hull.json").string() + "'", dir);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_EQ(slurp(dir / "out.hull.json"), "precious");
}

} // namespace
} // namespace meko::cli::test
