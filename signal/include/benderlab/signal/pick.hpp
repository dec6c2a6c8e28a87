#pragma once
// Shared vocabulary of the travel-time pickers: what they read (a ShotView: transmitter and
// receiver samples on one uniform time base), where they may look (a TravelTimeWindow) and what
// they return (a Pick). The same types serve real scope traces and virtual DEM traces.
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "benderlab/signal/trace.hpp"

namespace benderlab::signal {

// Physically admissible travel times in seconds. Each picker ignores arrivals outside it (the
// cross-correlation and phase pickers read it as a range of lags). Needs 0 <= min_s < max_s and
// min_s inside the record; max_s may be +infinity and is then clipped to the record: the default
// admits the whole record.
struct TravelTimeWindow {
  double min_s = 0.0;
  double max_s = std::numeric_limits<double>::infinity();
};

// Non-owning view of one shot. Both spans must have the same length and outlive the view.
struct ShotView {
  std::span<const double> input;  // transmitter (drive) samples
  std::span<const double> output; // receiver samples on the same time base
  double t0_s = 0.0;              // time of sample 0
  double dt_s = 0.0;              // sampling interval, > 0
  // Samples with t < trigger_s form the pre-trigger segment: the pickers take each channel's
  // baseline (median) and noise level (robust sigma) from it. Scopes put the trigger at t = 0.
  double trigger_s = 0.0;
};

// View of two channels of a trace, trigger from SourceInfo::trigger_time_s (0 s when unknown).
// Throws std::out_of_range when a channel is missing.
ShotView shot_view(const Trace& trace, std::string_view input_channel = "input",
                   std::string_view output_channel = "output");

// One travel-time estimate. Pickers that find nothing return found == false with the reason in
// `note`; they throw only for invalid input (std::invalid_argument).
struct Pick {
  std::string method; // e.g. "first_main_peak"
  bool found = false;
  double travel_time_s = std::numeric_limits<double>::quiet_NaN();
  double input_time_s = std::numeric_limits<double>::quiet_NaN();  // NaN for lag-based methods
  double output_time_s = std::numeric_limits<double>::quiet_NaN(); // NaN for lag-based methods
  int polarity = 0;     // +1 output in phase with input, -1 inverted, 0 when not found
  double quality = 0.0; // method-specific figure in [0, 1], 1 = best (see docs/signal-pickers.md)
  std::string note;     // what the picker saw, or why it failed
};

} // namespace benderlab::signal
