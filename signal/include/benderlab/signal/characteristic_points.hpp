#pragma once
// Characteristic points of the receiver signal (first deflection, first bump, first zero
// crossing), each timed from the input pulse start (the input's own first deflection) or, as an
// option, from the same point of the input.
//
// Rules (docs/signal-pickers.md), applied to the input over the whole record and to the output
// inside the travel-time window:
// - detection threshold of a channel = max(noise_k * sigma, floor_fraction * max |channel|),
//   sigma = robust noise level of the pre-trigger samples (t < ShotView::trigger_s); the
//   floor keeps noise-free (virtual) traces from triggering on rounding noise;
// - first deflection (first arrival): first threshold crossing, linearly interpolated; the
//   input's is the pulse start, and the output is searched from input start + window.min_s to
//   input start + window.max_s;
// - first bump: the first extremum after the first deflection, of the deflection's sign, that
//   the signal then falls back from by at least one threshold (a noise wiggle does not count);
//   refined with a parabola;
// - first zero crossing: the first baseline crossing after the first bump, linearly interpolated.
#include "benderlab/signal/pick.hpp"

namespace benderlab::signal {

enum class CharacteristicReference {
  input_start,      // every point timed from the input's first deflection (start-to-point)
  same_input_point, // each point timed from the same point of the input (bump-to-bump, ...)
};

struct CharacteristicPointOptions {
  double noise_k = 5.0;         // threshold in pre-trigger sigmas, > 0
  double floor_fraction = 0.01; // threshold floor as a fraction of max |channel|, in (0, 1)
  CharacteristicReference reference = CharacteristicReference::input_start;
};

// Methods "first_deflection", "first_bump", "first_zero_crossing". Each is found only when the
// ones before it are (in the output, and with same_input_point in the input too).
// polarity = sign of the output deflection relative to the input's; quality =
// 1 - threshold / |first bump| (how clearly the first bump stands out of the noise).
struct CharacteristicPoints {
  Pick first_deflection;
  Pick first_bump;
  Pick first_zero_crossing;
};

// Throws std::invalid_argument for an invalid shot, window or option.
CharacteristicPoints characteristic_points(const ShotView& shot,
                                           const TravelTimeWindow& window = {},
                                           const CharacteristicPointOptions& options = {});

} // namespace benderlab::signal
