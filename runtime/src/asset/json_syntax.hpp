#pragma once

// Checks that text is one JSON object (RFC 8259) without building a document: the asset's
// `parameters` text is validated by runtime_core, which has no JSON parser (docs/formats.md).

#include <string>
#include <string_view>

namespace meko::detail {

// Containers may nest this deep in checked text (an asset or a scene needs 4).
inline constexpr int max_json_nesting = 32;

// What is wrong with `text` as one JSON object, or "" when nothing is: a syntax error ("not JSON
// text: ... at byte 5"), nesting deeper than max_json_nesting (refused at the opening bracket, before
// descending), a key repeated in one object, a number beyond the double range, or a value other than
// an object. Accepts what nlohmann::json accepts, apart from repeated keys and text after a NUL byte
// (nlohmann stops reading there).
std::string json_object_problem(std::string_view text);

} // namespace meko::detail
