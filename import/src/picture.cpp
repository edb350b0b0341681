// The picture each imported hull records as its texture: the sprite itself, or an SVG's rendering
// written as a PNG (stb_image_write, from Debian's libstb like the decoder) beside the hull file.

#include <stb_image_write.h>

#include "meko/error.hpp"
#include "meko/import/import.hpp"
#include "meko/internal/file_io.hpp"

namespace meko::import {
namespace {

namespace fs = std::filesystem;

void append_bytes(void* context, void* data, int size)
{
    auto* out = static_cast<std::vector<std::byte>*>(context);
    const auto* bytes = static_cast<const std::byte*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

// `file`'s path from `folder`, both made absolute, in '/' form.
std::string relative_reference(const fs::path& file, const fs::path& folder)
{
    return fs::relative(fs::absolute(file), fs::absolute(folder)).generic_string();
}

fs::path folder_of(const fs::path& hull_file)
{
    return hull_file.has_parent_path() ? hull_file.parent_path() : fs::path(".");
}

} // namespace

std::vector<std::byte> encode_png(const Picture& picture)
{
    std::vector<std::byte> bytes;
    if (picture.empty() || stbi_write_png_to_func(append_bytes, &bytes, picture.width, picture.height, 4,
                                                  picture.rgba.data(), 4 * picture.width) == 0)
        throw Error("picture", "", "cannot be encoded as PNG");
    return bytes;
}

void attach_pictures(Imported& imported, const fs::path& input, const std::vector<fs::path>& hull_files)
{
    if (imported.texture.width == 0) return;
    const std::vector<std::byte> png =
        imported.picture.empty() ? std::vector<std::byte>{} : encode_png(imported.picture);
    for (std::size_t i = 0; i < imported.hulls.size() && i < hull_files.size(); ++i) {
        meshgen::HullSource& hull = imported.hulls[i];
        hull.texture = imported.texture;
        const fs::path folder = folder_of(hull_files[i]);
        if (png.empty()) {
            hull.texture.image = relative_reference(input, folder);
            continue;
        }
        const fs::path written = folder / (hull.name + ".png");
        write_file_atomically(written, png);
        hull.texture.image = written.filename().generic_string();
    }
}

} // namespace meko::import
