#pragma once

#include <cstdint>
#include <vector>

namespace meko::raster {

// An 8-bit-per-channel colour, straight (not premultiplied) alpha.
struct Rgba {
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;
    std::uint8_t a = 255;
    friend constexpr bool operator==(Rgba, Rgba) = default;
};

// A width x height RGBA picture, rows top to bottom.
class Image {
public:
    Image() = default;
    // A picture filled with `background`; width and height >= 0.
    Image(int width, int height, Rgba background = {255, 255, 255, 255});

    int width() const { return mWidth; }
    int height() const { return mHeight; }
    // Pixel at column x, row y (0, 0 is the top-left corner).
    Rgba& at(int x, int y) { return mPixels[static_cast<std::size_t>(y) * mWidth + x]; }
    Rgba at(int x, int y) const { return mPixels[static_cast<std::size_t>(y) * mWidth + x]; }
    // All pixels, row after row.
    const std::vector<Rgba>& pixels() const { return mPixels; }
    // Sets every pixel to `color`.
    void fill(Rgba color);
    // Blends `color` over pixel (x, y) with weight coverage * color.a (coverage in [0, 1]).
    void blend(int x, int y, Rgba color, float coverage);

private:
    int mWidth = 0;
    int mHeight = 0;
    std::vector<Rgba> mPixels;
};

} // namespace meko::raster
