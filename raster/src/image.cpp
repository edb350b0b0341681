#include "meko/raster/image.hpp"

#include <algorithm>

namespace meko::raster {

Image::Image(int width, int height, Rgba background)
    : mWidth(std::max(width, 0)), mHeight(std::max(height, 0)),
      mPixels(static_cast<std::size_t>(mWidth) * mHeight, background)
{
}

void Image::fill(Rgba color)
{
    std::fill(mPixels.begin(), mPixels.end(), color);
}

void Image::blend(int x, int y, Rgba color, float coverage)
{
    const float w = std::clamp(coverage, 0.0f, 1.0f) * (color.a / 255.0f);
    if (w <= 0.0f) return;
    Rgba& p = at(x, y);
    const auto mix = [w](std::uint8_t dst, std::uint8_t src) {
        return static_cast<std::uint8_t>(dst + (src - dst) * w + 0.5f);
    };
    p.r = mix(p.r, color.r);
    p.g = mix(p.g, color.g);
    p.b = mix(p.b, color.b);
    p.a = static_cast<std::uint8_t>(p.a + (255 - p.a) * w + 0.5f);
}

} // namespace meko::raster
