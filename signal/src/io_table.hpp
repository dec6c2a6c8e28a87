#pragma once
// The data rows of a scope file read into columns: the hot loop of every reader.
#include "io_layout.hpp"

#include <cstddef>
#include <vector>

namespace benderlab::signal::io::detail {

struct Columns {
  std::vector<double> time;                  // in the file's time unit; empty without a time column
  std::vector<double> sequence;              // Rigol sample numbers; empty without them
  std::vector<std::vector<double>> channels; // one per layout channel, in the file's units
  std::size_t rows = 0;
};

// Reads every row from layout.data_offset on. Row i is line layout.data_line + i: a blank line is
// allowed only after the last row. Throws ReadError for a cell that is no finite number, a
// missing cell, or a blank line between rows.
Columns read_columns(const Input& in, const Layout& layout, char decimal_mark);

// The cell `field` of data row `row`, found again for a message about it (slow: scans the rows).
Cell find_data_cell(const Input& in, const Layout& layout, std::size_t row, std::size_t field);

} // namespace benderlab::signal::io::detail
