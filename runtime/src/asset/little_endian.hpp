#pragma once

// Little-endian byte encoding of fixed-width numbers, independent of the host's byte order.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>
#include <vector>

namespace meko::detail {

// Appends little-endian numbers to a byte buffer.
class LittleEndianWriter {
public:
    explicit LittleEndianWriter(std::vector<std::byte>& out) : mOut(out) {}

    void u8(std::uint8_t v) { mOut.push_back(static_cast<std::byte>(v)); }
    void u16(std::uint16_t v) { unsigned_le(v, 2); }
    void u32(std::uint32_t v) { unsigned_le(v, 4); }
    void u64(std::uint64_t v) { unsigned_le(v, 8); }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
    void bytes(std::span<const std::byte> b) { mOut.insert(mOut.end(), b.begin(), b.end()); }
    // Zero bytes up to the next multiple of `alignment`.
    void pad_to(std::size_t alignment)
    {
        while (mOut.size() % alignment != 0) u8(0);
    }
    void zeros(std::size_t n) { mOut.insert(mOut.end(), n, std::byte{0}); }
    std::size_t size() const { return mOut.size(); }

private:
    void unsigned_le(std::uint64_t v, int width)
    {
        for (int k = 0; k < width; ++k) mOut.push_back(static_cast<std::byte>((v >> (8 * k)) & 0xFFu));
    }
    std::vector<std::byte>& mOut;
};

// True when the host stores numbers as the file does: then a little-endian value or array of
// values is read with a plain copy. Other hosts assemble each value byte by byte.
inline constexpr bool host_is_little_endian = std::endian::native == std::endian::little;

// Reads a little-endian unsigned number of `width` bytes at p, byte by byte (any host).
inline std::uint64_t load_unsigned_le(const std::byte* p, int width)
{
    std::uint64_t v = 0;
    for (int k = 0; k < width; ++k) v |= std::to_integer<std::uint64_t>(p[k]) << (8 * k);
    return v;
}

// The unsigned integer type as wide as T.
template <class T>
using same_width_unsigned =
    std::conditional_t<sizeof(T) == 2, std::uint16_t,
                       std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>;

// Reads the little-endian T (an integer or a double) at p; p need not be aligned.
template <class T>
T load_le(const std::byte* p)
{
    static_assert(std::is_arithmetic_v<T> && (sizeof(T) == 2 || sizeof(T) == 4 || sizeof(T) == 8));
    if constexpr (host_is_little_endian) {
        T v;
        std::memcpy(&v, p, sizeof v);
        return v;
    } else {
        using Bits = same_width_unsigned<T>;
        return std::bit_cast<T>(static_cast<Bits>(load_unsigned_le(p, static_cast<int>(sizeof(T)))));
    }
}

inline std::uint16_t load_u16(const std::byte* p)
{
    return load_le<std::uint16_t>(p);
}
inline std::uint32_t load_u32(const std::byte* p)
{
    return load_le<std::uint32_t>(p);
}
inline std::uint64_t load_u64(const std::byte* p)
{
    return load_le<std::uint64_t>(p);
}
inline std::int32_t load_i32(const std::byte* p)
{
    return load_le<std::int32_t>(p);
}
inline double load_f64(const std::byte* p)
{
    return load_le<double>(p);
}

// Overwrites 4 bytes at `offset` with a little-endian u32.
inline void store_u32(std::span<std::byte> bytes, std::size_t offset, std::uint32_t v)
{
    for (int k = 0; k < 4; ++k) bytes[offset + k] = static_cast<std::byte>((v >> (8 * k)) & 0xFFu);
}
// Overwrites 8 bytes at `offset` with a little-endian u64.
inline void store_u64(std::span<std::byte> bytes, std::size_t offset, std::uint64_t v)
{
    for (int k = 0; k < 8; ++k) bytes[offset + k] = static_cast<std::byte>((v >> (8 * k)) & 0xFFu);
}

} // namespace meko::detail
