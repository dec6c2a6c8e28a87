// Generic CSV/TSV tables, such as write_trace_csv produces or a spreadsheet exports. Without
// options: an optional header row (any cell that is no number), an optional units row under it,
// the first column is the time when there are two or more columns, units come from the units row
// or from "NAME [UNIT]" / "NAME (UNIT)" headers (and "time_ms" style names for the time column).
// Every guess can be overridden by ReadOptions.
#include "io_layout.hpp"
#include "io_number.hpp"
#include "io_units.hpp"

#include <algorithm>
#include <stdexcept>

namespace benderlab::signal::io::detail {

namespace {

// A spreadsheet's or scope's mark of a missing or invalid value. A first row that holds one among
// numbers is a data row (whose mark is then refused where it stands), not a header that would take
// the first samples with it.
bool is_missing_value_mark(std::string_view cell) {
  for (const std::string_view mark : {"#N/A", "N/A", "NaN", "-NaN", "inf", "-inf", "+inf", "#VALUE!", "#DIV/0!", "#NUM!"})
    if (iequals(cell, mark)) return true;
  return false;
}

bool is_numeric_row(const HeadRow& row) {
  return std::all_of(row.cells.begin(), row.cells.end(), [](const Cell& c) {
    return c.text.empty() || is_number(c.text, '.') || is_number(c.text, ',') || is_missing_value_mark(c.text);
  });
}

// Cells of the row up to its last non-empty one (a trailing delimiter adds no column).
std::size_t used_cells(const HeadRow& row) {
  std::size_t n = row.cells.size();
  while (n > 0 && row.cells[n - 1].text.empty()) --n;
  return n;
}

// The unit in a time column's header: "time [ms]", "t (us)", or "time_ms".
std::string_view time_unit_in_name(std::string_view name) {
  const NameAndUnit split = split_name_and_unit(name);
  if (!split.unit.empty()) return split.unit;
  const std::size_t underscore = name.rfind('_');
  if (underscore != std::string_view::npos && seconds_per_unit(name.substr(underscore + 1)))
    return name.substr(underscore + 1);
  return {};
}

std::optional<std::size_t> choose_time_field(const Input& in, const HeadRow& shape,
                                             std::size_t columns) {
  const ReadOptions& options = in.options;
  if (options.time_column && *options.time_column >= 0 && options.dt_s)
    throw std::invalid_argument("read options: give time_column or dt_s, not both");
  if (options.time_column) {
    if (*options.time_column < 0) return std::nullopt;
    const auto field = static_cast<std::size_t>(*options.time_column);
    if (field >= columns)
      in.fail(shape.line.number, shape.column(columns),
              "a time column at field " + std::to_string(field + 1) + " (options.time_column)",
              std::to_string(columns) + " columns");
    return field;
  }
  if (options.dt_s || columns < 2) return std::nullopt;
  return 0;
}

// The time column's unit from the options, a units row or the header; else seconds, noted in
// `assumptions` (a PicoScope export without its header lines is in ms: read as s, 1000x off).
double time_unit_seconds(const Input& in, const HeadRow* names, const HeadRow* units, std::size_t field,
                         std::vector<std::string>& assumptions) {
  if (in.options.time_unit) {
    const auto seconds = seconds_per_unit(*in.options.time_unit);
    if (!seconds)
      throw std::invalid_argument("read options: time_unit '" + *in.options.time_unit +
                                  "' is no time unit (s, ms, us, ns, ps)");
    return *seconds;
  }
  if (units) return seconds_per_unit_cell(in, *units, field);
  if (names && !time_unit_in_name(names->cell(field)).empty()) {
    const auto seconds = seconds_per_unit(time_unit_in_name(names->cell(field)));
    if (!seconds) in.fail(*names, field, "a time unit (s, ms, us, ns, ps) in the time header");
    return *seconds;
  }
  assumptions.emplace_back("time_unit_assumed_s");
  return 1.0;
}

} // namespace

Layout parse_generic(const Input& in) {
  Layout layout;
  layout.kind = LayoutKind::generic;
  std::size_t first = 0;
  while (first < in.head.size() && is_blank(in.head[first].line.text)) ++first;
  if (first == in.head.size())
    in.fail(1, 1, "a header or data row",
            "no text in the first " + std::to_string(first) + " lines");

  const HeadRow& top = in.head[first];
  const bool has_header = in.options.has_header.value_or(!is_numeric_row(top));
  const HeadRow* names = has_header ? &top : nullptr;
  const HeadRow* units = nullptr;
  if (has_header && first + 1 < in.head.size() && !is_blank(in.head[first + 1].line.text) &&
      !is_numeric_row(in.head[first + 1]))
    units = &in.head[first + 1];
  if (has_header) {
    start_data_after(layout, in, units ? first + 1 : first);
  } else {
    layout.data_offset = top.line.offset;
    layout.data_line = top.line.number;
  }
  layout.channels_line = top.line.number;

  const std::size_t columns = used_cells(top);
  layout.time_field = choose_time_field(in, top, columns);
  if (layout.time_field) {
    layout.seconds_per_time_unit = time_unit_seconds(in, names, units, *layout.time_field, layout.assumptions);
  } else if (in.options.dt_s) {
    layout.t0_s = 0.0;
    layout.dt_s = *in.options.dt_s;
  } else {
    in.fail(top.line.number, 1, "a time column, or options.dt_s for a table without one",
            std::to_string(columns) + (columns == 1 ? " column" : " columns and time_column -1"));
  }

  for (std::size_t k = 0; k < columns; ++k) {
    if (k == layout.time_field) continue;
    const NameAndUnit header = names ? split_name_and_unit(names->cell(k)) : NameAndUnit{};
    std::string name(header.name);
    if (name.empty()) name = "CH" + std::to_string(layout.channels.size() + 1);
    const std::string unit = units ? normalise_unit(units->cell(k)) : normalise_unit(header.unit);
    layout.channels.push_back({k, std::move(name), unit});
  }
  return layout;
}

} // namespace benderlab::signal::io::detail
