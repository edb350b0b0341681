#include <cctype>

#include "asset/asset_binary_detail.hpp"
#include "meko/asset.hpp"
#include "meko/internal/file_io.hpp"

namespace meko {

Asset read_asset(const std::filesystem::path& path)
{
    const std::vector<std::byte> bytes = read_file_bytes(path);
    const std::string source = path.string();
    if (detail::looks_like_binary_asset(bytes) || bytes.empty()) return decode_asset_binary(bytes, source);
    std::size_t first = 0;
    while (first < bytes.size() && std::isspace(std::to_integer<unsigned char>(bytes[first]))) ++first;
    if (first < bytes.size() && bytes[first] == std::byte{'{'})
        return decode_asset_json(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                                 source);
    // Neither form: the binary decoder reports the wrong magic bytes.
    return decode_asset_binary(bytes, source);
}

void write_asset(const Asset& asset, const std::filesystem::path& path, AssetFormat format)
{
    validate_asset(asset, path.string());
    if (format == AssetFormat::binary)
        write_file_atomically(path, detail::encode_asset_binary_unchecked(asset));
    else
        write_file_atomically(path, detail::encode_asset_json_unchecked(asset));
}

} // namespace meko
