#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "meko/error.hpp"
#include "meko/raster/camera.hpp"
#include "meko/raster/canvas.hpp"
#include "meko/raster/png.hpp"

namespace {

using meko::Vec2;
using meko::raster::Image;
using meko::raster::Rgba;

std::vector<Vec2> star(Vec2 center, double outer, double inner, int points, double phase)
{
    std::vector<Vec2> out;
    for (int k = 0; k < 2 * points; ++k) {
        const double angle = phase + std::numbers::pi * k / points;
        const double r = k % 2 == 0 ? outer : inner;
        out.push_back({center.x + r * std::cos(angle), center.y + r * std::sin(angle)});
    }
    return out;
}

// Even-odd point-in-polygon test: the oracle the coverage is checked against.
bool inside(const std::vector<Vec2>& polygon, Vec2 p)
{
    bool in = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 a = polygon[i];
        const Vec2 b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
    return in;
}

double shoelace(const std::vector<Vec2>& polygon)
{
    double twice = 0.0;
    for (std::size_t k = 0; k < polygon.size(); ++k)
        twice += meko::cross(polygon[k], polygon[(k + 1) % polygon.size()]);
    return 0.5 * std::fabs(twice);
}

TEST(Canvas, CoverageMatchesSupersampledPointInPolygon)
{
    Image image(48, 40, Rgba{0, 0, 0, 255});
    meko::raster::Canvas canvas(image);
    const std::vector<Vec2> shape = star({23.3, 19.7}, 17.2, 7.1, 5, 0.3);
    canvas.fill_polygon(shape, Rgba{255, 255, 255, 255});
    constexpr int samples = 32;
    double worst = 0.0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            int hits = 0;
            for (int sy = 0; sy < samples; ++sy)
                for (int sx = 0; sx < samples; ++sx)
                    hits += inside(shape, {x + (sx + 0.5) / samples, y + (sy + 0.5) / samples});
            const double oracle = static_cast<double>(hits) / (samples * samples);
            worst = std::max(worst, std::fabs(image.at(x, y).r / 255.0 - oracle));
        }
    }
    // 32x32 samples resolve coverage to about 1/32 along an edge crossing the pixel.
    EXPECT_LT(worst, 0.05);
}

TEST(Canvas, TotalCoverageIsThePolygonArea)
{
    Image image(64, 64, Rgba{0, 0, 0, 255});
    meko::raster::Canvas canvas(image);
    const std::vector<Vec2> shape = star({30.1, 33.4}, 25.0, 11.0, 7, 0.1);
    canvas.fill_polygon(shape, Rgba{255, 0, 0, 255});
    double covered = 0.0;
    for (const Rgba p : image.pixels()) covered += p.r / 255.0;
    EXPECT_NEAR(covered, shoelace(shape), 0.002 * shoelace(shape));
}

TEST(Canvas, TrianglesSharingEdgesLeaveNoSeams)
{
    // A triangle split into a fan of thin triangles fills every pixel inside it completely.
    Image image(20, 20, Rgba{0, 0, 0, 255});
    meko::raster::Canvas canvas(image);
    std::vector<Vec2> points{{2.3, 2.3}};
    std::vector<std::uint32_t> indices;
    for (int k = 0; k <= 12; ++k) points.push_back({17.7, 2.3 + 15.4 * k / 12.0});
    for (int k = 0; k < 12; ++k)
        indices.insert(indices.end(), {0u, std::uint32_t(k + 1), std::uint32_t(k + 2)});
    canvas.fill_triangles(points, indices, Rgba{255, 255, 255, 255});
    for (int y = 3; y < 17; ++y)
        for (int x = y + 2; x < 17; ++x) EXPECT_EQ(image.at(x, y).r, 255) << x << "," << y;
}

TEST(Canvas, ShapesCutByTheBordersStillFill)
{
    Image image(10, 10, Rgba{0, 0, 0, 255});
    meko::raster::Canvas canvas(image);
    const std::vector<Vec2> big{{-5, -5}, {15, -5}, {15, 15}, {-5, 15}};
    canvas.fill_polygon(big, Rgba{255, 255, 255, 255});
    for (const Rgba p : image.pixels()) EXPECT_EQ(p.r, 255);
}

TEST(Canvas, HugeCoordinatesAreClippedNotOverflowed)
{
    Image image(8, 8, Rgba{0, 0, 0, 255});
    meko::raster::Canvas canvas(image);
    const std::vector<Vec2> huge{{-1e300, -1e300}, {1e300, -1e300}, {0.0, 1e300}};
    canvas.fill_polygon(huge, Rgba{255, 255, 255, 255});
    for (const Rgba p : image.pixels()) EXPECT_EQ(p.r, 255);
    const std::vector<Vec2> far{{1e200, 3.0}, {2e200, 3.0}, {2e200, 5.0}};
    canvas.fill_polygon(far, Rgba{255, 0, 0, 255});
    for (const Rgba p : image.pixels()) EXPECT_EQ(p.g, 255);
}

TEST(Canvas, StrokeHasItsWidth)
{
    Image image(40, 20, Rgba{0, 0, 0, 255});
    meko::raster::Canvas canvas(image);
    const std::vector<Vec2> line{{5, 10}, {35, 10}};
    canvas.stroke_polyline(line, false, 4.0, Rgba{255, 255, 255, 255});
    double column = 0.0;
    for (int y = 0; y < 20; ++y) column += image.at(20, y).r / 255.0;
    EXPECT_NEAR(column, 4.0, 0.02);
    // Round caps: the line reaches about 2 px beyond each end, not more.
    EXPECT_GT(image.at(3, 10).r, 200);
    EXPECT_EQ(image.at(1, 10).r, 0);
}

TEST(Png, RoundTripsOpaqueAndTranslucentImages)
{
    for (const std::uint8_t alpha : {std::uint8_t{255}, std::uint8_t{77}}) {
        Image image(13, 7);
        for (int y = 0; y < 7; ++y)
            for (int x = 0; x < 13; ++x)
                image.at(x, y) = Rgba{std::uint8_t(x * 19), std::uint8_t(y * 31), std::uint8_t((x * y) % 256),
                                      x == 3 ? alpha : std::uint8_t{255}};
        const Image back = meko::raster::decode_png(meko::raster::encode_png(image), "round trip");
        ASSERT_EQ(back.width(), 13);
        ASSERT_EQ(back.height(), 7);
        EXPECT_EQ(back.pixels(), image.pixels());
    }
}

TEST(Png, StartsWithTheSignatureAndHeader)
{
    const auto bytes = meko::raster::encode_png(Image(3, 2));
    ASSERT_GT(bytes.size(), 33u);
    const unsigned char expected[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I',
                                      'H',  'D', 'R', 0,   0,    0,    3,    0,    0, 0, 2, 8,  2};
    for (std::size_t i = 0; i < sizeof(expected); ++i)
        EXPECT_EQ(std::to_integer<unsigned>(bytes[i]), expected[i]) << i;
}

TEST(Png, RejectsCorruptFiles)
{
    auto bytes = meko::raster::encode_png(Image(5, 5));
    auto flipped = bytes;
    flipped[40] ^= std::byte{0x40};
    EXPECT_THROW(meko::raster::decode_png(flipped, "flipped"), meko::Error);
    const std::vector<std::byte> truncated(bytes.begin(), bytes.begin() + 40);
    EXPECT_THROW(meko::raster::decode_png(truncated, "truncated"), meko::Error);
    const std::vector<std::byte> text{std::byte{'h'}, std::byte{'i'}};
    try {
        meko::raster::decode_png(text, "hi.png");
        FAIL();
    } catch (const meko::Error& e) {
        EXPECT_STREQ(e.what(), "hi.png: signature: not a PNG file");
    }
}

TEST(Camera, FitsTheRectangleInsideTheMarginsCentred)
{
    const auto camera = meko::raster::fit_camera({-2, 0}, {2, 1}, 200, 100, 10);
    EXPECT_DOUBLE_EQ(camera.pixels_per_metre, 45.0); // min(180 / 4, 80 / 1)
    const Vec2 lower_left = camera.to_pixel({-2, 0});
    const Vec2 upper_right = camera.to_pixel({2, 1});
    EXPECT_DOUBLE_EQ(lower_left.x, 10.0);
    EXPECT_DOUBLE_EQ(upper_right.x, 190.0);
    EXPECT_DOUBLE_EQ(lower_left.y, 50.0 + 22.5); // y grows downward
    EXPECT_DOUBLE_EQ(upper_right.y, 50.0 - 22.5);
    const Vec2 back = camera.to_world(camera.to_pixel({1.25, 0.5}));
    EXPECT_DOUBLE_EQ(back.x, 1.25);
    EXPECT_DOUBLE_EQ(back.y, 0.5);
    EXPECT_GT(meko::raster::fit_camera({1, 1}, {1, 1}, 50, 50).pixels_per_metre, 0.0);
}

} // namespace
