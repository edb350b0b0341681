#include "meko/raster/png.hpp"

#include <zlib.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "meko/error.hpp"

namespace meko::raster {
namespace {

constexpr std::array<std::uint8_t, 8> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
// Larger images are refused on decode so that a corrupt header cannot request absurd memory.
constexpr std::uint32_t max_side = 1u << 14;

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v)
{
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

std::uint32_t get_u32(const std::uint8_t* p)
{
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

std::uint32_t chunk_crc(const std::uint8_t* type_and_data, std::size_t size)
{
    return static_cast<std::uint32_t>(
        ::crc32(::crc32(0L, Z_NULL, 0), type_and_data, static_cast<uInt>(size)));
}

void put_chunk(std::vector<std::uint8_t>& out, const char* type, const std::vector<std::uint8_t>& data)
{
    put_u32(out, static_cast<std::uint32_t>(data.size()));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put_u32(out, chunk_crc(out.data() + start, out.size() - start));
}

int paeth(int a, int b, int c)
{
    const int p = a + b - c;
    const int pa = std::abs(p - a);
    const int pb = std::abs(p - b);
    const int pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return a;
    return pb <= pc ? b : c;
}

// The PNG filter `type` predictor for byte i of a row given the row above (`up`, or null) and the
// bytes per pixel.
int predict(int type, const std::uint8_t* row, const std::uint8_t* up, std::size_t i, std::size_t bpp)
{
    const int left = i >= bpp ? row[i - bpp] : 0;
    const int above = up ? up[i] : 0;
    const int corner = (up && i >= bpp) ? up[i - bpp] : 0;
    switch (type) {
    case 1: return left;
    case 2: return above;
    case 3: return (left + above) / 2;
    case 4: return paeth(left, above, corner);
    default: return 0;
    }
}

} // namespace

std::vector<std::byte> encode_png(const Image& image)
{
    bool opaque = true;
    for (const Rgba p : image.pixels()) opaque = opaque && p.a == 255;
    const std::size_t bpp = opaque ? 3 : 4;
    const auto width = static_cast<std::size_t>(image.width());
    const std::size_t stride = width * bpp;
    std::vector<std::uint8_t> raw(stride * image.height());
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const Rgba p = image.at(x, y);
            std::uint8_t* out = raw.data() + y * stride + x * bpp;
            out[0] = p.r;
            out[1] = p.g;
            out[2] = p.b;
            if (!opaque) out[3] = p.a;
        }
    }
    // Each row takes the filter whose output has the smallest sum of |signed byte|, the usual
    // heuristic for deflate-friendly data.
    std::vector<std::uint8_t> filtered;
    filtered.reserve((stride + 1) * image.height());
    std::vector<std::uint8_t> candidate(stride);
    std::vector<std::uint8_t> best(stride);
    for (int y = 0; y < image.height(); ++y) {
        const std::uint8_t* row = raw.data() + y * stride;
        const std::uint8_t* up = y > 0 ? row - stride : nullptr;
        long best_cost = -1;
        int best_type = 0;
        for (int type = 0; type <= 4; ++type) {
            long cost = 0;
            for (std::size_t i = 0; i < stride; ++i) {
                candidate[i] = static_cast<std::uint8_t>(row[i] - predict(type, row, up, i, bpp));
                cost += std::abs(static_cast<int>(static_cast<std::int8_t>(candidate[i])));
            }
            if (best_cost < 0 || cost < best_cost) {
                best_cost = cost;
                best_type = type;
                best.swap(candidate);
            }
        }
        filtered.push_back(static_cast<std::uint8_t>(best_type));
        filtered.insert(filtered.end(), best.begin(), best.begin() + static_cast<std::ptrdiff_t>(stride));
    }
    uLongf packed_size = compressBound(static_cast<uLong>(filtered.size()));
    std::vector<std::uint8_t> packed(packed_size);
    if (compress2(packed.data(), &packed_size, filtered.data(), static_cast<uLong>(filtered.size()), 9) !=
        Z_OK)
        throw Error("png", "IDAT", "zlib could not compress the image");
    packed.resize(packed_size);

    std::vector<std::uint8_t> out(signature.begin(), signature.end());
    std::vector<std::uint8_t> header;
    put_u32(header, static_cast<std::uint32_t>(image.width()));
    put_u32(header, static_cast<std::uint32_t>(image.height()));
    header.insert(header.end(), {8, static_cast<std::uint8_t>(opaque ? 2 : 6), 0, 0, 0});
    put_chunk(out, "IHDR", header);
    put_chunk(out, "IDAT", packed);
    put_chunk(out, "IEND", {});
    std::vector<std::byte> bytes(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) bytes[i] = static_cast<std::byte>(out[i]);
    return bytes;
}

Image decode_png(std::span<const std::byte> bytes, std::string_view source)
{
    const std::string name(source);
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    const std::size_t size = bytes.size();
    if (size < signature.size() || !std::equal(signature.begin(), signature.end(), data))
        throw Error(name, "signature", "not a PNG file");
    std::uint32_t width = 0, height = 0;
    int color_type = -1;
    std::vector<std::uint8_t> packed;
    bool ended = false;
    for (std::size_t pos = signature.size(); pos < size && !ended;) {
        if (size - pos < 12) throw Error(name, "chunk at byte " + std::to_string(pos), "truncated");
        const std::uint32_t length = get_u32(data + pos);
        if (length > size - pos - 12) throw Error(name, "chunk at byte " + std::to_string(pos), "truncated");
        const std::uint8_t* type = data + pos + 4;
        const std::string type_name(reinterpret_cast<const char*>(type), 4);
        if (chunk_crc(type, length + 4) != get_u32(type + 4 + length))
            throw Error(name, "chunk " + type_name, "CRC mismatch");
        const std::uint8_t* body = type + 4;
        if (type_name == "IHDR") {
            if (length != 13) throw Error(name, "IHDR", "wrong length");
            width = get_u32(body);
            height = get_u32(body + 4);
            color_type = body[9];
            if (body[8] != 8) throw Error(name, "IHDR", "only 8-bit channels are supported");
            if (color_type != 0 && color_type != 2 && color_type != 6)
                throw Error(name, "IHDR", "only grey, RGB and RGBA images are supported");
            if (body[12] != 0) throw Error(name, "IHDR", "interlaced images are not supported");
            if (width == 0 || height == 0 || width > max_side || height > max_side)
                throw Error(name, "IHDR", "image size out of range");
        } else if (type_name == "IDAT") {
            packed.insert(packed.end(), body, body + length);
        } else if (type_name == "IEND") {
            ended = true;
        }
        pos += 12 + length;
    }
    if (color_type < 0) throw Error(name, "IHDR", "missing");
    if (!ended) throw Error(name, "IEND", "missing (truncated file)");
    const std::size_t bpp = color_type == 0 ? 1 : (color_type == 2 ? 3 : 4);
    const std::size_t stride = width * bpp;
    std::vector<std::uint8_t> filtered((stride + 1) * height);
    uLongf unpacked_size = static_cast<uLongf>(filtered.size());
    if (uncompress(filtered.data(), &unpacked_size, packed.data(), static_cast<uLong>(packed.size())) !=
            Z_OK ||
        unpacked_size != filtered.size())
        throw Error(name, "IDAT", "corrupt image data");
    std::vector<std::uint8_t> raw(stride * height);
    for (std::size_t y = 0; y < height; ++y) {
        const int type = filtered[y * (stride + 1)];
        if (type > 4) throw Error(name, "IDAT row " + std::to_string(y), "unknown filter type");
        const std::uint8_t* in = filtered.data() + y * (stride + 1) + 1;
        std::uint8_t* row = raw.data() + y * stride;
        const std::uint8_t* up = y > 0 ? row - stride : nullptr;
        for (std::size_t i = 0; i < stride; ++i)
            row[i] = static_cast<std::uint8_t>(in[i] + predict(type, row, up, i, bpp));
    }
    Image image(static_cast<int>(width), static_cast<int>(height));
    for (std::size_t y = 0; y < height; ++y) {
        for (std::size_t x = 0; x < width; ++x) {
            const std::uint8_t* p = raw.data() + y * stride + x * bpp;
            Rgba& out = image.at(static_cast<int>(x), static_cast<int>(y));
            out = bpp == 1 ? Rgba{p[0], p[0], p[0], 255}
                           : Rgba{p[0], p[1], p[2], bpp == 4 ? p[3] : std::uint8_t{255}};
        }
    }
    return image;
}

} // namespace meko::raster
