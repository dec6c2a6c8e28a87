// Recognises a layout from the first lines of a file. Each test looks for what only that layout
// writes; the tests run from the most specific to the least, and anything else is a generic table.
#include "benderlab/signal/io/scope_reader.hpp"
#include "io_layout.hpp"
#include "io_number.hpp"
#include "io_units.hpp"

#include <algorithm>
#include <initializer_list>

namespace benderlab::signal::io::detail {

namespace {

bool has_cell(const HeadRow& row, std::string_view text) {
  return std::any_of(row.cells.begin(), row.cells.end(),
                     [&](const Cell& c) { return iequals(c.text, text); });
}

bool has_key_before(const Head& head, std::size_t row,
                    std::initializer_list<std::string_view> keys) {
  return std::any_of(keys.begin(), keys.end(),
                     [&](std::string_view key) { return find_key(head, key, row) != nullptr; });
}

// Row index of the first row after the first whose first cell is `label`, if any.
std::optional<std::size_t> row_starting_with(const Head& head, std::string_view label) {
  for (std::size_t r = 1; r < head.size(); ++r)
    if (head[r].cells.size() >= 2 && iequals(head[r].cell(0), label)) return r;
  return std::nullopt;
}

// Metadata key/value in columns 1-2 beside the first samples in columns 4-5.
bool is_tektronix_tds(const Head& head) {
  const HeadRow& first = head[0];
  return first.cells.size() >= 5 && !first.cell(0).empty() && !is_number(first.cell(0), '.') &&
         first.cell(2).empty() && is_number(first.cell(3), '.') && is_number(first.cell(4), '.');
}

bool is_keysight(const Head& head) { return iequals(head[0].cell(0), "x-axis"); }

bool is_rigol(const Head& head) {
  if (has_cell(head[0], "Start") && has_cell(head[0], "Increment")) return true;
  return head.size() >= 2 && iequals(head[0].cell(0), "X") &&
         (iequals(head[1].cell(0), "Sequence") || seconds_per_unit(head[1].cell(0)).has_value());
}

// "Time,Channel A,..." over "(ms),(V),...": every unit in parentheses.
bool is_picoscope(const Head& head) {
  if (head.size() < 2 || !iequals(head[0].cell(0), "Time") || head[1].cells.size() < 2)
    return false;
  return std::all_of(head[1].cells.begin(), head[1].cells.end(), [](const Cell& c) {
    return c.text.empty() || (c.text.size() >= 2 && c.text.front() == '(' && c.text.back() == ')');
  });
}

bool is_tektronix_mso(const Head& head) {
  const auto time_row = row_starting_with(head, "TIME");
  return time_row && has_key_before(head, *time_row,
                                    {"Model", "Waveform Type", "Record Length", "Sample Interval"});
}

bool is_siglent(const Head& head) {
  const auto unit_row = row_starting_with(head, "Second");
  return unit_row && has_key_before(head, *unit_row,
                                    {"Source", "Record Length", "Sample Interval", "Sample Rate",
                                     "Vertical Units", "Vertical Scale"});
}

} // namespace

LayoutKind detect_layout_kind(const Head& head) {
  if (head.empty()) return LayoutKind::generic;
  if (is_tektronix_tds(head)) return LayoutKind::tektronix_tds;
  if (is_keysight(head)) return LayoutKind::keysight;
  if (is_rigol(head)) return LayoutKind::rigol;
  if (is_picoscope(head)) return LayoutKind::picoscope;
  if (is_tektronix_mso(head)) return LayoutKind::tektronix_mso;
  if (is_siglent(head)) return LayoutKind::siglent;
  return LayoutKind::generic;
}

} // namespace benderlab::signal::io::detail

namespace benderlab::signal::io {

std::string detect_layout(std::string_view text) {
  std::string storage;
  text = detail::normalised_text(text, storage);
  const detail::Head head = detail::read_head(text, detail::sniff_delimiter(text));
  return std::string(detail::layout_name(detail::detect_layout_kind(head)));
}

} // namespace benderlab::signal::io
