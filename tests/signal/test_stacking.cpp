#include <catch2/catch.hpp>

#include "benderlab/signal/stacking.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using benderlab::signal::stack;
using benderlab::signal::Trace;

namespace {

constexpr std::size_t n_samples = 4000;

// A received wave: a 5 kHz sine burst at 1 MHz sampling.
std::vector<double> clean_wave() {
  std::vector<double> s(n_samples);
  for (std::size_t i = 0; i < n_samples; ++i)
    s[i] = std::sin(2.0 * std::numbers::pi * 5e3 * static_cast<double>(i) * 1e-6);
  return s;
}

Trace shot(std::vector<double> receiver, double t0 = -1e-3, double dt = 1e-6) {
  return Trace(t0, dt,
               {{"input", "V", std::vector<double>(receiver.size(), 1.0)},
                {"output", "mV", std::move(receiver)}},
               {"shot1.csv", "tektronix", "TBS1052B", 0.0, {}});
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

} // namespace

TEST_CASE("A stack of identical shots equals the shot", "[stacking]") {
  const Trace one = shot(clean_wave());
  const std::vector<Trace> shots(7, one);
  const Trace stacked = stack(shots);
  CHECK(stacked.channel(1).values == one.channel(1).values);
  CHECK(stacked.channel(0).values == one.channel(0).values);
  CHECK(stacked.t0() == one.t0());
  CHECK(stacked.dt() == one.dt());
  CHECK(stacked.channel(1).unit == "mV");
  CHECK(stacked.source().file == "shot1.csv");
  CHECK(stack(std::vector<Trace>{one}).channel(1).values == one.channel(1).values);
}

TEST_CASE("Stacking averages the shots sample by sample", "[stacking]") {
  const std::vector<Trace> shots{shot({1.0, 2.0, 3.0}), shot({4.0, 5.0, 6.0}),
                                 shot({7.0, 8.0, 12.0}), shot({-4.0, 1.0, 3.0})};
  CHECK(stack(shots).channel(1).values == std::vector<double>{2.0, 4.0, 6.0});
}

TEST_CASE("Stacking N shots with independent noise divides the noise RMS by sqrt(N)",
          "[stacking]") {
  // Unit-variance Gaussian noise on every shot. The RMS of n = 4000 residual samples has a
  // relative standard deviation of 1/sqrt(2 n) = 1.1 %; the bound below is 5.3 of those.
  const std::vector<double> wave = clean_wave();
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t n_shots : {4u, 16u, 64u}) {
    INFO(n_shots << " shots");
    std::vector<Trace> shots;
    for (std::size_t k = 0; k < n_shots; ++k) {
      std::vector<double> noisy = wave;
      for (double& v : noisy) v += noise(rng);
      shots.push_back(shot(std::move(noisy)));
    }
    const double residual = rms_difference(stack(shots).channel(1).values, wave);
    CHECK(residual * std::sqrt(static_cast<double>(n_shots)) == Approx(1.0).epsilon(0.06));
  }
}

TEST_CASE("Stacking refuses mismatched shots naming the mismatch", "[stacking]") {
  const Trace good = shot(clean_wave());
  auto check_refused = [&](const Trace& bad, const std::string& what) {
    CHECK_THROWS_WITH(stack(std::vector<Trace>{good, good, bad}),
                      Catch::Contains("shot 2 does not match shot 0") && Catch::Contains(what));
  };
  check_refused(shot(clean_wave(), -1e-3, 2e-6), "dt = 2e-06 s instead of");
  check_refused(shot(clean_wave(), -0.9e-3), "t0 = -0.0009 s");
  check_refused(shot(std::vector<double>(100, 0.0)), "100 samples instead of 4000");
  check_refused(good.select({"output"}), "1 channels instead of 2");
  const std::vector<double>& wave = good.channel(1).values;
  check_refused(good.with_channels({good.channel(0), {"receiver", "mV", wave}}),
                "channel 1 is 'receiver' [mV] instead of 'output'");
  check_refused(good.with_channels({good.channel(0), {"output", "V", wave}}),
                "'output' [V] instead of 'output' [mV]");
  CHECK_THROWS_WITH(stack(std::vector<Trace>{}), Catch::Contains("no shots"));
  // Rounding-level differences in the time base are not mismatches.
  CHECK_NOTHROW(
      stack(std::vector<Trace>{good, shot(clean_wave(), -1e-3 + 1e-12, 1e-6 * (1 + 1e-12))}));
}
