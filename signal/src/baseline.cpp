#include "benderlab/signal/baseline.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace benderlab::signal {
namespace {

enum class BaselineShape { constant, straight_line };

std::size_t samples_before_trigger(const Trace& trace, double trigger_time_s) {
  std::size_t count = 0;
  if (std::isfinite(trigger_time_s)) count = trace.samples_before(trigger_time_s);
  if (count < 2) {
    std::ostringstream msg;
    msg << "baseline: " << count << " sample(s) before the trigger at t = " << trigger_time_s
        << " s (trace starts at t0 = " << trace.t0() << " s, dt = " << trace.dt()
        << " s); at least 2 are needed";
    throw std::invalid_argument(msg.str());
  }
  return count;
}

// value(i) = intercept + slope * i, i the sample index.
struct Line {
  double intercept;
  double slope;
};

// Least squares over the first `count` samples, about the mean index so that the normal
// equations stay well conditioned for long records.
Line fit(const std::vector<double>& values, std::size_t count, BaselineShape shape) {
  const double n = static_cast<double>(count);
  const double mean_index = (n - 1.0) / 2.0;
  double mean_value = 0.0;
  for (std::size_t i = 0; i < count; ++i) mean_value += values[i];
  mean_value /= n;
  if (shape == BaselineShape::constant) return {mean_value, 0.0};
  double sxy = 0.0;
  double sxx = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double di = static_cast<double>(i) - mean_index;
    sxy += di * (values[i] - mean_value);
    sxx += di * di;
  }
  const double slope = sxy / sxx;
  return {mean_value - slope * mean_index, slope};
}

// Fits the base line of each channel on its first `fit_samples` samples and subtracts it
// from the whole channel.
Trace subtract_baseline(const Trace& trace, std::size_t fit_samples, BaselineShape shape) {
  std::vector<Channel> corrected;
  corrected.reserve(trace.channels().size());
  for (const Channel& c : trace.channels()) {
    const Line line = fit(c.values, fit_samples, shape);
    std::vector<double> values(c.values.size());
    if (line.slope == 0.0) // a constant: the same values as the line gives, without the index
      std::transform(c.values.begin(), c.values.end(), values.begin(),
                     [offset = line.intercept](double v) { return v - offset; });
    else
      for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = c.values[i] - (line.intercept + line.slope * static_cast<double>(i));
    corrected.push_back({c.name, c.unit, std::move(values)});
  }
  return trace.with_channels(std::move(corrected));
}

} // namespace

Trace subtract_pretrigger_mean(const Trace& trace, double trigger_time_s) {
  return subtract_baseline(trace, samples_before_trigger(trace, trigger_time_s),
                           BaselineShape::constant);
}

Trace remove_linear_trend(const Trace& trace, double trigger_time_s) {
  return subtract_baseline(trace, samples_before_trigger(trace, trigger_time_s),
                           BaselineShape::straight_line);
}

Trace remove_linear_trend(const Trace& trace) {
  if (trace.size() < 2)
    throw std::invalid_argument(
        "baseline: a linear trend needs at least 2 samples, the trace has " +
        std::to_string(trace.size()));
  return subtract_baseline(trace, trace.size(), BaselineShape::straight_line);
}

} // namespace benderlab::signal
