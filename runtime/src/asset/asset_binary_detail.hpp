#pragma once

// Internal entry points shared by the asset readers and writers.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "meko/asset.hpp"

namespace meko::detail {

// Encodes an asset already validated by the caller.
std::vector<std::byte> encode_asset_binary_unchecked(const Asset& asset);
// Encodes an asset already validated by the caller.
std::string encode_asset_json_unchecked(const Asset& asset);
// True when `bytes` start like a binary .meko image rather than JSON text.
bool looks_like_binary_asset(std::span<const std::byte> bytes);

} // namespace meko::detail
