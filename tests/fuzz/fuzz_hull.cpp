// Fuzz target: the .hull.json decoder. Any text gives a validated hull source or a meko::Error; a
// decoded source encodes back to text that decodes to the same source.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    meko::meshgen::HullSource source;
    try {
        source = meko::meshgen::decode_hull_json(meko::fuzz::as_text(data, size), "fuzz.hull.json");
    } catch (const meko::Error&) {
        return 0;
    }
    const std::string encoded = meko::meshgen::encode_hull_json(source);
    const meko::meshgen::HullSource again = meko::meshgen::decode_hull_json(encoded, "re-encoded");
    meko::fuzz::check(meko::meshgen::encode_hull_json(again) == encoded,
                      "hull re-encoding is not a fixed point");
    return 0;
}
