#pragma once

// The fuzz target `mesh`'s input decoding (tests/fuzz/fuzz_mesh.cpp), shared with the meshgen unit
// tests that replay its findings (tests/meshgen/fuzz_findings_test.cpp).
//
// Input: byte 0 the polygon's kind, byte 1 the meshing options, byte 2 the scale and position, the
// rest the vertices (kinds below).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "meko/meshgen/meshgen.hpp"
#include "meko/vec2.hpp"

namespace meko::fuzz {

inline constexpr std::size_t max_mesh_vertices = 40; // keeps one input well under a second

// Kind 0: vertices straight from byte pairs on a small integer grid (any polygon: crossing,
// touching, collinear, duplicated, either orientation).
inline std::vector<meko::Vec2> grid_polygon(std::span<const std::uint8_t> bytes)
{
    std::vector<meko::Vec2> polygon;
    for (std::size_t i = 0; i + 1 < bytes.size() && polygon.size() < max_mesh_vertices; i += 2)
        polygon.push_back({static_cast<double>(static_cast<std::int8_t>(bytes[i])),
                           static_cast<double>(static_cast<std::int8_t>(bytes[i + 1]))});
    return polygon;
}

// Kind 1: a star-shaped polygon, simple by construction: a radius per byte pair at increasing
// angles (the second byte adds to the angle step), strongly concave when radii alternate.
inline std::vector<meko::Vec2> star_polygon(std::span<const std::uint8_t> bytes)
{
    std::vector<double> steps;
    std::vector<double> radii;
    for (std::size_t i = 0; i + 1 < bytes.size() && radii.size() < max_mesh_vertices; i += 2) {
        radii.push_back(1.0 + bytes[i]);
        steps.push_back(1.0 + bytes[i + 1]);
    }
    double total = 0.0;
    for (double s : steps) total += s;
    std::vector<meko::Vec2> polygon;
    double angle = 0.0;
    for (std::size_t k = 0; k < radii.size(); ++k) {
        polygon.push_back({radii[k] * std::cos(angle), radii[k] * std::sin(angle)});
        angle += 2.0 * std::numbers::pi * steps[k] / total;
    }
    return polygon;
}

// Kind 2: a star polygon with one vertex moved onto another vertex or onto the middle of a
// non-adjacent edge: a polygon that touches itself, which every algorithm must refuse.
inline std::vector<meko::Vec2> touching_polygon(std::span<const std::uint8_t> bytes)
{
    std::vector<meko::Vec2> polygon = star_polygon(bytes.empty() ? bytes : bytes.subspan(1));
    const std::size_t n = polygon.size();
    if (n < 5 || bytes.empty()) return polygon;
    const std::size_t moved = bytes[0] % n;
    const std::size_t target = (moved + 2 + (bytes[0] >> 4) % (n - 3)) % n;
    if ((bytes[0] & 0x08u) != 0)
        polygon[moved] = polygon[target];
    else
        polygon[moved] = 0.5 * (polygon[target] + polygon[(target + 1) % n]);
    return polygon;
}

inline meko::meshgen::HullSource hull_source(std::uint8_t kind, std::uint8_t options, std::uint8_t placement,
                                             std::span<const std::uint8_t> bytes)
{
    meko::meshgen::HullSource source;
    source.name = "fuzz";
    switch (kind % 3) {
    case 0: source.hull = grid_polygon(bytes); break;
    case 1: source.hull = star_polygon(bytes); break;
    default: source.hull = touching_polygon(bytes); break;
    }
    // Powers of two keep the shape exact; the offset moves it far from the origin.
    const double scale = std::ldexp(1.0, (placement & 0x0f) - 8);
    const double offset = (placement & 0x10u) != 0 ? 1.0e4 : 0.0;
    for (meko::Vec2& p : source.hull) p = scale * p + meko::Vec2{offset, -offset};
    meko::meshgen::MeshOptions& o = source.options;
    o.min_angle_deg = 5.0 * (options & 0x07u);
    o.greedy_finish = static_cast<meko::meshgen::GreedyFinish>(((options >> 3) & 0x03u) % 3);
    o.refine_min_angle_deg = (options & 0x20u) != 0 ? 30.0 : 20.7;
    o.resample_spacing = (options & 0x40u) != 0 ? 16.0 * scale : 0.0;
    source.material.mode = (options & 0x80u) != 0 ? meko::meshgen::CoefficientMode::calibrated
                                                  : meko::meshgen::CoefficientMode::raw;
    return source;
}

// The hull source a whole fuzz input (at least 3 bytes) describes.
inline meko::meshgen::HullSource mesh_input(std::span<const std::uint8_t> data)
{
    return hull_source(data[0], data[1], data[2], data.subspan(3));
}

} // namespace meko::fuzz
