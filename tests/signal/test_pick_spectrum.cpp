#include <catch2/catch.hpp>

#include "benderlab/signal/spectrum.hpp"
#include "test_pick_shots.hpp"

#include <cmath>
#include <numbers>

using namespace benderlab::signal;
using namespace benderlab::signal::test;

namespace {

constexpr double pi = std::numbers::pi;

// Amplitude spectrum of an n-cycle sine burst of frequency f0 (whole cycles, amplitude 1):
// |S(f)| = 2 w0 |sin(w D / 2)| / |w0^2 - w^2|, D = n / f0; its peak found on a fine grid.
double burst_spectrum(double f_hz, double cycles) {
  const double w0 = 2.0 * pi * pulse_hz, w = 2.0 * pi * f_hz;
  return 2.0 * w0 * std::abs(std::sin(w * cycles / pulse_hz / 2.0)) / std::abs(w0 * w0 - w * w);
}

double burst_peak_hz(double cycles) {
  double best_f = 0.0, best = 0.0;
  for (double f = 100.0; f < 20e3; f += 0.1) {
    if (std::abs(f - pulse_hz) < 1e-6) continue; // 0/0 at f0 itself; the grid skips it
    if (const double s = burst_spectrum(f, cycles); s > best) {
      best = s;
      best_f = f;
    }
  }
  return best_f;
}

SyntheticShotOptions burst(double cycles) {
  SyntheticShotOptions options = thesis_shot();
  options.pulse.cycles = cycles;
  return options;
}

} // namespace

TEST_CASE("Dominant frequency of sine bursts matches their analytic spectra", "[pick][spectrum]") {
  // One cycle: the spectrum of the thesis' pulse peaks well below 5 kHz (near 4 kHz);
  // ten cycles: close to 5 kHz. Bins are 100 Hz apart, the parabola refines to < 0.5 %.
  for (const double cycles : {1.0, 3.0, 10.0}) {
    const Trace trace = synthetic_shot(burst(cycles));
    const DominantFrequency input = dominant_frequency(trace.channel("input").values, trace.dt());
    INFO(cycles << " cycles: " << input.note);
    REQUIRE(input.found);
    CHECK(input.frequency_hz == Approx(burst_peak_hz(cycles)).epsilon(0.005));
    CHECK(input.spectral_amplitude ==
          Approx(burst_spectrum(burst_peak_hz(cycles), cycles)).epsilon(0.01));
  }
  CHECK(burst_peak_hz(1.0) < 0.9 * pulse_hz);
}

TEST_CASE("Dominant frequency from shot spectra agrees with the samples", "[pick][spectrum]") {
  const Trace trace = synthetic_shot(thesis_shot(20.0));
  const ShotSpectra spectra(shot_view(trace));
  for (const auto& [channel, name] :
       {std::pair{ShotChannel::input, "input"}, std::pair{ShotChannel::output, "output"}}) {
    const DominantFrequency from_samples =
        dominant_frequency(trace.channel(name).values, trace.dt());
    const DominantFrequency from_spectra = dominant_frequency(spectra, channel);
    REQUIRE(from_spectra.found);
    CHECK(from_spectra.frequency_hz == Approx(from_samples.frequency_hz).epsilon(0.005));
  }
  // Attenuation takes the high frequencies: the output's dominant frequency is lower.
  CHECK(dominant_frequency(spectra, ShotChannel::output).frequency_hz <
        dominant_frequency(spectra, ShotChannel::input).frequency_hz);
}

TEST_CASE("Dominant frequency refuses bad input and reports a constant channel",
          "[pick][spectrum]") {
  const std::vector<double> constant(100, 3.0);
  const DominantFrequency flat = dominant_frequency(constant, 1e-6);
  CHECK_FALSE(flat.found);
  CHECK_THAT(flat.note, Catch::Contains("constant"));
  CHECK_THROWS_WITH(dominant_frequency(std::vector<double>{1.0, 2.0}, 1e-6),
                    Catch::Contains("at least 3 samples"));
  CHECK_THROWS_WITH(dominant_frequency(constant, -1.0), Catch::Contains("dt must be finite"));
  std::vector<double> bad = constant;
  bad[42] = std::nan("");
  CHECK_THROWS_WITH(dominant_frequency(bad, 1e-6), Catch::Contains("sample 42 is not finite"));
  CHECK_THROWS_WITH(dominant_frequency(ShotSpectra{}, ShotChannel::input),
                    Catch::Contains("empty"));
}
