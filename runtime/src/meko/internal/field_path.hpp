#pragma once

// Field names in error messages, spelt as the JSON forms spell them ("bodies[2].position").

#include <cstddef>
#include <string>
#include <string_view>

namespace meko::detail {

// "parent.key", or "key" at the top level.
std::string member_path(const std::string& parent, std::string_view key);
// "parent[index]".
std::string index_path(const std::string& parent, std::size_t index);

} // namespace meko::detail
