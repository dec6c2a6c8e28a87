#include "io_table.hpp"

#include "io_number.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace benderlab::signal::io::detail {

namespace {

// Newlines in the text, counted in blocks of 240 bytes so that each block's count fits in 8 bits:
// the compiler then compares and adds a whole vector of bytes at a time, where std::count widens
// every byte to a 64-bit count and takes several times longer (on 10,000 rows, a fifth of reading).
// 240 is a multiple of 16 bytes: no block ends in a remainder counted byte by byte.
std::size_t count_newlines(std::string_view text) {
  constexpr std::size_t block = 240;
  std::size_t total = 0;
  for (std::size_t at = 0; at < text.size(); at += block) {
    const std::string_view part = text.substr(at, block);
    std::uint8_t count = 0;
    for (const char c : part) count = static_cast<std::uint8_t>(count + (c == '\n'));
    total += count;
  }
  return total;
}

// A cell, as found while the row is read.
struct CellRef {
  std::size_t row = 0;
  std::size_t field = 0;
  std::size_t column = 0;
};

// Reads rows into columns. Where each field goes is looked up in `target_` (nullptr: ignored), so
// the loop does one table lookup and one from_chars per wanted cell and nothing per ignored one
// beyond finding its end.
class ColumnReader {
public:
  ColumnReader(const Input& in, const Layout& layout, char decimal_mark)
      : in_(in), layout_(layout), decimal_(decimal_mark) {}

  Columns run() {
    prepare();
    if (in_.delimiter == blank_run)
      read_rows<true>();
    else
      read_rows<false>();
    finish_incomplete_rows();
    return std::move(columns_);
  }

private:
  void prepare() {
    columns_.channels.resize(layout_.channels.size());
    const auto want = [&](std::size_t field, std::vector<double>* column, std::string label) {
      if (field >= target_.size()) {
        target_.resize(field + 1, nullptr);
        label_.resize(field + 1);
      }
      target_[field] = column;
      label_[field] = "field " + std::to_string(field + 1) + " (" + label + ")";
    };
    if (layout_.time_field) want(*layout_.time_field, &columns_.time, "time");
    if (layout_.sequence_field) want(*layout_.sequence_field, &columns_.sequence, "sample number");
    for (std::size_t c = 0; c < layout_.channels.size(); ++c)
      want(layout_.channels[c].field, &columns_.channels[c],
           "channel '" + layout_.channels[c].name + "'");

    const std::string_view data = in_.text.substr(std::min(layout_.data_offset, in_.text.size()));
    const std::size_t lines = count_newlines(data) + 1;
    for (std::vector<double>* column : target_)
      if (column != nullptr) column->reserve(lines);
  }

  template <bool Blanks>
  void read_rows() {
    const char* p = in_.text.data() + std::min(layout_.data_offset, in_.text.size());
    const char* const text_end = in_.text.data() + in_.text.size();
    std::size_t line = layout_.data_line;
    std::size_t first_blank_line = 0;
    while (p < text_end) {
      const auto* newline =
          static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(text_end - p)));
      const char* const next = newline ? newline + 1 : text_end;
      const char* end = newline ? newline : text_end;
      if (end != p && end[-1] == '\r') --end;
      if (is_blank_line(p, end)) {
        if (first_blank_line == 0) first_blank_line = line;
      } else {
        if (first_blank_line != 0)
          in_.fail(first_blank_line, 1, "a data row (blank lines only after the last row)",
                   "an empty line");
        // A row that ends in a newline has a character there that stops every number scan.
        if (newline)
          read_row<Blanks, false>(p, end, line);
        else
          read_row<Blanks, true>(p, end, line);
      }
      p = next;
      ++line;
    }
  }

  static bool is_blank_line(const char* b, const char* e) noexcept {
    if (b == e) return true;
    if (!is_blank_char(*b)) return false; // the usual case, decided by one byte
    return is_blank(std::string_view(b, static_cast<std::size_t>(e - b)));
  }

  template <bool Blanks>
  bool ends_cell(char c) const noexcept {
    if constexpr (Blanks)
      return is_blank_char(c);
    else
      return c == in_.delimiter;
  }

  // Bounded false: line_end holds a '\n' or '\r' (see parse_short_decimal).
  template <bool Blanks, bool Bounded>
  void read_row(const char* const line_begin, const char* const line_end, std::size_t line) {
    const char* p = line_begin;
    if constexpr (Blanks)
      while (p != line_end && is_blank_char(*p)) ++p;
    bool complete = true;
    std::size_t field = 0;
    for (; field < target_.size(); ++field) {
      const char* cell_end = nullptr;
      if (target_[field] != nullptr && decimal_ == '.') {
        // Nearly every cell is a plain number right up to the delimiter: reading it in the pass
        // that finds the cell's end halves the work per byte. Anything else (blanks, another
        // notation, bad text) takes the general path, which also explains errors.
        double value = 0.0;
        const char* const stop = parse_short_decimal<Bounded>(p, line_end, value);
        if (stop != nullptr && (stop == line_end || ends_cell<Blanks>(*stop))) {
          target_[field]->push_back(value);
          cell_end = stop;
        }
      }
      if (cell_end == nullptr) {
        cell_end = p;
        while (cell_end != line_end && !ends_cell<Blanks>(*cell_end)) ++cell_end;
        if (target_[field] != nullptr) complete &= store(field, p, cell_end, line_begin, line);
      }
      if (cell_end == line_end) {
        ++field;
        break;
      }
      p = cell_end + 1;
      if constexpr (Blanks) {
        while (p != line_end && is_blank_char(*p)) ++p;
        if (p == line_end) {
          ++field;
          break;
        }
      }
    }
    for (; field < target_.size(); ++field) // the line ended before the last wanted cell
      if (target_[field] != nullptr)
        complete &= store_missing(field, static_cast<std::size_t>(line_end - line_begin) + 1, line,
                                  "the end of the line");
    if (complete) last_complete_row_ = columns_.rows;
    ++columns_.rows;
  }

  // Parses one wanted cell that read_row could not take as a plain short decimal; false
  // when it is an empty cell in a row allowed to be incomplete.
  bool store(std::size_t field, const char* b, const char* e, const char* line_begin,
             std::size_t line) {
    double value = 0.0;
    trim_blanks(b, e);
    const NumberStatus status =
        b == e ? NumberStatus::empty : parse_any_number(b, e, decimal_, value);
    if (status == NumberStatus::ok) {
      target_[field]->push_back(value);
      return true;
    }
    const auto column = static_cast<std::size_t>(b - line_begin) + 1;
    if (status == NumberStatus::empty) return store_missing(field, column, line, "an empty cell");
    const NumberProblem problem = describe_number_problem(
        status, std::string_view(b, static_cast<std::size_t>(e - b)), label_[field], decimal_);
    in_.fail(line, column, problem.expected, problem.found);
  }

  bool store_missing(std::size_t field, std::size_t column, std::size_t line,
                     const std::string& found) {
    if (!layout_.incomplete_last_rows_allowed)
      in_.fail(line, column, "a number in " + label_[field], found);
    if (!first_incomplete_) first_incomplete_ = CellRef{columns_.rows, field, column};
    target_[field]->push_back(0.0); // placeholder: incomplete rows are cut off at the end
    return false;
  }

  // Keysight ends a shorter record with empty cells: drop those last rows, but an incomplete row
  // followed by a complete one is a hole in the data.
  void finish_incomplete_rows() {
    if (!first_incomplete_) return;
    const CellRef hole = *first_incomplete_;
    if (last_complete_row_ && *last_complete_row_ > hole.row)
      in_.fail(layout_.data_line + hole.row, hole.column,
               "a number in " + label_[hole.field] + " (only the last rows may be incomplete)",
               "an empty cell");
    for (std::vector<double>* column : target_)
      if (column != nullptr) column->resize(hole.row);
    columns_.rows = hole.row;
  }

  const Input& in_;
  const Layout& layout_;
  const char decimal_;
  Columns columns_;
  std::vector<std::vector<double>*> target_;
  std::vector<std::string> label_;
  std::optional<CellRef> first_incomplete_;
  std::optional<std::size_t> last_complete_row_;
};

} // namespace

Columns read_columns(const Input& in, const Layout& layout, char decimal_mark) {
  return ColumnReader(in, layout, decimal_mark).run();
}

Cell find_data_cell(const Input& in, const Layout& layout, std::size_t row, std::size_t field) {
  LineCursor cursor(in.text, layout.data_offset, layout.data_line);
  Line line;
  for (std::size_t r = 0; r <= row; ++r)
    if (!cursor.next(line)) return Cell{{}, 1};
  const std::vector<Cell> cells = split_cells(line.text, in.delimiter);
  if (field < cells.size()) return cells[field];
  return Cell{{}, end_column(line.text)};
}

} // namespace benderlab::signal::io::detail
