#include "benderlab/signal/first_main_peak.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "peak_search.hpp"
#include "pick_support.hpp"

namespace benderlab::signal {

namespace {

constexpr const char* method = "first_main_peak";

int sign_of(double v) { return v < 0.0 ? -1 : 1; }

int output_sign(PolarityRule rule, int input_sign, std::span<const double> output,
                detail::IndexRange range, double level) {
  switch (rule) {
  case PolarityRule::same_as_input: return input_sign;
  case PolarityRule::opposite_to_input: return -input_sign;
  case PolarityRule::either: break;
  }
  for (std::size_t i = range.begin; i < range.end; ++i)
    if (std::abs(output[i]) >= level) return sign_of(output[i]);
  return input_sign;
}

const char* describe(PolarityRule rule) {
  switch (rule) {
  case PolarityRule::same_as_input: return "in phase with the input";
  case PolarityRule::opposite_to_input: return "inverted from the input";
  case PolarityRule::either: return "of either sign";
  }
  return "";
}

} // namespace

Pick first_main_peak(const ShotView& shot, const TravelTimeWindow& window,
                     const FirstMainPeakOptions& options) {
  detail::validate_shot(method, shot);
  detail::validate_window(method, shot, window);
  if (!(options.main_fraction > 0.0 && options.main_fraction <= 1.0))
    throw std::invalid_argument(std::string(method) + ": main_fraction must lie in (0, 1], got " +
                                detail::brief_number(options.main_fraction));

  Pick pick = detail::unfound_pick(method);
  thread_local std::vector<double> input, output;
  detail::subtract_baseline(shot.input, detail::pretrigger_baseline(shot.input, shot), input);
  detail::subtract_baseline(shot.output, detail::pretrigger_baseline(shot.output, shot), output);

  const detail::IndexRange whole_input{0, input.size()};
  const double input_level = options.main_fraction * detail::max_abs(input, whole_input);
  if (input_level == 0.0) {
    pick.note = "input is flat: no peak to start from";
    return pick;
  }
  std::size_t first = 0;
  while (std::abs(input[first]) < input_level) ++first;
  const int input_sign = sign_of(input[first]);
  const auto input_peak = detail::refine_peak(
      input, *detail::first_lobe_peak(input, whole_input, input_level, input_sign));
  pick.input_time_s = detail::time_at(shot, input_peak.index);

  const detail::IndexRange search = detail::samples_between(shot, pick.input_time_s + window.min_s,
                                                            pick.input_time_s + window.max_s);
  const double output_max = detail::max_abs(output, search);
  if (output_max == 0.0) {
    pick.note = search.empty() ? "travel-time window lies after the end of the record"
                               : "output is flat inside the travel-time window";
    return pick;
  }
  const double output_level = options.main_fraction * output_max;
  const int sign = output_sign(options.polarity, input_sign, output, search, output_level);
  const auto peak_index = detail::first_lobe_peak(output, search, output_level, sign);
  if (!peak_index) {
    pick.note = std::string("no output lobe ") + describe(options.polarity) + " reaches " +
                detail::brief_number(options.main_fraction) + " of max |output| in the window";
    return pick;
  }
  const auto output_peak = detail::refine_peak(output, *peak_index);
  pick.found = true;
  pick.output_time_s = detail::time_at(shot, output_peak.index);
  pick.travel_time_s = pick.output_time_s - pick.input_time_s;
  pick.polarity = sign * input_sign;
  pick.quality = std::min(1.0, std::abs(output_peak.value) / output_max);
  pick.note = "input peak " + detail::brief_number(input_peak.value) + ", output peak " +
              detail::brief_number(output_peak.value) + " (" +
              detail::brief_number(100.0 * pick.quality) + " % of max |output| in the window)";
  return pick;
}

} // namespace benderlab::signal
