#include <catch2/catch.hpp>

#include "benderlab/signal/baseline.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using benderlab::signal::remove_linear_trend;
using benderlab::signal::subtract_pretrigger_mean;
using benderlab::signal::Trace;

namespace {

// A record like a scope's: 1 ms before the trigger at t = 0, 2 ms after, 1 MHz sampling.
constexpr double t0_s = -1e-3;
constexpr double dt_s = 1e-6;
constexpr std::size_t n_samples = 3000;

// One 5 kHz sine period starting 0.2 ms after the trigger, zero elsewhere.
double pulse(std::size_t i) {
  const double t = t0_s + static_cast<double>(i) * dt_s - 2e-4;
  return (i >= 1200 && i < 1400) ? std::sin(2.0 * std::numbers::pi * 5e3 * t) : 0.0;
}

// offset + slope * t + pulse, one channel per (offset, slope).
Trace drifting_pulse_trace(double offset_a, double slope_a, double offset_b, double slope_b) {
  std::vector<double> a(n_samples), b(n_samples);
  for (std::size_t i = 0; i < n_samples; ++i) {
    const double t = t0_s + static_cast<double>(i) * dt_s;
    a[i] = offset_a + slope_a * t + pulse(i);
    b[i] = offset_b + slope_b * t - 0.5 * pulse(i);
  }
  return Trace(t0_s, dt_s, {{"input", "V", a}, {"output", "mV", b}},
               {"shot.csv", "keysight", "DSOX1204G", 0.0, {}});
}

void check_only_pulse_left(const Trace& corrected) {
  for (std::size_t i = 0; i < n_samples; ++i) {
    INFO("sample " << i);
    REQUIRE(corrected.channel(0).values[i] == Approx(pulse(i)).margin(1e-12));
    REQUIRE(corrected.channel(1).values[i] == Approx(-0.5 * pulse(i)).margin(1e-12));
  }
}

} // namespace

TEST_CASE("Pre-trigger mean subtraction removes a known offset exactly", "[baseline]") {
  const Trace trace = drifting_pulse_trace(0.25, 0.0, -40.0, 0.0);
  const Trace corrected = subtract_pretrigger_mean(trace, 0.0);
  check_only_pulse_left(corrected);
  CHECK(corrected.channel(1).unit == "mV");
  CHECK(corrected.t0() == trace.t0());
  CHECK(corrected.source().model == "DSOX1204G");
  CHECK(trace.channel(0).values[0] == Approx(0.25)); // the original is untouched
}

TEST_CASE("Pre-trigger linear fit removes a known offset and drift exactly", "[baseline]") {
  // Drifts of 300 V/s and -2e4 mV/s: 0.9 V and 60 mV over the record.
  check_only_pulse_left(remove_linear_trend(drifting_pulse_trace(0.25, 300.0, -40.0, -2e4), 0.0));
}

TEST_CASE("Whole-record linear detrend matches scipy detrend", "[baseline]") {
  // Reference: scipy.signal.detrend(x, type='linear') of a drifting, noisy sine
  // (tests/data/scipy/README.md). Tolerance 1e-12 of the largest reference value.
  std::ifstream in(BENDERLAB_TEST_DATA_DIR "/scipy/detrend_linear.txt");
  REQUIRE(in);
  std::string tag;
  std::size_t n = 0;
  REQUIRE(in >> tag >> n);
  REQUIRE(tag == "detrend");
  std::vector<double> x(n), expected(n);
  for (std::size_t i = 0; i < n; ++i) REQUIRE(in >> x[i] >> expected[i]);
  const Trace detrended = remove_linear_trend(Trace(0.0, 1.0, {{"x", "V", x}}));
  double scale = 0.0;
  for (double v : expected) scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < n; ++i)
    CHECK(detrended.channel(0).values[i] == Approx(expected[i]).margin(1e-12 * scale));
}

TEST_CASE("Baseline correction needs two pre-trigger samples and names the trigger and t0",
          "[baseline]") {
  const Trace trace = drifting_pulse_trace(0.0, 0.0, 0.0, 0.0);
  // The trigger half-way between the first two samples leaves one pre-trigger sample.
  CHECK_THROWS_WITH(subtract_pretrigger_mean(trace, t0_s + 0.5 * dt_s),
                    Catch::Contains("1 sample(s) before the trigger at t = -0.0009995 s") &&
                        Catch::Contains("t0 = -0.001 s"));
  CHECK_THROWS_WITH(remove_linear_trend(trace, -5.0), Catch::Contains("0 sample(s)"));
  CHECK_THROWS_WITH(remove_linear_trend(trace, std::numeric_limits<double>::quiet_NaN()),
                    Catch::Contains("trigger at t = nan s"));
  CHECK_NOTHROW(subtract_pretrigger_mean(trace, t0_s + 1.5 * dt_s));
  CHECK_THROWS_WITH(remove_linear_trend(Trace(0.0, 1.0, {{"x", "V", {1.0}}})),
                    Catch::Contains("at least 2 samples, the trace has 1"));
}
