#include <catch2/catch.hpp>

#include "benderlab/signal/synthetic_shot.hpp"
#include "test_pick_shots.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

using namespace benderlab::signal;
using namespace benderlab::signal::test;
using Complex = std::complex<double>;

namespace {

constexpr double pi = std::numbers::pi;

const std::vector<double>& values(const Trace& trace, const char* name) {
  return trace.channel(name).values;
}

// Direct DTFT of a channel at frequency f: sum x[i] exp(-2 pi i f t_i). No FFT involved.
Complex dtft(const Trace& trace, const char* name, double f_hz) {
  Complex sum{};
  const auto& x = values(trace, name);
  for (std::size_t i = 0; i < x.size(); ++i)
    sum += x[i] * std::polar(1.0, -2.0 * pi * f_hz * trace.time(i));
  return sum;
}

// Centroid time of the squared envelope at the carrier frequency: demodulate by
// exp(-2 pi i f0 t), average over exactly one period (which removes the 2 f0 term), and take
// the |.|^2-weighted mean time. Independent of the generator's FFT path.
double envelope_centroid_s(const Trace& trace, const char* name, double f0_hz) {
  const auto& x = values(trace, name);
  const auto period_samples = static_cast<std::size_t>(std::lround(1.0 / (f0_hz * trace.dt())));
  std::vector<Complex> demodulated(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    demodulated[i] = x[i] * std::polar(1.0, -2.0 * pi * f0_hz * trace.time(i));
  double weight = 0.0, moment = 0.0;
  for (std::size_t i = 0; i + period_samples <= x.size(); ++i) {
    Complex mean{};
    for (std::size_t j = i; j < i + period_samples; ++j) mean += demodulated[j];
    const double power = std::norm(mean);
    weight += power;
    moment += power * trace.time(i);
  }
  return moment / weight;
}

} // namespace

TEST_CASE("Synthetic shot input is the sampled sine pulse with metadata", "[synthetic]") {
  SyntheticShotOptions options = thesis_shot();
  options.pulse.amplitude_v = 2.5;
  options.pulse.start_s = 0.13e-3;
  for (const PulseWindow window : {PulseWindow::rectangular, PulseWindow::hann}) {
    options.pulse.window = window;
    const Trace trace = synthetic_shot(options);
    REQUIRE(trace.size() == 10000);
    CHECK(trace.t0() == -1e-3);
    CHECK(trace.dt() == dt_s);
    CHECK(trace.channel(0).name == "input");
    CHECK(trace.channel(1).name == "output");
    CHECK(trace.channel("output").unit == "V");
    CHECK(trace.source().vendor == "synthetic");
    REQUIRE(trace.source().trigger_time_s.has_value());
    CHECK(*trace.source().trigger_time_s == 0.13e-3);
    double worst = 0.0;
    for (std::size_t i = 0; i < trace.size(); ++i) {
      const double u = trace.time(i) - 0.13e-3;
      double expected = 0.0;
      if (u >= 0.0 && u <= period_s) {
        expected = 2.5 * std::sin(2.0 * pi * pulse_hz * u);
        if (window == PulseWindow::hann)
          expected *= 0.5 * (1.0 - std::cos(2.0 * pi * u / period_s));
      }
      worst = std::max(worst, std::abs(values(trace, "input")[i] - expected));
    }
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("Synthetic exact-delay path by whole samples is an exact shifted scaled copy",
          "[synthetic]") {
  SyntheticShotOptions options = thesis_shot();
  options.path.travel_time_s = 1012 * dt_s;
  const Trace trace = synthetic_shot(options);
  const auto& in = values(trace, "input");
  const auto& out = values(trace, "output");
  double worst = 0.0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double expected = i >= 1012 ? gain * in[i - 1012] : 0.0;
    worst = std::max(worst, std::abs(out[i] - expected));
  }
  CHECK(worst < 1e-12 * gain);
}

TEST_CASE("Synthetic exact-delay path by a fraction of a sample shifts a smooth pulse exactly",
          "[synthetic]") {
  // A Hann-windowed pulse is smooth enough to be band-limited to ~1e-7, so the FFT delay must
  // reproduce the analytic pulse at t - T. (A plain sine burst has kinks: its band-limited
  // shift rings at the 3e-3 level, which is why this uses the windowed one.)
  SyntheticShotOptions options = thesis_shot();
  options.pulse.window = PulseWindow::hann;
  const Trace trace = synthetic_shot(options);
  double worst = 0.0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double u = trace.time(i) - travel_s;
    const double pulse = u >= 0.0 && u <= period_s ? std::sin(2.0 * pi * pulse_hz * u) * 0.5 *
                                                         (1.0 - std::cos(2.0 * pi * u / period_s))
                                                   : 0.0;
    worst = std::max(worst, std::abs(values(trace, "output")[i] - gain * pulse));
  }
  CHECK(worst < 1e-6 * gain);
}

TEST_CASE("Synthetic constant-Q path has Kjartansson's transfer function", "[synthetic]") {
  // H(f) = gain exp(-pi f tau(f) / Q) exp(-2 pi i f tau(f)), tau(f) = T (f0/f)^gamma,
  // gamma = arctan(1/Q)/pi, measured as the ratio of the channels' direct DTFTs.
  for (const double q : {no_attenuation, 30.0, 10.0}) {
    const Trace trace = synthetic_shot(thesis_shot(q));
    const double gamma = dispersion_exponent(q);
    for (const double f : {1000.0, 2500.0, 4000.0, 5000.0, 6300.0, 8000.0}) {
      const double tau = travel_s * std::pow(pulse_hz / f, gamma);
      const double amplitude = std::isinf(q) ? gain : gain * std::exp(-pi * f * tau / q);
      const Complex expected = std::polar(amplitude, -2.0 * pi * f * tau);
      const Complex measured = dtft(trace, "output", f) / dtft(trace, "input", f);
      INFO("Q " << q << ", f " << f << " Hz");
      CHECK(std::abs(measured - expected) / amplitude < 1e-4);
    }
  }
}

TEST_CASE("Synthetic constant-Q pulse envelope travels at the group delay", "[synthetic]") {
  // A narrow-band burst (20 cycles, Hann) separates the two delays of a dispersive path: the
  // carrier phase lags by T, the envelope by the group delay (1 - gamma) T, 1-3 % less.
  for (const double q : {10.0, 30.0}) {
    SyntheticShotOptions options = thesis_shot(q);
    options.pulse.cycles = 20;
    options.pulse.window = PulseWindow::hann;
    options.path.travel_time_s = 2e-3;
    options.samples = 12000;
    const Trace trace = synthetic_shot(options);
    const double group_delay = (1.0 - dispersion_exponent(q)) * 2e-3;
    const double envelope_delay = envelope_centroid_s(trace, "output", pulse_hz) -
                                  envelope_centroid_s(trace, "input", pulse_hz);
    INFO("Q " << q);
    CHECK(envelope_delay == Approx(group_delay).epsilon(5e-4));
    CHECK(std::abs(envelope_delay - 2e-3) > 0.01 * 2e-3);
  }
}

TEST_CASE("Synthetic noise has the requested SNR and depends only on the seed", "[synthetic]") {
  const Trace clean = synthetic_shot(thesis_shot());
  const Trace noisy = synthetic_shot(thesis_shot(no_attenuation, 20.0, 7));
  CHECK(values(noisy, "input") == values(clean, "input"));
  // Signal RMS over the pulse window [T, T + one period] of the clean output.
  double signal_sum = 0.0;
  std::size_t signal_count = 0;
  double noise_sum = 0.0, noise_mean = 0.0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const double t = clean.time(i);
    if (t >= travel_s && t <= travel_s + period_s) {
      signal_sum += values(clean, "output")[i] * values(clean, "output")[i];
      ++signal_count;
    }
    const double noise = values(noisy, "output")[i] - values(clean, "output")[i];
    noise_sum += noise * noise;
    noise_mean += noise;
  }
  const double n = static_cast<double>(clean.size());
  const double requested = std::sqrt(signal_sum / static_cast<double>(signal_count)) / 10.0;
  const double measured = std::sqrt(noise_sum / n);
  // The RMS of 10 000 Gaussian samples scatters by 1/sqrt(2 n) = 0.7 %.
  CHECK(measured == Approx(requested).epsilon(0.03));
  CHECK(std::abs(noise_mean / n) < 4.0 * requested / std::sqrt(n));

  CHECK(values(synthetic_shot(thesis_shot(no_attenuation, 20.0, 7)), "output") ==
        values(noisy, "output"));
  CHECK(values(synthetic_shot(thesis_shot(no_attenuation, 20.0, 8)), "output") !=
        values(noisy, "output"));
}

TEST_CASE("Synthetic near-field precursor arrives earlier with opposite polarity", "[synthetic]") {
  SyntheticShotOptions options = thesis_shot();
  options.path.travel_time_s = 1000 * dt_s;
  options.path.precursor = NearFieldPrecursor{0.2, 0.5};
  const Trace trace = synthetic_shot(options);
  const auto& in = values(trace, "input");
  double worst = 0.0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double main = i >= 1000 ? in[i - 1000] : 0.0;
    const double precursor = i >= 500 ? in[i - 500] : 0.0;
    worst = std::max(worst, std::abs(values(trace, "output")[i] - gain * (main - 0.2 * precursor)));
  }
  CHECK(worst < 1e-12 * gain);
}

TEST_CASE("Synthetic shot refuses bad options naming them", "[synthetic]") {
  const auto refuses = [](auto change, const char* text) {
    SyntheticShotOptions options = thesis_shot();
    change(options);
    CHECK_THROWS_WITH(synthetic_shot(options), Catch::Contains(text));
  };
  refuses([](SyntheticShotOptions& o) { o.dt_s = 0.0; }, "dt must be finite and > 0");
  refuses([](SyntheticShotOptions& o) { o.samples = 1; }, "at least 2 samples");
  refuses([](SyntheticShotOptions& o) { o.pulse.frequency_hz = 6e5; }, "Nyquist");
  refuses([](SyntheticShotOptions& o) { o.pulse.cycles = 0.0; }, "cycles");
  refuses([](SyntheticShotOptions& o) { o.path.travel_time_s = -1e-3; }, "travel time");
  refuses([](SyntheticShotOptions& o) { o.path.travel_time_s = 1.0; }, "exceeds 10 record lengths");
  refuses([](SyntheticShotOptions& o) { o.path.quality_factor = 0.0; }, "quality factor Q");
  refuses(
      [](SyntheticShotOptions& o) {
        o.path.precursor = NearFieldPrecursor{0.1, 1.5};
      },
      "precursor arrival fraction");
  refuses([](SyntheticShotOptions& o) { o.snr_db = std::nan(""); }, "SNR");
  refuses(
      [](SyntheticShotOptions& o) {
        o.snr_db = 20.0;
        o.path.travel_time_s = 20e-3; // the pulse window lies past the 10 ms record
      },
      "SNR is undefined");
}
