// At rest a rasterised textured body reproduces its sprite: PSNR >= 35 dB over the sprite's opaque
// pixels against the sprite resampled bilinearly to the same scale, for the sample sprite and for 20
// real game sprites (frozen-bubble-data, from scripts/install-deps --with art; skipped without it).
// The pixels compared are those of the shape the body carries: inside its hull or within the skirt
// of it (a picture's other, separate shapes are not part of the body).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "meko/import/import.hpp"
#include "meko/raster/camera.hpp"
#include "meko/raster/png.hpp"
#include "meko/raster/texture.hpp"
#include "meko/render_geometry.hpp"

namespace {

namespace fs = std::filesystem;
using meko::Vec2;
using meko::raster::Image;
using meko::raster::Rgba;

// The affine map from an asset's rest positions to texture coordinates, from its largest fill
// triangle (every particle's coordinate comes from one such map; a sliver would fit it poorly).
struct AffineMap {
    Vec2 origin, uv_origin, du_dx, du_dy; // uv = uv_origin + (p - origin).x * du_dx + (p - origin).y * du_dy
    Vec2 operator()(Vec2 p) const { return uv_origin + du_dx * (p.x - origin.x) + du_dy * (p.y - origin.y); }
};

AffineMap texture_map(const meko::Asset& asset)
{
    const auto area = [&](const meko::AssetTriangle& t) {
        return meko::cross(asset.positions[t.b] - asset.positions[t.a],
                           asset.positions[t.c] - asset.positions[t.a]);
    };
    const meko::AssetTriangle& t = *std::max_element(
        asset.triangles.begin(), asset.triangles.end(),
        [&](const meko::AssetTriangle& x, const meko::AssetTriangle& y) { return area(x) < area(y); });
    const Vec2 a = asset.positions[t.a], b = asset.positions[t.b], c = asset.positions[t.c];
    const Vec2 ua = asset.texture.coords[t.a], ub = asset.texture.coords[t.b], uc = asset.texture.coords[t.c];
    const Vec2 e1 = b - a, e2 = c - a, f1 = ub - ua, f2 = uc - ua;
    const double det = meko::cross(e1, e2);
    // Solve [du_dx du_dy] [e1 e2] = [f1 f2].
    const Vec2 du_dx = (f1 * e2.y - f2 * e1.y) / det;
    const Vec2 du_dy = (f2 * e1.x - f1 * e2.x) / det;
    return {a, ua, du_dx, du_dy};
}

// Whether p lies inside a closed polygon (even-odd) or within `reach` of its outline.
bool carried(std::span<const Vec2> polygon, Vec2 p, double reach)
{
    bool in = false;
    double nearest = INFINITY;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 a = polygon[i], b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
        const double s = std::clamp(meko::dot(p - a, b - a) / meko::dot(b - a, b - a), 0.0, 1.0);
        nearest = std::min(nearest, meko::length(p - (a + (b - a) * s)));
    }
    return in || nearest <= reach;
}

struct Comparison {
    double psnr = 0.0; // dB; 99 when identical
    long opaque = 0;   // pixels compared
};

// Draws the asset at rest, `zoom` image pixels per picture pixel, and compares it with the picture
// resampled bilinearly at every opaque pixel.
Comparison compare_at_rest(const meko::Asset& asset, const Image& picture, double zoom)
{
    meko::RenderGeometryBuilder builder;
    builder.add_body(asset, 1.0, meko::ShapeKeeping::none);
    const meko::RenderGeometry& g = builder.geometry();
    const double ppm = zoom / asset.texture.metres_per_pixel;
    const int width = static_cast<int>(std::ceil(picture.width() * zoom)) + 8;
    const int height = static_cast<int>(std::ceil(picture.height() * zoom)) + 8;
    // The picture's centre at the image's centre: the rest point whose coordinate is (0.5, 0.5).
    const AffineMap uv = texture_map(asset);
    const Vec2 d = Vec2{0.5, 0.5} - uv.uv_origin;
    const double det = meko::cross(uv.du_dx, uv.du_dy);
    const Vec2 centre = uv.origin + Vec2{meko::cross(d, uv.du_dy), meko::cross(uv.du_dx, d)} / det;
    const meko::raster::Camera camera{centre, ppm, {width / 2.0, height / 2.0}};
    std::vector<Vec2> points;
    for (const Vec2 p : g.sprite_points) points.push_back(camera.to_pixel(p));
    Image drawn(width, height, {0, 0, 0, 0});
    meko::raster::fill_textured_triangles(drawn, points, g.sprite_coords, g.sprite_indices, picture);
    std::vector<Vec2> hull;
    for (const std::uint32_t h : asset.hull) hull.push_back(camera.to_pixel(asset.positions[h]));
    const double reach = asset.texture.skirt * ppm;
    double squared = 0.0;
    Comparison result;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Rgba expected =
                meko::raster::sample_bilinear(picture, uv(camera.to_world({x + 0.5, y + 0.5})));
            const Vec2 at = uv(camera.to_world({x + 0.5, y + 0.5}));
            if (expected.a != 255 || at.x < 0.0 || at.y < 0.0 || at.x > 1.0 || at.y > 1.0) continue;
            if (!carried(hull, {x + 0.5, y + 0.5}, reach)) continue;
            const Rgba got = drawn.at(x, y);
            for (const auto channel : {&Rgba::r, &Rgba::g, &Rgba::b}) {
                const double diff = static_cast<double>(got.*channel) - expected.*channel;
                squared += diff * diff;
            }
            ++result.opaque;
        }
    const double mse = squared / (3.0 * static_cast<double>(result.opaque));
    result.psnr = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
    return result;
}

// A sprite imported with meko import's defaults and baked with `algorithm`.
meko::Asset imported_asset(const fs::path& sprite, meko::meshgen::Algorithm algorithm)
{
    meko::import::Imported imported = meko::import::import_file(sprite, {});
    meko::import::attach_pictures(imported, sprite, {sprite.parent_path() / "sprite.hull.json"});
    return meko::meshgen::bake(imported.hulls.front(), algorithm);
}

TEST(SpriteRender, TheSampleSpriteAtRestReproducesItsPicture)
{
    const fs::path sprite = fs::path(MEKO_SAMPLES_DIR) / "sprites" / "jelly.png";
    const Image picture = meko::raster::read_png(sprite);
    for (const auto algorithm : meko::meshgen::all_algorithms()) {
        const Comparison c = compare_at_rest(imported_asset(sprite, algorithm), picture, 2.0);
        std::printf("jelly.png %-9s PSNR %5.1f dB over %ld opaque pixels\n",
                    meko::meshgen::to_string(algorithm), c.psnr, c.opaque);
        EXPECT_GE(c.psnr, 35.0) << meko::meshgen::to_string(algorithm);
        EXPECT_GT(c.opaque, 100000);
    }
}

TEST(SpriteRender, TwentyRealGameSpritesAtRestReproduceTheirPictures)
{
    const fs::path root = "/usr/share/games/frozen-bubble/gfx";
    if (!fs::is_directory(root))
        GTEST_SKIP() << "frozen-bubble-data is not installed (scripts/install-deps --with art)";
    std::ifstream list(fs::path(MEKO_SAMPLES_DIR) / ".." / "bench" / "real-art" / "frozen-bubble.txt");
    std::string line;
    int compared = 0;
    double lowest = 99.0;
    // Every 12th sprite of the committed list: 21 of its 252, of every kind (balls, characters, objects).
    for (int k = 0; std::getline(list, line);) {
        if (line.empty() || line[0] == '#' || k++ % 12 != 0) continue;
        const fs::path sprite = root / line;
        const Image picture = meko::raster::read_png(sprite);
        const double zoom = std::max(1.0, 256.0 / std::max(picture.width(), picture.height()));
        const Comparison c =
            compare_at_rest(imported_asset(sprite, meko::meshgen::Algorithm::greedy), picture, zoom);
        std::printf("%-40s %3d x %3d  PSNR %5.1f dB over %ld opaque pixels\n", line.c_str(), picture.width(),
                    picture.height(), c.psnr, c.opaque);
        EXPECT_GE(c.psnr, 35.0) << line;
        lowest = std::min(lowest, c.psnr);
        ++compared;
    }
    std::printf("%d sprites, lowest PSNR %.1f dB\n", compared, lowest);
    EXPECT_GE(compared, 20);
}

} // namespace
