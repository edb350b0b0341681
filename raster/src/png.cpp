#include "meko/raster/png.hpp"

#include <zlib.h>

#include <algorithm>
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

namespace {

// What IHDR, PLTE and tRNS say about the pixels.
struct PngHeader {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    int depth = 0;       // bits per sample: 1, 2, 4, 8 or 16
    int color_type = -1; // 0 grey, 2 RGB, 3 palette, 4 grey + alpha, 6 RGBA
    std::vector<Rgba> palette;
    std::array<int, 3> key{-1, -1, -1}; // grey or RGB sample shown transparent (tRNS), -1 = none

    int channels() const
    {
        switch (color_type) {
        case 2: return 3;
        case 4: return 2;
        case 6: return 4;
        default: return 1;
        }
    }
    std::size_t stride() const { return (static_cast<std::size_t>(width) * channels() * depth + 7) / 8; }
    std::size_t filter_bytes() const { return std::max<std::size_t>(1, channels() * depth / 8); }
};

void read_header(const std::string& name, const std::uint8_t* body, std::uint32_t length, PngHeader& h)
{
    if (length != 13) throw Error(name, "IHDR", "wrong length");
    h.width = get_u32(body);
    h.height = get_u32(body + 4);
    h.depth = body[8];
    h.color_type = body[9];
    const bool palette = h.color_type == 3, grey = h.color_type == 0;
    const bool known = grey || palette || h.color_type == 2 || h.color_type == 4 || h.color_type == 6;
    if (!known) throw Error(name, "IHDR", "unknown colour type " + std::to_string(h.color_type));
    const bool depth_ok = h.depth == 8 || (h.depth == 16 && !palette) ||
                          ((h.depth == 1 || h.depth == 2 || h.depth == 4) && (grey || palette));
    if (!depth_ok)
        throw Error(name, "IHDR",
                    "bit depth " + std::to_string(h.depth) + " is not valid for its colour type");
    if (body[12] != 0) throw Error(name, "IHDR", "interlaced images are not supported");
    if (h.width == 0 || h.height == 0 || h.width > max_side || h.height > max_side)
        throw Error(name, "IHDR", "image size out of range");
}

void read_transparency(const std::uint8_t* body, std::uint32_t length, PngHeader& h)
{
    if (h.color_type == 3) {
        for (std::uint32_t k = 0; k < length && k < h.palette.size(); ++k) h.palette[k].a = body[k];
    } else if (h.color_type == 0 && length >= 2) {
        h.key = {(body[0] << 8) | body[1], -1, -1};
    } else if (h.color_type == 2 && length >= 6) {
        h.key = {(body[0] << 8) | body[1], (body[2] << 8) | body[3], (body[4] << 8) | body[5]};
    }
}

// Sample c of pixel x in an unfiltered row, at the header's depth (16-bit samples whole).
int sample(const PngHeader& h, const std::uint8_t* row, std::size_t x, int c)
{
    const std::size_t index = x * h.channels() + c;
    if (h.depth == 16) return (row[2 * index] << 8) | row[2 * index + 1];
    if (h.depth == 8) return row[index];
    const std::size_t bit = index * h.depth;
    return (row[bit / 8] >> (8 - h.depth - bit % 8)) & ((1 << h.depth) - 1);
}

// A sample scaled to 8 bits.
std::uint8_t to_8_bits(const PngHeader& h, int v)
{
    if (h.depth == 16) return static_cast<std::uint8_t>(v >> 8);
    return static_cast<std::uint8_t>(v * 255 / ((1 << h.depth) - 1));
}

Rgba pixel_of(const PngHeader& h, const std::uint8_t* row, std::size_t x)
{
    if (h.color_type == 3) {
        const auto k = static_cast<std::size_t>(sample(h, row, x, 0));
        return k < h.palette.size() ? h.palette[k] : Rgba{0, 0, 0, 255};
    }
    const int a = sample(h, row, x, 0);
    if (h.color_type == 0 || h.color_type == 4) {
        const std::uint8_t grey = to_8_bits(h, a);
        const std::uint8_t alpha = h.color_type == 4 ? to_8_bits(h, sample(h, row, x, 1))
                                                     : (a == h.key[0] ? std::uint8_t{0} : std::uint8_t{255});
        return {grey, grey, grey, alpha};
    }
    const int g = sample(h, row, x, 1), b = sample(h, row, x, 2);
    const bool keyed = a == h.key[0] && g == h.key[1] && b == h.key[2];
    const std::uint8_t alpha = h.color_type == 6 ? to_8_bits(h, sample(h, row, x, 3))
                                                 : (keyed ? std::uint8_t{0} : std::uint8_t{255});
    return {to_8_bits(h, a), to_8_bits(h, g), to_8_bits(h, b), alpha};
}

Image unfiltered_image(const std::string& name, const PngHeader& h, const std::vector<std::uint8_t>& packed)
{
    const std::size_t stride = h.stride(), bpp = h.filter_bytes();
    std::vector<std::uint8_t> filtered((stride + 1) * h.height);
    uLongf unpacked_size = static_cast<uLongf>(filtered.size());
    if (uncompress(filtered.data(), &unpacked_size, packed.data(), static_cast<uLong>(packed.size())) !=
            Z_OK ||
        unpacked_size != filtered.size())
        throw Error(name, "IDAT", "corrupt image data");
    std::vector<std::uint8_t> raw(stride * h.height);
    for (std::size_t y = 0; y < h.height; ++y) {
        const int type = filtered[y * (stride + 1)];
        if (type > 4) throw Error(name, "IDAT row " + std::to_string(y), "unknown filter type");
        const std::uint8_t* in = filtered.data() + y * (stride + 1) + 1;
        std::uint8_t* row = raw.data() + y * stride;
        const std::uint8_t* up = y > 0 ? row - stride : nullptr;
        for (std::size_t i = 0; i < stride; ++i)
            row[i] = static_cast<std::uint8_t>(in[i] + predict(type, row, up, i, bpp));
    }
    Image image(static_cast<int>(h.width), static_cast<int>(h.height));
    for (std::size_t y = 0; y < h.height; ++y)
        for (std::size_t x = 0; x < h.width; ++x)
            image.at(static_cast<int>(x), static_cast<int>(y)) = pixel_of(h, raw.data() + y * stride, x);
    return image;
}

} // namespace

Image decode_png(std::span<const std::byte> bytes, std::string_view source)
{
    const std::string name(source);
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    const std::size_t size = bytes.size();
    if (size < signature.size() || !std::equal(signature.begin(), signature.end(), data))
        throw Error(name, "signature", "not a PNG file");
    PngHeader header;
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
            read_header(name, body, length, header);
        } else if (type_name == "PLTE") {
            for (std::uint32_t k = 0; k + 2 < length; k += 3)
                header.palette.push_back({body[k], body[k + 1], body[k + 2], 255});
        } else if (type_name == "tRNS") {
            read_transparency(body, length, header);
        } else if (type_name == "IDAT") {
            packed.insert(packed.end(), body, body + length);
        } else if (type_name == "IEND") {
            ended = true;
        }
        pos += 12 + length;
    }
    if (header.color_type < 0) throw Error(name, "IHDR", "missing");
    if (header.color_type == 3 && header.palette.empty())
        throw Error(name, "PLTE", "missing (palette image)");
    if (!ended) throw Error(name, "IEND", "missing (truncated file)");
    return unfiltered_image(name, header, packed);
}

} // namespace meko::raster
