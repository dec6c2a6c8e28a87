// Siglent SDS: key/value rows, then a units row "Second,Volt" (or "Second,Value"), then time and
// values. The two-line variant has a single key row "Source,CH1"; the full variant has Record
// Length, Sample Interval or Sample Rate, Vertical Units/Scale/Offset..., often with the channel
// before each value ("CH1:0.05").
//
// Unit rule: the units row is written with the data columns, so a unit it names wins over the
// "Vertical Units" stamp, which some firmware leaves stale; only where the row names no unit
// ("Value") is the stamp used. Likewise the time column wins over Sample Interval/Rate.
#include "io_layout.hpp"
#include "io_units.hpp"

#include <cctype>

namespace benderlab::signal::io::detail {

namespace {

struct ChannelStamp {
  std::string_view channel; // "CH1", or empty when the value has no channel in front
  std::string_view value;
};

// "CH1" or "C1", any case.
bool is_channel_label(std::string_view s) {
  std::size_t i = 0;
  if (s.size() >= 2 && iequals(s.substr(0, 2), "CH"))
    i = 2;
  else if (!s.empty() && (s[0] == 'C' || s[0] == 'c'))
    i = 1;
  if (i == 0 || i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

ChannelStamp split_channel_stamp(std::string_view cell) {
  const std::size_t colon = cell.find(':');
  if (colon != std::string_view::npos && is_channel_label(trim(cell.substr(0, colon))))
    return {trim(cell.substr(0, colon)), trim(cell.substr(colon + 1))};
  return {{}, cell};
}

std::optional<std::size_t> units_row(const Head& head) {
  for (std::size_t r = 1; r < head.size(); ++r)
    if (head[r].cells.size() >= 2 && seconds_per_unit(head[r].cell(0))) return r;
  return std::nullopt;
}

// The first per-channel key row whose values carry channel labels, for files without "Source".
const HeadRow* stamped_row(const Head& head, std::size_t end_row) {
  for (const std::string_view key : {"Vertical Units", "Vertical Scale", "Vertical Offset"})
    if (const HeadRow* row = find_key(head, key, end_row))
      if (!split_channel_stamp(row->cell(1)).channel.empty()) return row;
  return nullptr;
}

} // namespace

Layout parse_siglent(const Input& in) {
  Layout layout;
  layout.kind = LayoutKind::siglent;
  const auto found_units = units_row(in.head);
  if (!found_units)
    in.fail(1, 1, "a 'Second,Volt' row over the data",
            "none in the first " + std::to_string(in.head.size()) + " lines");
  const std::size_t r = *found_units;
  const HeadRow& units = in.head[r];
  layout.time_field = 0;
  layout.seconds_per_time_unit = seconds_per_unit_cell(in, units, 0);
  start_data_after(layout, in, r);

  const HeadRow* source = find_key(in.head, "Source", r);
  const HeadRow* stamps = stamped_row(in.head, r);
  const HeadRow* vertical_units = find_key(in.head, "Vertical Units", r);
  layout.channels_line = source ? source->line.number : units.line.number;
  for (std::size_t k = 1; k < units.cells.size(); ++k) {
    if (units.cell(k).empty()) continue;
    std::string name = "CH" + std::to_string(k); // Siglent's own label when the file gives none
    if (source && !source->cell(k).empty())
      name = std::string(source->cell(k));
    else if (stamps && !split_channel_stamp(stamps->cell(k)).channel.empty())
      name = std::string(split_channel_stamp(stamps->cell(k)).channel);
    std::string unit;
    if (auto own = known_unit(units.cell(k)))
      unit = *own;
    else if (vertical_units)
      unit = normalise_unit(split_channel_stamp(vertical_units->cell(k)).value);
    layout.channels.push_back({k, std::move(name), std::move(unit)});
  }
  if (const HeadRow* model = find_key(in.head, "Model Number", r))
    layout.model = std::string(model->cell(1));
  else if (const HeadRow* short_model = find_key(in.head, "Model", r))
    layout.model = std::string(short_model->cell(1));
  return layout;
}

} // namespace benderlab::signal::io::detail
