#include "meko/asset.hpp"
#include "meko/internal/file_io.hpp"
#include "meko/raster/png.hpp"

namespace meko::raster {

void write_png(const std::filesystem::path& path, const Image& image)
{
    write_file_atomically(path, encode_png(image));
}

Image read_png(const std::filesystem::path& path)
{
    return decode_png(read_file_bytes(path), path.string());
}

} // namespace meko::raster
