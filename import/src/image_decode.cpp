// Raster images through stb_image (Debian's libstb): PNG, JPEG, BMP, TGA, GIF, PSD, PNM.

#include <stb_image.h>

#include <algorithm>
#include <climits>
#include <memory>

#include "meko/error.hpp"
#include "meko/import/outlines.hpp"

namespace meko::import {
namespace {

struct StbFree {
    void operator()(unsigned char* pixels) const { stbi_image_free(pixels); }
};

float luminance(const unsigned char* rgba)
{
    return (0.2126f * rgba[0] + 0.7152f * rgba[1] + 0.0722f * rgba[2]) / 255.0f;
}

// Alpha when the file has an alpha channel that is not opaque everywhere, else 1 - luminance.
Coverage coverage_of(const unsigned char* rgba, int width, int height, bool has_alpha)
{
    const std::size_t count = static_cast<std::size_t>(width) * height;
    bool translucent = false;
    if (has_alpha)
        for (std::size_t i = 0; i < count && !translucent; ++i) translucent = rgba[4 * i + 3] != 255;
    Coverage coverage{width, height, std::vector<float>(count), translucent};
    for (std::size_t i = 0; i < count; ++i)
        coverage.values[i] = translucent ? rgba[4 * i + 3] / 255.0f : 1.0f - luminance(rgba + 4 * i);
    return coverage;
}

} // namespace

Coverage decode_image(std::span<const std::byte> bytes, std::string_view source)
{
    const std::string name(source);
    if (bytes.empty()) throw Error(name, "", "is empty (0 bytes), not an image");
    if (bytes.size() > static_cast<std::size_t>(INT_MAX)) throw Error(name, "", "is too large for an image");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = static_cast<int>(bytes.size());
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(data, length, &width, &height, &channels))
        throw Error(name, "",
                    std::string("not an image (PNG, JPEG, BMP, TGA, GIF) nor SVG: ") + stbi_failure_reason());
    if (width <= 0 || height <= 0) throw Error(name, "", "empty image (no pixels)");
    std::unique_ptr<unsigned char, StbFree> pixels(
        stbi_load_from_memory(data, length, &width, &height, &channels, 4));
    if (!pixels) throw Error(name, "", std::string("cannot decode image: ") + stbi_failure_reason());
    return coverage_of(pixels.get(), width, height, channels == 2 || channels == 4);
}

} // namespace meko::import
