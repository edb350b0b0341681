// Where a baked asset's picture goes: beside the asset file, named after the hull.
#include <algorithm>

#include "meko/error.hpp"
#include "meko/internal/file_io.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen {
namespace {

bool holds(const std::filesystem::path& path, std::span<const std::byte> bytes)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    if (std::filesystem::file_size(path, ec) != bytes.size() || ec) return false;
    const std::vector<std::byte> present = read_file_bytes(path);
    return std::equal(present.begin(), present.end(), bytes.begin(), bytes.end());
}

} // namespace

std::filesystem::path placed_texture_path(const Asset& asset, const std::filesystem::path& asset_file)
{
    const std::string extension = std::filesystem::path(asset.texture.image).extension().string();
    return asset_file.parent_path() / (asset.name + extension);
}

void place_texture(Asset& asset, const std::filesystem::path& hull_folder,
                   const std::filesystem::path& asset_file)
{
    if (!asset.texture.textured()) return;
    const std::filesystem::path picture = hull_folder / std::filesystem::path(asset.texture.image);
    std::vector<std::byte> bytes;
    try {
        bytes = read_file_bytes(picture);
    } catch (const Error& e) {
        throw Error(picture.string(), "texture.image",
                    "the hull's picture cannot be read (" + e.problem() + ")");
    }
    const std::filesystem::path copy = placed_texture_path(asset, asset_file);
    if (!holds(copy, bytes)) write_file_atomically(copy, bytes);
    asset.texture.image = copy.filename().generic_string();
}

} // namespace meko::meshgen
