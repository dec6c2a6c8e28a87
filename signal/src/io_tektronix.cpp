// Tektronix layouts.
// TDS/TBS: one file per channel; 18 or so key/value rows in columns 1-2 share their lines with the
// first samples, which are always in columns 4 (time) and 5 (value).
// MSO/DPO/MDO: a key/value block with one value per channel, then "TIME,CH1,CH2" and the samples.
#include "io_layout.hpp"
#include "io_units.hpp"

#include <cmath>

namespace benderlab::signal::io::detail {

namespace {

constexpr std::size_t tds_time_field = 3;
constexpr std::size_t tds_value_field = 4;

std::size_t record_length(const Input& in, const HeadRow& row) {
  const double length = number_cell(in, row, 1, "the record length");
  if (length < 1.0 || length != std::floor(length) || length > 1e12)
    in.fail(row, 1, "a whole number of samples for the record length");
  return static_cast<std::size_t>(length);
}

} // namespace

Layout parse_tektronix_tds(const Input& in) {
  Layout layout;
  layout.kind = LayoutKind::tektronix_tds;
  layout.data_offset = 0;
  layout.data_line = 1;
  layout.time_field = tds_time_field;

  const std::size_t rows = in.head.size();
  const HeadRow* source = find_key(in.head, "Source", rows);
  if (source == nullptr)
    in.fail(1, 1, "a 'Source' row naming the channel in columns 1-2",
            "none in the first " + std::to_string(rows) + " lines");
  layout.channels_line = source->line.number;
  ColumnLayout channel{tds_value_field, std::string(source->cell(1)), ""};
  if (const HeadRow* units = find_key(in.head, "Vertical Units", rows))
    channel.unit = normalise_unit(units->cell(1));
  layout.channels.push_back(channel);

  if (const HeadRow* units = find_key(in.head, "Horizontal Units", rows))
    layout.seconds_per_time_unit = seconds_per_unit_cell(in, *units, 1);
  if (const HeadRow* length = find_key(in.head, "Record Length", rows)) {
    layout.declared_rows = record_length(in, *length);
    layout.declared_rows_at = {length->line.number, length->column(1)};
  }
  // "Trigger Point" is the sample index of the trigger, not a time.
  if (const HeadRow* trigger = find_key(in.head, "Trigger Point", rows))
    layout.trigger_sample = number_cell(in, *trigger, 1, "the trigger point (a sample index)");
  if (const HeadRow* model = find_key(in.head, "Model Number", rows))
    layout.model = std::string(model->cell(1));
  return layout;
}

Layout parse_tektronix_mso(const Input& in) {
  Layout layout;
  layout.kind = LayoutKind::tektronix_mso;
  std::size_t time_row = 0;
  while (time_row < in.head.size() && !iequals(in.head[time_row].cell(0), "TIME")) ++time_row;
  if (time_row == in.head.size())
    in.fail(1, 1, "a 'TIME,CH1,...' row naming the columns",
            "none in the first " + std::to_string(in.head.size()) + " lines");
  const HeadRow& names = in.head[time_row];
  layout.channels_line = names.line.number;
  layout.time_field = 0;
  start_data_after(layout, in, time_row);

  const HeadRow* units = find_key(in.head, "Vertical Units", time_row);
  // Only the analog block: digital columns of an MDO come after an empty cell or a second TIME.
  for (std::size_t k = 1; k < names.cells.size(); ++k) {
    const std::string_view name = names.cell(k);
    if (name.empty() || iequals(name, "TIME")) break;
    layout.channels.push_back(
        {k, std::string(name), units ? normalise_unit(units->cell(k)) : std::string()});
  }
  if (const HeadRow* horizontal = find_key(in.head, "Horizontal Units", time_row))
    layout.seconds_per_time_unit = seconds_per_unit_cell(in, *horizontal, 1);
  // "Zero Index" is the sample index of time zero, which Tektronix puts at the trigger.
  if (const HeadRow* zero = find_key(in.head, "Zero Index", time_row))
    layout.trigger_sample = number_cell(in, *zero, 1, "the zero index (a sample index)");
  if (const HeadRow* model = find_key(in.head, "Model", time_row))
    layout.model = std::string(model->cell(1));
  return layout;
}

} // namespace benderlab::signal::io::detail
