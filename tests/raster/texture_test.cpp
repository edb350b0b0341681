// Textured triangles: bilinear sampling against its definition, sheared checkerboards against each
// triangle's affine map, the top-left rule's single cover, and the PNG kinds real sprites use.
#include <gtest/gtest.h>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "meko/error.hpp"
#include "meko/raster/png.hpp"
#include "meko/raster/texture.hpp"

namespace {

using meko::Vec2;
using meko::raster::Image;
using meko::raster::Rgba;

// A checkerboard of `cell`-texel squares, black and white.
Image checkerboard(int side, int cell)
{
    Image image(side, side);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x)
            image.at(x, y) = (x / cell + y / cell) % 2 == 0 ? Rgba{255, 255, 255, 255} : Rgba{0, 0, 0, 255};
    return image;
}

TEST(TexturedTriangles, SampleBilinearlyBetweenTexelCentres)
{
    Image t(2, 1);
    t.at(0, 0) = {200, 0, 0, 255};
    t.at(1, 0) = {0, 100, 0, 255};
    // Texel centres give the texels; halfway between them the mean; beyond the edge, the edge texel.
    EXPECT_EQ(meko::raster::sample_bilinear(t, {0.25, 0.5}), (Rgba{200, 0, 0, 255}));
    EXPECT_EQ(meko::raster::sample_bilinear(t, {0.5, 0.5}), (Rgba{100, 50, 0, 255}));
    EXPECT_EQ(meko::raster::sample_bilinear(t, {1.5, 0.5}), (Rgba{0, 100, 0, 255}));
    // A transparent neighbour fades the colour out without darkening it (premultiplied filtering).
    t.at(1, 0) = {0, 0, 0, 0};
    EXPECT_EQ(meko::raster::sample_bilinear(t, {0.5, 0.5}), (Rgba{200, 0, 0, 128}));
}

// The pixels a sheared, scaled square of the checkerboard covers land where the affine map puts
// them: every pixel whose centre maps back to a texture point more than 1.5 texels from a cell edge
// (bilinear filtering reaches 1 texel, the rest is the 0.5 px allowed) has that cell's colour.
TEST(TexturedTriangles, AShearedCheckerboardLandsWhereEachTrianglesAffineMapPutsIt)
{
    const int side = 64, cell = 8;
    const Image texture = checkerboard(side, cell);
    // The map from texture pixels to image pixels: scale 1.5, shear 0.4, offset (20, 10).
    const auto map = [](Vec2 t) { return Vec2{20.0 + 1.5 * t.x + 0.4 * t.y, 10.0 + 1.5 * t.y}; };
    const auto unmap = [](Vec2 p) {
        const double ty = (p.y - 10.0) / 1.5;
        return Vec2{(p.x - 20.0 - 0.4 * ty) / 1.5, ty};
    };
    // A 4 x 4 grid of points over the texture, two triangles per cell.
    std::vector<Vec2> points, coords;
    for (int j = 0; j <= 4; ++j)
        for (int i = 0; i <= 4; ++i) {
            const Vec2 t{side * i / 4.0, side * j / 4.0};
            points.push_back(map(t));
            coords.push_back({t.x / side, t.y / side});
        }
    std::vector<std::uint32_t> indices;
    for (std::uint32_t j = 0; j < 4; ++j)
        for (std::uint32_t i = 0; i < 4; ++i) {
            const std::uint32_t a = j * 5 + i, b = a + 1, c = a + 6, d = a + 5;
            indices.insert(indices.end(), {a, b, c, a, c, d});
        }
    Image image(160, 120, {0, 0, 255, 255});
    meko::raster::fill_textured_triangles(image, points, coords, indices, texture);
    int checked = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const Vec2 t = unmap({x + 0.5, y + 0.5});
            if (t.x < 0.0 || t.y < 0.0 || t.x > side || t.y > side) continue;
            const double to_edge_x = std::abs(t.x / cell - std::round(t.x / cell)) * cell;
            const double to_edge_y = std::abs(t.y / cell - std::round(t.y / cell)) * cell;
            if (std::min(to_edge_x, to_edge_y) < 1.5) continue;
            const bool white = (static_cast<int>(t.x / cell) + static_cast<int>(t.y / cell)) % 2 == 0;
            EXPECT_EQ(image.at(x, y), white ? (Rgba{255, 255, 255, 255}) : (Rgba{0, 0, 0, 255}))
                << "pixel " << x << ", " << y;
            ++checked;
        }
    EXPECT_GT(checked, 2500);
}

TEST(TexturedTriangles, AMeshCoversEachPixelOnceWithoutGapsOrDoubleBlending)
{
    // A fan of 12 triangles around a centre, half transparent: a pixel covered twice would be
    // darker, a pixel left out would keep the background.
    Image texture(1, 1);
    texture.at(0, 0) = {0, 0, 0, 128};
    std::vector<Vec2> points{{50.3, 40.7}};
    for (int k = 0; k < 12; ++k) {
        const double a = 2.0 * 3.14159265358979 * k / 12 + 0.1;
        points.push_back({50.3 + 30.0 * std::cos(a), 40.7 + 30.0 * std::sin(a)});
    }
    const std::vector<Vec2> coords(points.size(), Vec2{0.5, 0.5});
    std::vector<std::uint32_t> indices;
    for (std::uint32_t k = 0; k < 12; ++k) indices.insert(indices.end(), {0, 1 + k, 1 + (k + 1) % 12});
    Image image(100, 80, {255, 255, 255, 255});
    meko::raster::fill_textured_triangles(image, points, coords, indices, texture);
    const std::vector<Vec2> polygon(points.begin() + 1, points.end());
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            bool in = false; // even-odd test of the pixel centre against the fan's outline
            const Vec2 p{x + 0.5, y + 0.5};
            for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
                const Vec2 a = polygon[i], b = polygon[j];
                if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
                    in = !in;
            }
            EXPECT_EQ(image.at(x, y).r, in ? 127 : 255) << "pixel " << x << ", " << y;
        }
}

// PNG bytes of one IDAT holding `raw` (rows with their filter byte), with extra chunks before it.
std::vector<std::byte> png_bytes(int width, int height, int depth, int color_type,
                                 const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& extra,
                                 const std::vector<std::uint8_t>& raw)
{
    std::vector<std::uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    const auto u32 = [](std::vector<std::uint8_t>& v, std::uint32_t x) {
        for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(x >> s));
    };
    const auto chunk = [&](const std::string& type, const std::vector<std::uint8_t>& data) {
        u32(out, static_cast<std::uint32_t>(data.size()));
        std::vector<std::uint8_t> typed(type.begin(), type.end());
        typed.insert(typed.end(), data.begin(), data.end());
        out.insert(out.end(), typed.begin(), typed.end());
        u32(out, static_cast<std::uint32_t>(crc32(0, typed.data(), static_cast<uInt>(typed.size()))));
    };
    std::vector<std::uint8_t> header;
    u32(header, static_cast<std::uint32_t>(width));
    u32(header, static_cast<std::uint32_t>(height));
    header.insert(header.end(),
                  {static_cast<std::uint8_t>(depth), static_cast<std::uint8_t>(color_type), 0, 0, 0});
    chunk("IHDR", header);
    for (const auto& [type, data] : extra) chunk(type, data);
    std::vector<std::uint8_t> packed(compressBound(static_cast<uLong>(raw.size())));
    uLongf size = static_cast<uLongf>(packed.size());
    compress(packed.data(), &size, raw.data(), static_cast<uLong>(raw.size()));
    packed.resize(size);
    chunk("IDAT", packed);
    chunk("IEND", {});
    std::vector<std::byte> bytes(out.size());
    for (std::size_t k = 0; k < out.size(); ++k) bytes[k] = std::byte{out[k]};
    return bytes;
}

TEST(Png, DecodesPaletteSixteenBitAndGreyAlphaImages)
{
    // 2-bit palette, 3 pixels: indices 0, 1, 2 packed in one byte (00 01 10 00), index 1 half transparent.
    const Image palette = meko::raster::decode_png(
        png_bytes(3, 1, 2, 3, {{"PLTE", {10, 20, 30, 40, 50, 60, 70, 80, 90}}, {"tRNS", {255, 128}}},
                  {0, 0x18}),
        "palette.png");
    EXPECT_EQ(palette.at(0, 0), (Rgba{10, 20, 30, 255}));
    EXPECT_EQ(palette.at(1, 0), (Rgba{40, 50, 60, 128}));
    EXPECT_EQ(palette.at(2, 0), (Rgba{70, 80, 90, 255}));
    // 16-bit RGBA: the high byte of each sample.
    const Image deep = meko::raster::decode_png(
        png_bytes(1, 1, 16, 6, {}, {0, 0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xFF, 0x00}), "deep.png");
    EXPECT_EQ(deep.at(0, 0), (Rgba{0x12, 0x56, 0x9A, 0xFF}));
    // 8-bit grey + alpha.
    const Image grey = meko::raster::decode_png(png_bytes(1, 1, 8, 4, {}, {0, 77, 99}), "grey.png");
    EXPECT_EQ(grey.at(0, 0), (Rgba{77, 77, 77, 99}));
    // A palette image without its palette is refused by name.
    EXPECT_THROW(meko::raster::decode_png(png_bytes(1, 1, 8, 3, {}, {0, 0}), "p.png"), meko::Error);
}

} // namespace
