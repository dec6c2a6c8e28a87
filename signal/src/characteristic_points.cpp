#include "benderlab/signal/characteristic_points.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "peak_search.hpp"
#include "pick_support.hpp"

namespace benderlab::signal {

namespace {

struct Threshold {
  double level;
  std::string origin; // for notes: which rule set the level
};

Threshold detection_threshold(const detail::NoiseFloor& noise, double channel_max,
                              const CharacteristicPointOptions& options) {
  const double from_noise = options.noise_k * noise.sigma;
  const double floor = options.floor_fraction * channel_max;
  if (from_noise >= floor)
    return {from_noise, detail::brief_number(options.noise_k) + " sigma of " +
                            std::to_string(noise.samples) + " pre-trigger samples"};
  return {floor, detail::brief_number(100.0 * options.floor_fraction) +
                     " % of max |channel| (floor; noise sigma " +
                     detail::brief_number(noise.sigma) + ")"};
}

struct Crossing {
  std::size_t sample; // first sample at or beyond the threshold
  double index;       // interpolated fractional index of the crossing
  int sign;           // sign of the deflection
};

// First sample in the range where |x| rises to the threshold from below it, the crossing
// interpolated linearly from the sample before. A channel already deflected when the range opens
// has not arrived there: its crossing is the next rise, and the interpolation always has
// before < threshold <= at (no division by zero on a clipped, flat-topped record).
std::optional<Crossing> first_crossing(std::span<const double> x, detail::IndexRange range,
                                       double threshold) {
  for (std::size_t i = range.begin; i < range.end; ++i) {
    if (std::abs(x[i]) < threshold) continue;
    const int sign = x[i] < 0.0 ? -1 : 1;
    if (i == 0) return Crossing{i, 0.0, sign};
    if (std::abs(x[i - 1]) >= threshold) continue;
    const double before = sign * x[i - 1];
    const double at = sign * x[i];
    return Crossing{i, static_cast<double>(i - 1) + (threshold - before) / (at - before), sign};
  }
  return std::nullopt;
}

// The extremum the signal falls back from by `drop`, after the crossing.
std::optional<std::size_t> first_bump(std::span<const double> x, detail::IndexRange range,
                                      const Crossing& crossing, double drop) {
  std::size_t peak = crossing.sample;
  for (std::size_t i = crossing.sample + 1; i < range.end; ++i) {
    const double v = crossing.sign * x[i];
    if (v > crossing.sign * x[peak])
      peak = i;
    else if (v <= crossing.sign * x[peak] - drop)
      return peak;
  }
  return std::nullopt;
}

std::optional<double> first_zero_crossing(std::span<const double> x, detail::IndexRange range,
                                          std::size_t after, int sign) {
  for (std::size_t i = after + 1; i < range.end; ++i) {
    const double v = sign * x[i];
    if (v > 0.0) continue;
    const double before = sign * x[i - 1];
    return static_cast<double>(i - 1) + before / (before - v);
  }
  return std::nullopt;
}

// The three points of one channel as fractional sample indices; each needs the ones before it,
// and `missing` says which step failed.
struct ChannelPoints {
  std::optional<Crossing> deflection;
  std::optional<detail::RefinedPeak> bump;
  std::optional<double> zero_crossing;
  std::string missing;
};

ChannelPoints find_points(std::span<const double> x, detail::IndexRange range, double threshold) {
  ChannelPoints points;
  points.deflection = first_crossing(x, range, threshold);
  if (!points.deflection) {
    points.missing = "never reaches the detection threshold";
    return points;
  }
  const auto bump = first_bump(x, range, *points.deflection, threshold);
  if (!bump) {
    points.missing = "does not fall back from its first bump before the window ends";
    return points;
  }
  points.bump = detail::refine_peak(x, *bump);
  points.zero_crossing = first_zero_crossing(x, range, *bump, points.deflection->sign);
  if (!points.zero_crossing)
    points.missing = "does not return to its baseline before the window ends";
  return points;
}

void validate_options(const CharacteristicPointOptions& options) {
  if (!(options.noise_k > 0.0) || !std::isfinite(options.noise_k))
    throw std::invalid_argument("characteristic_points: noise_k must be finite and > 0, got " +
                                detail::brief_number(options.noise_k));
  if (!(options.floor_fraction > 0.0 && options.floor_fraction < 1.0))
    throw std::invalid_argument("characteristic_points: floor_fraction must lie in (0, 1), got " +
                                detail::brief_number(options.floor_fraction));
}

} // namespace

CharacteristicPoints characteristic_points(const ShotView& shot, const TravelTimeWindow& window,
                                           const CharacteristicPointOptions& options) {
  constexpr const char* method = "characteristic_points";
  detail::validate_shot(method, shot);
  detail::validate_window(method, shot, window);
  validate_options(options);

  CharacteristicPoints points{detail::unfound_pick("first_deflection"),
                              detail::unfound_pick("first_bump"),
                              detail::unfound_pick("first_zero_crossing")};
  Pick* const picks[] = {&points.first_deflection, &points.first_bump, &points.first_zero_crossing};
  const auto fail_all = [&](const std::string& why) {
    for (Pick* p : picks) p->note = why;
    return points;
  };

  thread_local std::vector<double> input, output;
  const detail::NoiseFloor input_noise = detail::pretrigger_noise(shot.input, shot);
  const detail::NoiseFloor output_noise = detail::pretrigger_noise(shot.output, shot);
  detail::subtract_baseline(shot.input, input_noise.baseline, input);
  detail::subtract_baseline(shot.output, output_noise.baseline, output);

  const detail::IndexRange whole{0, input.size()};
  const double input_max = detail::max_abs(input, whole);
  if (input_max == 0.0) return fail_all("input is flat: no pulse start to time from");
  const Threshold input_threshold = detection_threshold(input_noise, input_max, options);
  const ChannelPoints in = find_points(input, whole, input_threshold.level);
  if (!in.deflection) return fail_all("input never leaves its pre-trigger noise band");
  const double input_start_s = detail::time_at(shot, in.deflection->index);

  const detail::IndexRange search =
      detail::samples_between(shot, input_start_s + window.min_s, input_start_s + window.max_s);
  if (search.empty()) return fail_all("travel-time window lies after the end of the record");
  const Threshold threshold =
      detection_threshold(output_noise, detail::max_abs(output, search), options);
  if (threshold.level == 0.0) return fail_all("output is flat inside the travel-time window");
  const ChannelPoints out = find_points(output, search, threshold.level);
  if (!out.deflection)
    return fail_all("output never reaches the detection threshold (" + threshold.origin + ")");

  // Index of each point in both channels (nothing where a channel lacks it).
  const std::optional<double> input_index[] = {
      in.deflection->index, in.bump ? std::optional(in.bump->index) : std::nullopt,
      in.zero_crossing};
  const std::optional<double> output_index[] = {
      out.deflection->index, out.bump ? std::optional(out.bump->index) : std::nullopt,
      out.zero_crossing};
  const double quality =
      out.bump ? std::clamp(1.0 - threshold.level / std::abs(out.bump->value), 0.0, 1.0) : 0.0;
  const std::string found_note[] = {
      "threshold " + detail::brief_number(threshold.level) + " = " + threshold.origin +
          "; input start threshold " + detail::brief_number(input_threshold.level),
      out.bump ? "first bump " + detail::brief_number(out.bump->value) : "",
      "baseline crossing after the first bump"};
  const bool from_start = options.reference == CharacteristicReference::input_start;
  for (std::size_t k = 0; k < 3; ++k) {
    Pick& pick = *picks[k];
    if (!output_index[k]) {
      pick.note = "output " + out.missing;
      continue;
    }
    if (!from_start && !input_index[k]) {
      pick.note = "input " + in.missing;
      continue;
    }
    const double input_time_s = from_start ? input_start_s : detail::time_at(shot, *input_index[k]);
    const double output_time_s = detail::time_at(shot, *output_index[k]);
    // The output search starts at the input's start; timed from a later input point, a pick
    // can fall outside the admissible travel times and is then not one.
    if (output_time_s - input_time_s < window.min_s || output_time_s - input_time_s > window.max_s) {
      pick.note = "travel time " + detail::brief_number(output_time_s - input_time_s) +
                  " s lies outside the travel-time window";
      continue;
    }
    pick.found = true;
    pick.input_time_s = input_time_s;
    pick.output_time_s = output_time_s;
    pick.travel_time_s = output_time_s - input_time_s;
    pick.polarity = out.deflection->sign * in.deflection->sign;
    pick.quality = quality;
    pick.note = found_note[k];
  }
  return points;
}

} // namespace benderlab::signal
