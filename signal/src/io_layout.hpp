#pragma once
// What the readers share between recognising a layout, reading its header and reading its data:
// the file's first lines split into cells (Head), what a header parser learnt (Layout), and the
// per-vendor header parsers themselves.
#include "benderlab/signal/io/read_options.hpp"
#include "io_text.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace benderlab::signal::io::detail {

enum class LayoutKind {
  tektronix_tds,
  tektronix_mso,
  keysight,
  rigol,
  siglent,
  picoscope,
  generic
};

std::string_view layout_name(LayoutKind kind) noexcept; // "tektronix-tds", ... (detect_layout)
std::string_view vendor_name(LayoutKind kind) noexcept; // "tektronix", ... (SourceInfo::vendor)

// One of the first lines of a file, split into cells.
struct HeadRow {
  Line line;
  std::vector<Cell> cells;
  std::size_t next_offset = 0; // where the following line starts

  std::string_view cell(std::size_t index) const noexcept {
    return index < cells.size() ? cells[index].text : std::string_view();
  }
  std::size_t column(std::size_t index) const noexcept { // of the cell, or just past the line
    return index < cells.size() ? cells[index].column : end_column(line.text);
  }
};
using Head = std::vector<HeadRow>;

// Headers are short: every layout's header fits in this many lines.
inline constexpr std::size_t head_lines = 64;
Head read_head(std::string_view text, char delimiter);

LayoutKind detect_layout_kind(const Head& head);

// The text being read and what is known before its layout is.
struct Input {
  std::string_view text; // without a byte-order mark
  std::string file;      // for messages and SourceInfo
  char delimiter = ',';
  Head head;
  const ReadOptions& options;

  [[noreturn]] void fail(std::size_t line, std::size_t column, std::string expected,
                         std::string found) const;
  [[noreturn]] void fail(const HeadRow& row, std::size_t cell, std::string expected) const;
};

struct ColumnLayout {
  std::size_t field = 0; // 0-based cell index in a data row
  std::string name;
  std::string unit; // normalised spelling
};

struct Position {
  std::size_t line = 0;
  std::size_t column = 0;
};

// What a header parser learnt about where the data are and what they mean.
struct Layout {
  LayoutKind kind = LayoutKind::generic;
  std::size_t data_offset = 0;   // byte offset of the first data row
  std::size_t data_line = 1;     // its line number
  std::size_t channels_line = 1; // the line that names the channels, for messages
  std::vector<ColumnLayout> channels;

  // Time base: a time column, or a header t0/dt (with sample numbers, or none).
  std::optional<std::size_t> time_field;
  double seconds_per_time_unit = 1.0;
  std::optional<std::size_t> sequence_field; // Rigol's sample numbers
  std::optional<double> t0_s;
  std::optional<double> dt_s;

  std::optional<double> trigger_sample;     // trigger position as a sample index (Tektronix)
  std::optional<std::size_t> declared_rows; // record length the header promises
  Position declared_rows_at;
  bool incomplete_last_rows_allowed = false; // Keysight ends shorter channels with empty cells
  std::string model;
  std::vector<std::string> assumptions; // SourceInfo::assumptions
};

// Header helpers shared by the parsers.
const HeadRow* find_key(const Head& head, std::string_view key, std::size_t end_row);
double number_cell(const Input& in, const HeadRow& row, std::size_t cell, std::string_view what);
double seconds_per_unit_cell(const Input& in, const HeadRow& row, std::size_t cell);
// Data start at the first non-blank line after head[row].
void start_data_after(Layout& layout, const Input& in, std::size_t row);

Layout parse_tektronix_tds(const Input& in);
Layout parse_tektronix_mso(const Input& in);
Layout parse_keysight(const Input& in);
Layout parse_rigol(const Input& in);
Layout parse_siglent(const Input& in);
Layout parse_picoscope(const Input& in);
Layout parse_generic(const Input& in);

} // namespace benderlab::signal::io::detail
