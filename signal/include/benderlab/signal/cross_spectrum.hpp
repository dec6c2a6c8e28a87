#pragma once
// Travel time from the phase of the cross-power spectrum (Greening & Nash 2004):
// G_xy(f) = conj(X) Y, averaged over shots when several are given. Over a band where both
// channels carry energy and, with several shots, are coherent, the phase is unwrapped outward
// from the middle of the band and fitted by phase = c - 2 pi f t (least squares weighted by
// |G_xy|); t = -slope / (2 pi) is the group delay of the path across that band.
#include <cstddef>
#include <limits>
#include <span>

#include "benderlab/signal/pick.hpp"
#include "benderlab/signal/shot_spectra.hpp"

namespace benderlab::signal {

struct CrossSpectrumOptions {
  // Band: the contiguous run of bins around the input's spectral peak where the averaged input
  // amplitude |X| and output amplitude |Y| both stay >= this fraction of their peaks, in (0, 1).
  // (The output rule drops the high frequencies that attenuation has left to the noise.)
  double band_fraction = 0.2;
  // With several shots the band also needs magnitude-squared coherence >= this, in [0, 1].
  // (With one shot coherence is 1 at every frequency and carries no information.)
  double min_coherence = 0.9;
};

struct CrossSpectrumPick {
  Pick pick; // method "cross_spectrum_phase"; input_time_s and output_time_s stay NaN
  double band_low_hz = std::numeric_limits<double>::quiet_NaN();
  double band_high_hz = std::numeric_limits<double>::quiet_NaN();
  std::size_t band_bins = 0;
  double mean_coherence = std::numeric_limits<double>::quiet_NaN(); // over the band
};

// polarity = sign of cos(fitted phase intercept); quality = |sum w exp(i r)| / sum w over the
// band, r = phase residual of the fit (1 = exactly linear phase). Not found when the band has
// fewer than 3 bins or the fitted delay lies outside the travel-time window. Several shots must
// have the same length and sampling interval (and, as spectra, the same FFT length). Throws
// std::invalid_argument for invalid shots, window or options, or an empty list of shots.
CrossSpectrumPick cross_spectrum_pick(std::span<const ShotView> shots,
                                      const TravelTimeWindow& window = {},
                                      const CrossSpectrumOptions& options = {});
CrossSpectrumPick cross_spectrum_pick(const ShotView& shot, const TravelTimeWindow& window = {},
                                      const CrossSpectrumOptions& options = {});
// The same from spectra already computed (ShotSpectra for the same window or a wider one).
CrossSpectrumPick cross_spectrum_pick(std::span<const ShotSpectra> shots,
                                      const TravelTimeWindow& window = {},
                                      const CrossSpectrumOptions& options = {});
CrossSpectrumPick cross_spectrum_pick(const ShotSpectra& shot, const TravelTimeWindow& window = {},
                                      const CrossSpectrumOptions& options = {});

} // namespace benderlab::signal
