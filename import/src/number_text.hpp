#pragma once

// A number as the importer's messages print it (an ostream's default format: 0.5, 1e-06).

#include <sstream>
#include <string>

namespace meko::import {

inline std::string number(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

} // namespace meko::import
