#include "pick_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace benderlab::signal::detail {

namespace {

// Times are converted to indices with this slack (in samples) so that a time lying exactly on a
// sample, give or take rounding, keeps that sample.
constexpr double index_slack = 1e-9;

double index_ceil(double fractional_index) { return std::ceil(fractional_index - index_slack); }
double index_floor(double fractional_index) { return std::floor(fractional_index + index_slack); }

[[noreturn]] void fail(std::string_view method, const std::string& what) {
  throw std::invalid_argument(std::string(method) + ": " + what);
}

// Whether every sample is finite: v * 0 is 0 for a finite v and NaN otherwise, so a sum of those
// is NaN exactly when some sample is not finite. Partial sums, unlike a search that stops at the
// first bad sample, run at the speed of memory; every picker checks both channels. Eight of them
// (four vector registers) hide the adds' latency: four took twice as long.
bool all_finite(std::span<const double> channel) {
  constexpr std::size_t lanes = 8;
  double sum[lanes] = {};
  std::size_t i = 0;
  for (; i + lanes <= channel.size(); i += lanes)
    for (std::size_t lane = 0; lane < lanes; ++lane) sum[lane] += channel[i + lane] * 0.0;
  for (; i < channel.size(); ++i) sum[0] += channel[i] * 0.0;
  double total = 0.0;
  for (const double s : sum) total += s;
  return !std::isnan(total);
}

// The pre-trigger samples copied into `scratch`; empty when there are too few for a noise floor.
std::vector<double>& pretrigger_samples(std::span<const double> channel, const ShotView& shot) {
  thread_local std::vector<double> scratch;
  const double before = index_ceil((shot.trigger_s - shot.t0_s) / shot.dt_s);
  const std::size_t count =
      before <= 0.0
          ? 0
          : static_cast<std::size_t>(std::min(before, static_cast<double>(channel.size())));
  const std::size_t usable = count < min_pretrigger_samples ? 0 : count;
  scratch.assign(channel.begin(), channel.begin() + static_cast<std::ptrdiff_t>(usable));
  return scratch;
}

} // namespace

void require_finite_samples(std::string_view method, std::string_view name,
                            std::span<const double> channel) {
  if (all_finite(channel)) return;
  const auto bad =
      std::find_if(channel.begin(), channel.end(), [](double v) { return !std::isfinite(v); });
  if (bad != channel.end())
    fail(method, std::string(name) + " sample " + std::to_string(bad - channel.begin()) +
                     " is not finite (" + brief_number(*bad) + ")");
}

std::string brief_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

void validate_shot(std::string_view method, const ShotView& shot) {
  if (shot.input.size() != shot.output.size())
    fail(method, "input has " + std::to_string(shot.input.size()) + " samples but output has " +
                     std::to_string(shot.output.size()) + " (they must share one time base)");
  if (shot.input.size() < 3)
    fail(method,
         "a shot needs at least 3 samples per channel, got " + std::to_string(shot.input.size()));
  if (!std::isfinite(shot.dt_s) || shot.dt_s <= 0.0)
    fail(method, "sampling interval dt must be finite and > 0, got " + brief_number(shot.dt_s));
  if (!std::isfinite(shot.t0_s)) fail(method, "start time t0 must be finite");
  if (std::isnan(shot.trigger_s)) fail(method, "trigger time is NaN");
  require_finite_samples(method, "input", shot.input);
  require_finite_samples(method, "output", shot.output);
}

void validate_window(std::string_view method, std::size_t samples, double dt_s,
                     const TravelTimeWindow& window) {
  if (!std::isfinite(window.min_s) || window.min_s < 0.0)
    fail(method, "travel-time window must start at a finite time >= 0 s, got " +
                     brief_number(window.min_s) + " s");
  if (std::isnan(window.max_s) || window.max_s <= window.min_s)
    fail(method, "travel-time window [" + brief_number(window.min_s) + ", " +
                     brief_number(window.max_s) + "] s is empty");
  const double span_s = static_cast<double>(samples - 1) * dt_s;
  if (window.min_s > span_s)
    fail(method, "travel-time window starts at " + brief_number(window.min_s) +
                     " s, after the record ends (record spans " + brief_number(span_s) + " s)");
}

void require_spectra(std::string_view method, const ShotSpectra& spectra) {
  if (spectra.samples() == 0)
    fail(method, "the shot spectra are empty (compute them from a shot first)");
}

NoiseFloor pretrigger_noise(std::span<const double> channel, const ShotView& shot) {
  std::vector<double>& samples = pretrigger_samples(channel, shot);
  if (samples.empty()) return {};
  const double baseline = median_in_place(samples);
  for (double& v : samples) v = std::abs(v - baseline);
  return {baseline, 1.4826 * median_in_place(samples), samples.size()};
}

double pretrigger_baseline(std::span<const double> channel, const ShotView& shot) {
  std::vector<double>& samples = pretrigger_samples(channel, shot);
  return samples.empty() ? 0.0 : median_in_place(samples);
}

void subtract_baseline(std::span<const double> channel, double baseline, std::vector<double>& out) {
  out.resize(channel.size());
  std::transform(channel.begin(), channel.end(), out.begin(),
                 [baseline](double v) { return v - baseline; });
}

IndexRange samples_between(const ShotView& shot, double from_s, double to_s) {
  const double last = static_cast<double>(shot.input.size() - 1);
  const double first_index = std::max(0.0, index_ceil((from_s - shot.t0_s) / shot.dt_s));
  const double last_index = std::min(last, index_floor((to_s - shot.t0_s) / shot.dt_s));
  if (!(first_index <= last_index)) return {};
  return {static_cast<std::size_t>(first_index), static_cast<std::size_t>(last_index) + 1};
}

IndexRange lag_range(std::size_t samples, double dt_s, const TravelTimeWindow& window) {
  const double last = static_cast<double>(samples - 1);
  const double first_lag = index_ceil(window.min_s / dt_s);
  const double last_lag = std::min(last, index_floor(window.max_s / dt_s));
  if (!(first_lag <= last_lag)) return {};
  return {static_cast<std::size_t>(first_lag), static_cast<std::size_t>(last_lag) + 1};
}

double median_in_place(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  double median = *middle;
  if (values.size() % 2 == 0) median = 0.5 * (median + *std::max_element(values.begin(), middle));
  return median;
}

} // namespace benderlab::signal::detail
