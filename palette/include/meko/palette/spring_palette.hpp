#pragma once

// The colours of spring kinds and fill triangles, shared by every picture meko draws of a mesh:
// hull springs dark blue, internal springs green, external springs orange (dashed where the
// renderer can dash), fill triangles pale blue.

#include <array>
#include <cstdint>

#include "meko/asset.hpp"

namespace meko::palette {

// An 8-bit-per-channel colour, straight alpha.
struct Colour {
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;
    std::uint8_t a = 255;
};

// Indexed by SpringKind: hull, internal, external.
inline constexpr std::array<Colour, spring_kind_count> spring_colours{
    Colour{38, 70, 110, 255}, Colour{40, 150, 80, 255}, Colour{230, 120, 20, 255}};

inline constexpr Colour spring_colour(SpringKind kind)
{
    return spring_colours[static_cast<std::size_t>(kind)];
}

// Whether springs of `kind` are drawn dashed (external springs lie outside the body).
inline constexpr bool dashed(SpringKind kind)
{
    return kind == SpringKind::external;
}

// Fill triangles: pale blue, translucent.
inline constexpr Colour triangle_fill{120, 160, 210, 70};

} // namespace meko::palette
