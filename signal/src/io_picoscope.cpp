// PicoScope (PC software): "Time;Channel A;Channel B" over "(ms);(V);(mV)", usually a blank line,
// then the samples. Separator and decimal mark follow the PC's locale (';' and ',' in much of
// Europe, ',' and '.' in English); each channel has its own unit.
#include "io_layout.hpp"
#include "io_units.hpp"

namespace benderlab::signal::io::detail {

Layout parse_picoscope(const Input& in) {
  Layout layout;
  layout.kind = LayoutKind::picoscope;
  if (in.head.size() < 2)
    in.fail(2, 1, "a row of units in parentheses under the column names", "the end of the file");
  const HeadRow& names = in.head[0];
  const HeadRow& units = in.head[1];
  layout.channels_line = names.line.number;
  layout.time_field = 0;
  layout.seconds_per_time_unit = seconds_per_unit_cell(in, units, 0);
  start_data_after(layout, in, 1);
  for (std::size_t k = 1; k < names.cells.size(); ++k)
    if (!names.cell(k).empty())
      layout.channels.push_back({k, std::string(names.cell(k)), normalise_unit(units.cell(k))});
  return layout;
}

} // namespace benderlab::signal::io::detail
