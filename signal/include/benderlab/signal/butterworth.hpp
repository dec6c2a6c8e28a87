#pragma once
// Digital Butterworth design, equivalent to scipy.signal.butter(order, edges, btype, fs=fs,
// output='sos'): analog prototype poles, frequency pre-warping, lp2lp/lp2hp/lp2bp, bilinear
// transform, then scipy's zpk2sos (pairing 'nearest'), so the sections match scipy's one by one.
// The thesis filters bender-element signals with an order 1 low-pass.
#include "benderlab/signal/sos_filter.hpp"

namespace benderlab::signal {

enum class FilterBand { lowpass, highpass, bandpass };

// The pass band is [low_hz, high_hz]: a low-pass uses only high_hz (its cutoff), a high-pass only
// low_hz, a band-pass both. Cutoffs are the -3 dB frequencies, in Hz. The factories say it plainly.
struct ButterworthSpec {
  FilterBand band;
  int order; // 1..8; a band-pass of order N has 2N poles, as in scipy
  double low_hz;
  double high_hz;

  static ButterworthSpec lowpass(int order, double cutoff_hz) {
    return {FilterBand::lowpass, order, 0.0, cutoff_hz};
  }
  static ButterworthSpec highpass(int order, double cutoff_hz) {
    return {FilterBand::highpass, order, cutoff_hz, 0.0};
  }
  static ButterworthSpec bandpass(int order, double low_hz, double high_hz) {
    return {FilterBand::bandpass, order, low_hz, high_hz};
  }
};

// Throws std::invalid_argument naming the offending value when the order is outside 1..8, the
// rate is not finite and > 0, a used cutoff is not inside (0, fs/2), or low_hz >= high_hz.
SosFilter design_butterworth(const ButterworthSpec& spec, double sampling_rate_hz);

} // namespace benderlab::signal
