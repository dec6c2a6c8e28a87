#pragma once
// Cross-correlation of receiver and transmitter signals, computed with FFTs of zero-padded
// records (linear, not circular, correlation), and the travel times read from its peaks.
#include <span>
#include <vector>

#include "benderlab/signal/pick.hpp"
#include "benderlab/signal/shot_spectra.hpp"

namespace benderlab::signal {

// Full linear cross-correlation in the convention of scipy.signal.correlate(output, input,
// mode="full"): result[k] = sum_n output[n + k - (input.size() - 1)] * input[n], for
// k in [0, output.size() + input.size() - 1). Entry k belongs to lag k - (input.size() - 1)
// samples; a positive lag means the output comes later. Throws std::invalid_argument for an
// empty sequence.
std::vector<double> cross_correlate(std::span<const double> output, std::span<const double> input);

struct CrossCorrelationOptions {
  // A peak of |cc| counts as major when it reaches this fraction of the global one, in (0, 1].
  // 0.6 rather than 0.5: a rectangular two-cycle sine burst has same-sign autocorrelation lobes of
  // exactly half the main one a period away, which 0.5 would take or miss by rounding.
  double major_fraction = 0.6;
};

// Two picks from one correlation of the baseline-corrected channels, lags restricted to the
// travel-time window, each peak refined with a parabola:
// - global ("cross_correlation_global"): the largest |cc| in the window (not found when it sits
//   on the window edge with |cc| still rising outside: the peak is then outside the window);
// - first_major ("cross_correlation_first_major"): the first local maximum of |cc| in the
//   window that has the global peak's sign and reaches major_fraction of it. Opposite-sign lobes
//   never count: for a sine pulse they sit half a period off the arrival and reach 50-80 % of the
//   main lobe once the path attenuates, so admitting them would pick a polarity flip.
// polarity = sign of cc at the peak; quality = |cc| / sqrt(sum input^2 * sum output^2), the
// normalised correlation coefficient. input_time_s and output_time_s stay NaN.
struct CrossCorrelationPicks {
  Pick first_major;
  Pick global;
};

// Throws std::invalid_argument for an invalid shot, window or option.
CrossCorrelationPicks cross_correlation_picks(const ShotView& shot,
                                              const TravelTimeWindow& window = {},
                                              const CrossCorrelationOptions& options = {});
// The same from spectra already computed for the shot; throws std::invalid_argument also when
// the window reaches beyond the lags the spectra were padded for.
CrossCorrelationPicks cross_correlation_picks(const ShotSpectra& spectra,
                                              const TravelTimeWindow& window = {},
                                              const CrossCorrelationOptions& options = {});

} // namespace benderlab::signal
