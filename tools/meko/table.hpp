#pragma once

// Plain-text tables with aligned columns, for compare and inspect.

#include <iosfwd>
#include <string>
#include <vector>

namespace meko::cli {

// Rows of cells; the first row is the header. The first column is left-aligned, others right.
class Table {
public:
    // Appends a row; rows may have different lengths (missing cells print empty).
    void add_row(std::vector<std::string> cells);
    // Writes the table with columns padded to their widest cell and a rule under the header.
    void print(std::ostream& out) const;

private:
    std::vector<std::vector<std::string>> mRows;
};

// A number with `digits` significant digits, as tables show it.
std::string format_number(double value, int digits = 4);

} // namespace meko::cli
