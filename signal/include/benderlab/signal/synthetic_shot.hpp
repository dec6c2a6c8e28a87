#pragma once
// Synthetic bender-element shots with a known travel time, for testing and calibrating the
// pickers. The input channel is a sine pulse sampled exactly; the output channel is that pulse
// sent through a linear path in the frequency domain:
//   H(f) = gain * exp(-pi f tau(f) / Q) * exp(-2 pi i f tau(f)),  tau(f) = T (f0 / f)^gamma,
// i.e. Kjartansson's (1979) constant-Q model, phase velocity v(f) = v0 (f / f0)^gamma with
// gamma = arctan(1 / Q) / pi (about 1 / (pi Q)), referenced at the pulse frequency f0, so T is
// the phase travel time at f0 and the group delay there is (1 - gamma) T. Q = infinity gives an
// exact (band-limited) delay by T. An optional near-field-like precursor adds the same pulse,
// inverted and scaled, through the same kind of path with a shorter travel time. White Gaussian
// noise (GSL's MT19937 and gsl_ran_gaussian, so a seed gives the same trace on every platform)
// is added to the output only, at
//   SNR_dB = 20 log10( RMS of the noise-free output over the pulse window / noise RMS ),
// where the pulse window is [start + T, start + T + cycles / f0].
#include <cstdint>
#include <limits>
#include <optional>

#include "benderlab/signal/trace.hpp"

namespace benderlab::signal {

enum class PulseWindow {
  rectangular, // plain sine burst (the thesis' drive)
  hann,        // sine times a Hann window over the burst: smooth, narrower spectrum
};

struct SinePulse {
  double frequency_hz = 5e3; // f0, below the Nyquist frequency
  double cycles = 1.0;       // burst length in periods, > 0
  double amplitude_v = 1.0;  // peak of the un-windowed sine
  double start_s = 0.0;      // burst start on the trace's time axis
  PulseWindow window = PulseWindow::rectangular;
};

struct NearFieldPrecursor {
  double relative_amplitude = 0.1; // precursor / main wave amplitude, >= 0; added inverted
  double arrival_fraction = 0.5;   // precursor travel time / main travel time, in (0, 1]
};

struct PropagationPath {
  double travel_time_s = 1e-3; // T: phase travel time at f0, >= 0, <= 10 record lengths
  double quality_factor = std::numeric_limits<double>::infinity(); // Q > 0
  double gain = 1e-3; // receiver / transmitter amplitude ratio before attenuation
  std::optional<NearFieldPrecursor> precursor;
};

struct SyntheticShotOptions {
  SinePulse pulse;
  PropagationPath path;
  double t0_s = -1e-3;                                     // time of the first sample
  double dt_s = 1e-6;                                      // sampling interval
  std::size_t samples = 10000;                             // per channel, >= 2
  double snr_db = std::numeric_limits<double>::infinity(); // infinity: no noise
  std::uint64_t seed = 1; // GSL MT19937 seed (0 means GSL's default seed, 4357)
};

// Channels "input" and "output" (unit "V"); SourceInfo vendor "synthetic", trigger_time_s =
// pulse start. Throws std::invalid_argument naming the offending option.
Trace synthetic_shot(const SyntheticShotOptions& options);

} // namespace benderlab::signal
