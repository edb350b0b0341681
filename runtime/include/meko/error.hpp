#pragma once

#include <stdexcept>
#include <string>

namespace meko {

// The runtime's error: names the input (file or buffer), the field or index, and the problem.
// what() is the one line shown to users: "<source>: <field>: <problem>".
class Error : public std::runtime_error {
public:
    Error(std::string source, std::string field, std::string problem);

    // The file path or buffer name the error is about; may be empty.
    const std::string& source() const { return mSource; }
    // The field, index or position inside the source (e.g. "springs[12].i"); may be empty.
    const std::string& field() const { return mField; }
    // What is wrong, in words.
    const std::string& problem() const { return mProblem; }

private:
    std::string mSource;
    std::string mField;
    std::string mProblem;
};

} // namespace meko
