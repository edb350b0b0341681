#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "meko/raster/image.hpp"
#include "meko/render_geometry.hpp"
#include "meko/scene.hpp"
#include "meko/vec2.hpp"

namespace meko::raster {

// The colour of `texture` at texture coordinate `uv` (u right, v down, 1 = the picture's width or
// height; texel (i, j) has its centre at ((i + 0.5) / width, (j + 0.5) / height)), bilinearly
// filtered with premultiplied alpha and returned straight, clamped to the picture's edge texels.
Rgba sample_bilinear(const Image& texture, Vec2 uv);

// Fills triangles given as index triples into `points` (pixel coordinates) with `texture`, each
// point's texture coordinate in `coords`: every pixel whose centre lies inside a triangle gets the
// texture at the coordinate interpolated there, blended over the image with its straight alpha.
// Pixel centres on an edge belong to one triangle only (the top-left rule), so a mesh's triangles
// cover the pixels of its area once, without gaps or double blending. Deterministic.
void fill_textured_triangles(Image& target, std::span<const Vec2> points, std::span<const Vec2> coords,
                             std::span<const std::uint32_t> indices, const Image& texture);

// The folder each picture of a world's render geometry (RenderGeometryBuilder::add_world) is
// relative to: the asset file's folder of the first body that shows it. The world's bodies must be
// the scene's, in its order (as load_world makes them).
std::vector<std::filesystem::path> texture_folders(const Scene& scene, const World& world,
                                                   const RenderGeometry& geometry);

// The pictures of a render geometry's textures (RenderGeometry::textures), read as PNG files:
// picture k from folders[k] / references[k]. Throws meko::Error naming the file when one cannot be
// read.
std::vector<Image> read_textures(std::span<const std::string> references,
                                 std::span<const std::filesystem::path> folders);

} // namespace meko::raster
