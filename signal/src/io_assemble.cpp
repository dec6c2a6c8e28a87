#include "io_assemble.hpp"

#include "io_channel_options.hpp"
#include "io_number.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace benderlab::signal::io::detail {

namespace {

constexpr double step_tolerance = 0.3;  // of dt, per step
constexpr double drift_tolerance = 0.5; // of dt, from the straight line t0 + i*dt

struct TimeAxis {
  double t0 = 0.0; // in the file's time unit
  double dt = 0.0;
};

// The time column must increase uniformly. Checked against the straight line through the first
// and last times; only when that fails is the typical (median) step worked out, so the message can
// point at the first odd step rather than at wherever the line drifted away.
class TimeAxisCheck {
public:
  TimeAxisCheck(const Input& in, const Layout& layout) : in_(in), layout_(layout) {}

  TimeAxis fit(const std::vector<double>& t) const {
    const std::size_t n = t.size();
    if (n < 2)
      in_.fail(layout_.data_line + 1, 1, "at least 2 data rows to derive the sample interval",
               "1 row");
    for (std::size_t i = 1; i < n; ++i)
      if (!(t[i] > t[i - 1])) fail(i, "a time after the previous row's " + seconds(t[i - 1]), "");
    const double dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
    for (std::size_t i = 1; i < n; ++i) {
      const double expected = t[0] + static_cast<double>(i) * dt;
      if (std::abs(t[i] - t[i - 1] - dt) > step_tolerance * dt ||
          std::abs(t[i] - expected) > drift_tolerance * dt)
        explain_non_uniform(t, expected, i);
    }
    return {t[0], dt};
  }

private:
  [[noreturn]] void explain_non_uniform(const std::vector<double>& t, double expected,
                                        std::size_t row) const {
    std::vector<double> steps(t.size() - 1);
    for (std::size_t i = 1; i < t.size(); ++i) steps[i - 1] = t[i] - t[i - 1];
    const auto middle = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
    std::nth_element(steps.begin(), middle, steps.end());
    const double typical = *middle;
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double step = t[i] - t[i - 1];
      if (std::abs(step - typical) > step_tolerance * typical)
        fail(i, "a time step of " + seconds(typical) + " (within 30 %)",
             ", " + seconds(step) + " after the previous row (a missing or extra row?)");
    }
    fail(row, "a time within half a sample of " + seconds(expected) + " (uniform sampling)", "");
  }

  std::string seconds(double file_units) const {
    return format_number(file_units * layout_.seconds_per_time_unit) + " s";
  }

  [[noreturn]] void fail(std::size_t row, std::string expected, const std::string& detail) const {
    const Cell cell = find_data_cell(in_, layout_, row, *layout_.time_field);
    in_.fail(layout_.data_line + row, cell.column, std::move(expected), quoted(cell.text) + detail);
  }

  const Input& in_;
  const Layout& layout_;
};

// Rigol numbers its samples; a gap means lost rows.
void check_sequence(const Input& in, const Layout& layout, const std::vector<double>& sequence) {
  for (std::size_t i = 1; i < sequence.size(); ++i)
    if (sequence[i] != sequence[0] + static_cast<double>(i)) {
      const Cell cell = find_data_cell(in, layout, i, *layout.sequence_field);
      in.fail(layout.data_line + i, cell.column,
              "sample number " + format_number(sequence[0] + static_cast<double>(i)) +
                  " (numbers count up by one)",
              quoted(cell.text));
    }
}

} // namespace

Trace assemble_trace(const Input& in, const Layout& layout, Columns columns) {
  std::vector<Channel> channels;
  for (const ColumnLayout& c : layout.channels) channels.push_back({c.name, c.unit, {}});
  if (channels.empty()) in.fail(layout.channels_line, 1, "at least one channel column", "none");
  if (const auto problem = channel_problem(channels, in.options))
    in.fail(layout.channels_line, 1, problem->expected, problem->found);
  apply_channel_options(channels, in.options);
  if (columns.rows == 0)
    in.fail(layout.data_line, 1, "data rows after the header", "the end of the file");
  if (layout.declared_rows && *layout.declared_rows != columns.rows)
    in.fail(layout.declared_rows_at.line, layout.declared_rows_at.column,
            std::to_string(*layout.declared_rows) + " data rows as the record length says",
            std::to_string(columns.rows) + " rows");

  double t0_s = 0.0;
  double dt_s = 0.0;
  if (layout.time_field) {
    const TimeAxis axis = TimeAxisCheck(in, layout).fit(columns.time);
    t0_s = axis.t0 * layout.seconds_per_time_unit;
    dt_s = axis.dt * layout.seconds_per_time_unit;
  } else {
    dt_s = layout.dt_s.value_or(0.0);
    t0_s = layout.t0_s.value_or(0.0);
    if (layout.sequence_field) {
      check_sequence(in, layout, columns.sequence);
      t0_s += columns.sequence.front() * dt_s;
    }
  }
  for (std::size_t c = 0; c < channels.size(); ++c)
    channels[c].values = std::move(columns.channels[c]);

  SourceInfo source{in.file, std::string(vendor_name(layout.kind)), layout.model, std::nullopt, layout.assumptions};
  if (layout.trigger_sample) source.trigger_time_s = t0_s + *layout.trigger_sample * dt_s;
  return Trace(t0_s, dt_s, std::move(channels), std::move(source));
}

} // namespace benderlab::signal::io::detail
