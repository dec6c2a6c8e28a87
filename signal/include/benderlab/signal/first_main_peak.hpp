#pragma once
// Travel time between the first main peaks of input and output: the thesis' method.
//
// "Main" is made objective with a PK30-style rule: a peak is main when its lobe reaches
// main_fraction (default 0.3) of the largest |value| of that channel (the input over the whole
// record, the output inside the travel-time window). The first main peak of the input fixes the
// input time and polarity; the output's first main peak is the first such lobe after
// input time + window.min_s whose polarity obeys `polarity`. Both peaks are refined to a
// fraction of a sample with a parabola. Baselines (pre-trigger medians) are removed first.
#include "benderlab/signal/pick.hpp"

namespace benderlab::signal {

enum class PolarityRule {
  same_as_input,     // the receiver is wired in phase with the transmitter (default)
  opposite_to_input, // the receiver is wired inverted
  either,            // take the first main lobe of any sign
};

struct FirstMainPeakOptions {
  double main_fraction = 0.3; // in (0, 1]
  PolarityRule polarity = PolarityRule::same_as_input;
};

// method "first_main_peak"; quality = |output peak| / max |output| in the window.
// Throws std::invalid_argument for an invalid shot, window or option.
Pick first_main_peak(const ShotView& shot, const TravelTimeWindow& window = {},
                     const FirstMainPeakOptions& options = {});

} // namespace benderlab::signal
