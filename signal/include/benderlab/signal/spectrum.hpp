#pragma once
// Dominant frequency of a channel: the peak of its amplitude spectrum, DC excluded, refined
// between bins with a parabola through the peak bin and its two neighbours.
#include <limits>
#include <span>
#include <string>

#include "benderlab/signal/shot_spectra.hpp"

namespace benderlab::signal {

struct DominantFrequency {
  bool found = false;
  double frequency_hz = std::numeric_limits<double>::quiet_NaN();
  // Amplitude of the continuous Fourier transform at the peak, dt * |X|, in (sample unit) * s.
  double spectral_amplitude = 0.0;
  std::string note;
};

// From the samples: record mean removed, FFT of the record zero-padded to the next FFT-friendly
// length (bin spacing <= 1 / (n dt)). Not found (with a note) for a constant channel. Throws
// std::invalid_argument for fewer than 3 samples, a non-finite sample, or dt not finite and > 0.
DominantFrequency dominant_frequency(std::span<const double> samples, double dt_s);

// From a shot's spectra (baseline = pre-trigger median, padded as for the window: finer bins).
DominantFrequency dominant_frequency(const ShotSpectra& spectra, ShotChannel channel);

} // namespace benderlab::signal
