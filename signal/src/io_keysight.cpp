// Keysight/Agilent InfiniiVision: "x-axis,1,2" over "second,Volt,Volt", then time and values in
// engineering notation. Digital channels and bus columns (D0..., BUS1 with hex words) are not
// analog signals and are skipped; a channel with a shorter record ends in empty cells.
#include "io_layout.hpp"
#include "io_units.hpp"

#include <cctype>

namespace benderlab::signal::io::detail {

namespace {

bool starts_with_ignoring_case(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && iequals(text.substr(0, prefix.size()), prefix);
}

bool all_digits(std::string_view text) {
  for (const char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return !text.empty();
}

bool is_digital_column(std::string_view name) {
  if (name.empty()) return false;
  return starts_with_ignoring_case(name, "BUS") ||
         ((name.front() == 'D' || name.front() == 'd') && all_digits(name.substr(1)));
}

} // namespace

Layout parse_keysight(const Input& in) {
  Layout layout;
  layout.kind = LayoutKind::keysight;
  if (in.head.size() < 2)
    in.fail(2, 1, "a row of units under the column names", "the end of the file");
  const HeadRow& names = in.head[0];
  const HeadRow& units = in.head[1];
  layout.channels_line = names.line.number;
  layout.time_field = 0;
  layout.seconds_per_time_unit = seconds_per_unit_cell(in, units, 0);
  layout.incomplete_last_rows_allowed = true;
  start_data_after(layout, in, 1);

  for (std::size_t k = 1; k < names.cells.size(); ++k) {
    const std::string_view name = names.cell(k);
    const auto unit = known_unit(units.cell(k));
    if (name.empty() || !unit || is_digital_column(name)) continue;
    layout.channels.push_back({k, std::string(name), *unit});
  }
  return layout;
}

} // namespace benderlab::signal::io::detail
