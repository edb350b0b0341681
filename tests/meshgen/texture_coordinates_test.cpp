// Texture coordinates: the hull source's picture map read and written, and baked into every
// particle by every algorithm so that each maps back to its rest position's pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

// A 300 x 200 picture at 5 mm per pixel whose top-left corner is at (-0.4, 0.6) in hull units.
HullTexture picture()
{
    HullTexture t;
    t.image = "pictures/blob.png";
    t.width = 300;
    t.height = 200;
    t.metres_per_pixel = 0.005;
    t.origin = {-0.4, 0.6};
    t.skirt = 0.01;
    return t;
}

// The pixel a point of the hull as drawn falls on, computed from the definition in docs/formats.md.
Vec2 pixel_of(const HullTexture& t, Vec2 p)
{
    return {(p.x - t.origin.x) / t.metres_per_pixel, (t.origin.y - p.y) / t.metres_per_pixel};
}

// The sample hull of that file name (samples/hulls/<name>.hull.json).
HullSource sample(const std::string& name)
{
    return read_hull_file(std::string(MEKO_SAMPLES_DIR) + "/hulls/" + name + ".hull.json");
}

std::string with_texture(const std::string& texture)
{
    return R"({"format": "meko-hull", "version": 1, "name": "t", "hull": [[0,0],[1,0],[1,1],[0,1]],
               "texture": )" +
           texture + "}";
}

std::string decode_error(const std::string& text)
{
    try {
        decode_hull_json(text, "t.hull.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(HullTexture, RoundTripsThroughTheHullFile)
{
    HullSource source = sample("blob");
    source.texture = picture();
    const HullSource back = decode_hull_json(encode_hull_json(source), "blob");
    EXPECT_EQ(back.texture, source.texture);
    // Untextured hulls write no texture key at all.
    EXPECT_EQ(encode_hull_json(sample("blob")).find("texture"), std::string::npos);
}

TEST(HullTexture, RefusesABadPictureMapWithOneLine)
{
    const std::string ok = R"("size": [4, 4], "metres_per_pixel": 0.25, "origin": [0, 1])";
    EXPECT_EQ(
        decode_error(with_texture(R"({"image": "/tmp/a.png", )" + ok + "}")),
        "t.hull.json: texture.image: \"/tmp/a.png\" is absolute: give a path relative to the hull file");
    EXPECT_EQ(decode_error(with_texture(
                  R"({"image": "a.png", "size": [0, 4], "metres_per_pixel": 1, "origin": [0, 1]})")),
              "t.hull.json: texture.size[0]: must be in [1, 65536], got 0");
    EXPECT_EQ(decode_error(with_texture(
                  R"({"image": "a.png", "size": [4, 4], "metres_per_pixel": 0, "origin": [0, 1]})")),
              "t.hull.json: texture.metres_per_pixel: must be positive, got 0");
    EXPECT_EQ(decode_error(with_texture(R"({"image": "a.png", )" + ok + R"(, "tint": 1})")),
              "t.hull.json: texture.tint: unknown key (misspelt?)");
    EXPECT_EQ(decode_error(with_texture(R"({"image": "a.png", "size": [4, 4], "origin": [0, 1]})")),
              "t.hull.json: texture.metres_per_pixel: missing");
}

// Every particle's (u, v), times the picture's size, is the pixel of its rest position where the hull
// was drawn: the asset is the drawn mesh moved by one vector, the same for every particle.
void expect_coordinates_map_back(const HullSource& source, Algorithm algorithm)
{
    const Asset asset = bake(source, algorithm);
    const HullTexture& t = source.texture;
    ASSERT_EQ(asset.texture.coords.size(), asset.positions.size());
    EXPECT_EQ(asset.texture.image, t.image);
    EXPECT_EQ(asset.texture.skirt, t.skirt);
    // The move: particle 0 is the drawn hull's vertex 0 (hulls are drawn counter-clockwise here).
    const Vec2 move = source.hull[0] - asset.positions[0];
    for (std::size_t i = 0; i < asset.positions.size(); ++i) {
        const Vec2 expected = pixel_of(t, asset.positions[i] + move);
        const Vec2 uv = asset.texture.coords[i];
        EXPECT_NEAR(uv.x * t.width, expected.x, 0.01) << to_string(algorithm) << " particle " << i;
        EXPECT_NEAR(uv.y * t.height, expected.y, 0.01) << to_string(algorithm) << " particle " << i;
    }
    // Each hull particle of the asset lands on the drawn hull's outline on the picture (refinement
    // adds particles along its edges).
    for (std::uint32_t h : asset.hull) {
        const Vec2 uv = asset.texture.coords[h];
        const Vec2 at{uv.x * t.width, uv.y * t.height};
        double nearest = INFINITY;
        for (std::size_t k = 0; k < source.hull.size(); ++k) {
            const Vec2 a = pixel_of(t, source.hull[k]);
            const Vec2 b = pixel_of(t, source.hull[(k + 1) % source.hull.size()]);
            const double s = std::clamp(dot(at - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
            nearest = std::min(nearest, length(at - (a + (b - a) * s)));
        }
        EXPECT_LT(nearest, 0.01) << to_string(algorithm) << " hull particle " << h;
    }
}

TEST(HullTexture, EveryAlgorithmBakesEachParticlesPlaceOnThePicture)
{
    for (const char* name : {"blob", "letter_c", "gear"}) {
        HullSource source = sample(name);
        // Drawn away from the origin, so that the bake's re-centring matters.
        for (Vec2& p : source.hull) p += Vec2{3.0, -2.0};
        source.texture = picture();
        source.texture.origin = {2.2, -1.1};
        for (Algorithm algorithm : all_algorithms()) expect_coordinates_map_back(source, algorithm);
    }
}

TEST(HullTexture, AnUntexturedHullBakesAnUntexturedAsset)
{
    const Asset asset = bake(sample("blob"), Algorithm::greedy);
    EXPECT_FALSE(asset.texture.textured());
    EXPECT_TRUE(asset.texture.coords.empty());
}

TEST(HullTexture, PlacingTheTextureCopiesThePictureBesideTheAsset)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "meko_place_texture_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "hulls" / "pictures");
    std::filesystem::create_directories(dir / "out");
    write_file_atomically(dir / "hulls" / "pictures" / "blob.png", std::string_view("not really a png"));
    HullSource source = sample("blob");
    source.texture = picture();
    Asset asset = bake(source, Algorithm::greedy);
    place_texture(asset, dir / "hulls", dir / "out" / "blob.greedy.meko");
    EXPECT_EQ(asset.texture.image, "blob.png");
    EXPECT_EQ(read_file_bytes(dir / "out" / "blob.png"),
              read_file_bytes(dir / "hulls" / "pictures" / "blob.png"));
    // A missing picture is named.
    Asset again = bake(source, Algorithm::greedy);
    try {
        place_texture(again, dir / "elsewhere", dir / "out" / "blob.greedy.meko");
        ADD_FAILURE() << "no error for a missing picture";
    } catch (const Error& e) {
        EXPECT_EQ(e.source(), (dir / "elsewhere" / "pictures" / "blob.png").string());
        EXPECT_EQ(e.field(), "texture.image");
    }
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace meko::meshgen
