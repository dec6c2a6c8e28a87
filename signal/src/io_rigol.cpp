// Rigol: "X,CH1,CH2,Start,Increment," over "Sequence,Volt,Volt,-2.6e-06,2e-09", then rows of a
// sample number and values. The time is not stored per row: t = Start + n * Increment. The X
// column may be missing, or hold times (its unit a time unit) on scopes that write them.
#include "io_layout.hpp"
#include "io_units.hpp"

namespace benderlab::signal::io::detail {

namespace {

std::optional<std::size_t> index_of(const HeadRow& row, std::string_view label) {
  for (std::size_t k = 0; k < row.cells.size(); ++k)
    if (iequals(row.cells[k].text, label)) return k;
  return std::nullopt;
}

} // namespace

Layout parse_rigol(const Input& in) {
  Layout layout;
  layout.kind = LayoutKind::rigol;
  if (in.head.size() < 2)
    in.fail(2, 1, "a row of units under the column names", "the end of the file");
  const HeadRow& names = in.head[0];
  const HeadRow& units = in.head[1];
  layout.channels_line = names.line.number;
  start_data_after(layout, in, 1);

  const auto start = index_of(names, "Start");
  const auto increment = index_of(names, "Increment");
  if (start && increment) {
    layout.t0_s = number_cell(in, units, *start, "Start (the time of sample 0, s)");
    layout.dt_s = number_cell(in, units, *increment, "Increment (the sample interval, s)");
    if (!(*layout.dt_s > 0.0))
      in.fail(units, *increment, "a positive Increment (the sample interval, s)");
  }
  const bool x_column = iequals(names.cell(0), "X");
  if (x_column) {
    if (iequals(units.cell(0), "Sequence"))
      layout.sequence_field = 0;
    else if (!layout.dt_s) { // times in the X column are only needed without Start/Increment
      layout.time_field = 0;
      layout.seconds_per_time_unit = seconds_per_unit_cell(in, units, 0);
    }
  }
  if (!layout.dt_s && !layout.time_field)
    in.fail(names, names.cells.size(), "'Start' and 'Increment' columns or a time column 'X'");

  for (std::size_t k = x_column ? 1 : 0; k < names.cells.size(); ++k) {
    if (names.cell(k).empty() || k == start || k == increment) continue;
    layout.channels.push_back({k, std::string(names.cell(k)), normalise_unit(units.cell(k))});
  }
  return layout;
}

} // namespace benderlab::signal::io::detail
