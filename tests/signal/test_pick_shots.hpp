#pragma once
// Shots shared by the picker tests: the thesis' drive (one-cycle 5 kHz sine) sampled at 1 MHz,
// 10 000 samples from -1 ms, through a path with a known travel time, and the analytic facts
// the tests compare against.
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "benderlab/signal/pick.hpp"
#include "benderlab/signal/synthetic_shot.hpp"

namespace benderlab::signal::test {

inline constexpr double pulse_hz = 5e3;
inline constexpr double period_s = 1.0 / pulse_hz;
inline constexpr double dt_s = 1e-6;
inline constexpr double travel_s = 1.0123e-3; // a fractional number of samples on purpose
inline constexpr double gain = 1e-3;
inline constexpr double no_noise = std::numeric_limits<double>::infinity();
inline constexpr double no_attenuation = std::numeric_limits<double>::infinity();

inline SyntheticShotOptions thesis_shot(double quality_factor = no_attenuation,
                                        double snr_db = no_noise, std::uint64_t seed = 1) {
  SyntheticShotOptions options;
  options.pulse.frequency_hz = pulse_hz;
  options.path.travel_time_s = travel_s;
  options.path.quality_factor = quality_factor;
  options.path.gain = gain;
  options.dt_s = dt_s;
  options.t0_s = -1e-3;
  options.samples = 10000;
  options.snr_db = snr_db;
  options.seed = seed;
  return options;
}

// Kjartansson's exponent gamma = arctan(1/Q) / pi (0 without attenuation).
inline double dispersion_exponent(double quality_factor) {
  return std::isinf(quality_factor) ? 0.0 : std::atan(1.0 / quality_factor) / std::numbers::pi;
}

// A trace whose channels the test owns, for shots built by hand.
struct OwnedShot {
  std::vector<double> input, output;
  double t0_s = -1e-3;
  ShotView view() const { return {input, output, t0_s, dt_s, 0.0}; }
};

// The one-cycle sine pulse starting at `start_s`, times `amplitude`, sampled like thesis_shot.
inline std::vector<double> sampled_pulse(double start_s, double amplitude, std::size_t n = 10000,
                                         double t0_s = -1e-3) {
  std::vector<double> x(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = t0_s + static_cast<double>(i) * dt_s - start_s;
    if (u >= 0.0 && u <= period_s)
      x[i] = amplitude * std::sin(2.0 * std::numbers::pi * pulse_hz * u);
  }
  return x;
}

} // namespace benderlab::signal::test
