// Fuzz target: the .scene.json decoder. Any text gives a validated scene or a meko::Error; a decoded
// scene encodes back to text that decodes to the same scene.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "meko/error.hpp"
#include "meko/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    meko::Scene scene;
    try {
        scene = meko::decode_scene_json(meko::fuzz::as_text(data, size), "fuzz.scene.json");
    } catch (const meko::Error&) {
        return 0;
    }
    const std::string encoded = meko::encode_scene_json(scene);
    const meko::Scene again = meko::decode_scene_json(encoded, "re-encoded");
    meko::fuzz::check(meko::encode_scene_json(again) == encoded, "scene re-encoding is not a fixed point");
    return 0;
}
