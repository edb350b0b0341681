// Fuzz target: the .meko.json decoder. Any text gives a validated asset or a meko::Error; a decoded
// asset encodes back to text that decodes to the same asset.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    meko::Asset asset;
    try {
        asset = meko::decode_asset_json(meko::fuzz::as_text(data, size), "fuzz.meko.json");
    } catch (const meko::Error&) {
        return 0;
    }
    const std::string encoded = meko::encode_asset_json(asset);
    const meko::Asset again = meko::decode_asset_json(encoded, "re-encoded");
    meko::fuzz::check(meko::encode_asset_json(again) == encoded, "JSON re-encoding is not a fixed point");
    meko::fuzz::check(meko::encode_asset_binary(again) == meko::encode_asset_binary(asset),
                      "JSON round trip changed the asset");
    return 0;
}
