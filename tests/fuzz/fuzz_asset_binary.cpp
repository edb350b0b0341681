// Fuzz target: the binary .meko decoder. Any bytes give a validated asset or a meko::Error; a
// decoded asset encodes back to bytes that decode to the same asset.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"

namespace {

// Decodes `bytes`; when they are an asset, checks that encoding is a fixed point.
void decode_and_round_trip(std::span<const std::byte> bytes)
{
    meko::Asset asset;
    try {
        asset = meko::decode_asset_binary(bytes, "fuzz.meko");
    } catch (const meko::Error&) {
        return;
    }
    const std::vector<std::byte> encoded = meko::encode_asset_binary(asset);
    const meko::Asset again = meko::decode_asset_binary(encoded, "re-encoded");
    meko::fuzz::check(meko::encode_asset_binary(again) == encoded, "binary re-encoding is not a fixed point");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const auto bytes = meko::fuzz::as_bytes(data, size);
    decode_and_round_trip(bytes);                             // the checksum must catch corruption
    decode_and_round_trip(meko::fuzz::with_valid_crc(bytes)); // and the parser behind it the rest
    return 0;
}
