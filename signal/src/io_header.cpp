// Shared pieces of the header parsers: reading the first lines, key lookup, number and unit cells.
#include "io_layout.hpp"

#include "benderlab/signal/io/read_error.hpp"
#include "io_number.hpp"
#include "io_units.hpp"

namespace benderlab::signal::io::detail {

std::string_view layout_name(LayoutKind kind) noexcept {
  switch (kind) {
  case LayoutKind::tektronix_tds: return "tektronix-tds";
  case LayoutKind::tektronix_mso: return "tektronix-mso";
  case LayoutKind::keysight: return "keysight-infiniivision";
  case LayoutKind::rigol: return "rigol";
  case LayoutKind::siglent: return "siglent";
  case LayoutKind::picoscope: return "picoscope";
  case LayoutKind::generic: break;
  }
  return "generic";
}

std::string_view vendor_name(LayoutKind kind) noexcept {
  switch (kind) {
  case LayoutKind::tektronix_tds:
  case LayoutKind::tektronix_mso: return "tektronix";
  case LayoutKind::keysight: return "keysight";
  case LayoutKind::rigol: return "rigol";
  case LayoutKind::siglent: return "siglent";
  case LayoutKind::picoscope: return "picoscope";
  case LayoutKind::generic: break;
  }
  return "generic";
}

Head read_head(std::string_view text, char delimiter) {
  Head head;
  LineCursor cursor(text);
  Line line;
  while (head.size() < head_lines && cursor.next(line))
    head.push_back(HeadRow{line, split_cells(line.text, delimiter), cursor.offset()});
  return head;
}

void Input::fail(std::size_t line, std::size_t column, std::string expected,
                 std::string found) const {
  throw ReadError(file, line, column, std::move(expected), std::move(found));
}

void Input::fail(const HeadRow& row, std::size_t cell, std::string expected) const {
  const bool present = cell < row.cells.size();
  fail(row.line.number, row.column(cell), std::move(expected),
       present ? (row.cells[cell].text.empty() ? "an empty cell" : quoted(row.cells[cell].text))
               : "the end of the line");
}

const HeadRow* find_key(const Head& head, std::string_view key, std::size_t end_row) {
  for (std::size_t r = 0; r < end_row && r < head.size(); ++r)
    if (iequals(head[r].cell(0), key)) return &head[r];
  return nullptr;
}

double number_cell(const Input& in, const HeadRow& row, std::size_t cell, std::string_view what) {
  const std::string_view text = row.cell(cell);
  const char* b = text.data();
  const char* e = text.data() + text.size();
  double value = 0.0;
  if (parse_number(b, e, '.', value) != NumberStatus::ok)
    in.fail(row, cell, "a number for " + std::string(what));
  return value;
}

double seconds_per_unit_cell(const Input& in, const HeadRow& row, std::size_t cell) {
  const auto seconds = seconds_per_unit(row.cell(cell));
  if (!seconds) in.fail(row, cell, "a time unit (s, ms, us, ns, ps, second)");
  return *seconds;
}

void start_data_after(Layout& layout, const Input& in, std::size_t row) {
  std::size_t r = row + 1;
  while (r < in.head.size() && is_blank(in.head[r].line.text)) ++r;
  if (r < in.head.size()) {
    layout.data_offset = in.head[r].line.offset;
    layout.data_line = in.head[r].line.number;
  } else { // header and blank lines fill the head: data (if any) start right after them
    layout.data_offset = in.head[r - 1].next_offset;
    layout.data_line = in.head[r - 1].line.number + 1;
  }
}

} // namespace benderlab::signal::io::detail
