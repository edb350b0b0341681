#pragma once

// The part of validate_asset a World needs (world.cpp): everything the simulation reads, without
// the text fields (name, generator, parameters), and with the caller's scratch, so that adding a
// body allocates nothing once the world has held one as large.

#include <cstdint>
#include <string_view>
#include <vector>

#include "meko/asset.hpp"

namespace meko::detail {

void validate_asset_for_world(const Asset& asset, std::string_view source, std::vector<std::uint8_t>& seen);

} // namespace meko::detail
