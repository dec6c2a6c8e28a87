#include <catch2/catch.hpp>

#include "benderlab/signal/cross_spectrum.hpp"
#include "test_pick_shots.hpp"

#include <cmath>
#include <numbers>

using namespace benderlab::signal;
using namespace benderlab::signal::test;

namespace {

constexpr double pi = std::numbers::pi;

// What the weighted phase fit must return for a noise-free thesis shot through a constant-Q
// path, worked out from the analytic spectra over the band the picker reports:
// phase(f) = -2 pi f tau(f), tau(f) = T (f0/f)^gamma; weight |G_xy| = |S(f)|^2 |H(f)| with the
// one-cycle sine's |S(f)| = 2 w0 |sin(w P / 2)| / |w0^2 - w^2|. The least-squares slope of
// phase against f, over a fine grid, gives the expected delay -slope / (2 pi).
double expected_fit_delay_s(double low_hz, double high_hz, double quality_factor) {
  const double gamma = dispersion_exponent(quality_factor);
  const double w0 = 2.0 * pi * pulse_hz;
  double sw = 0.0, sf = 0.0, sp = 0.0, sff = 0.0, sfp = 0.0;
  constexpr int steps = 4000;
  for (int i = 0; i <= steps; ++i) {
    const double f = low_hz + (high_hz - low_hz) * (i + 0.5) / (steps + 1.0);
    const double w = 2.0 * pi * f;
    const double spectrum =
        2.0 * w0 * std::abs(std::sin(w * period_s / 2)) / std::abs(w0 * w0 - w * w);
    const double tau = travel_s * std::pow(pulse_hz / f, gamma);
    const double attenuation =
        std::isinf(quality_factor) ? 1.0 : std::exp(-pi * f * tau / quality_factor);
    const double weight = spectrum * spectrum * attenuation;
    const double phase = -2.0 * pi * f * tau;
    sw += weight;
    sf += weight * f;
    sp += weight * phase;
    sff += weight * f * f;
    sfp += weight * f * phase;
  }
  const double slope = (sw * sfp - sf * sp) / (sw * sff - sf * sf);
  return -slope / (2.0 * pi);
}

CrossSpectrumPick pick_of(const SyntheticShotOptions& options) {
  return cross_spectrum_pick(shot_view(synthetic_shot(options)));
}

} // namespace

TEST_CASE("Cross-spectrum phase of an exact-delay shot gives the delay", "[pick][cross_spectrum]") {
  const CrossSpectrumPick result = pick_of(thesis_shot());
  REQUIRE(result.pick.found);
  CHECK(result.pick.method == "cross_spectrum_phase");
  CHECK(std::abs(result.pick.travel_time_s - travel_s) < 1e-3 * dt_s);
  CHECK(result.pick.polarity == 1);
  CHECK(result.pick.quality > 0.9999);
  CHECK(result.mean_coherence == 1.0);
  // The one-cycle sine's spectrum peaks near 4 kHz; 20 % of it spans roughly 0.5 - 9 kHz.
  CHECK(result.band_low_hz < 1.5e3);
  CHECK(result.band_high_hz > 8e3);
  CHECK(result.band_high_hz < 10e3);
  CHECK(result.band_bins > 100);
  CHECK_THAT(result.pick.note, Catch::Contains("band"));
}

TEST_CASE("Cross-spectrum phase recovers the group delay of a dispersive path",
          "[pick][cross_spectrum]") {
  for (const double q : {10.0, 20.0, 30.0}) {
    const CrossSpectrumPick result = pick_of(thesis_shot(q));
    INFO("Q " << q << ": " << result.pick.note);
    REQUIRE(result.pick.found);
    const double expected = expected_fit_delay_s(result.band_low_hz, result.band_high_hz, q);
    CHECK(std::abs(result.pick.travel_time_s - expected) < 2e-5 * travel_s);
    // ... which is the group delay, shorter than the phase delay T at the pulse frequency.
    CHECK(result.pick.travel_time_s < travel_s * (1.0 - 0.3 * dispersion_exponent(q)));
  }
}

TEST_CASE("Cross-spectrum phase stays within its noise bounds", "[pick][cross_spectrum]") {
  for (const auto& [snr_db, bound_s] :
       {std::pair{40.0, 0.3 * dt_s}, std::pair{20.0, 3.0 * dt_s}, std::pair{10.0, 8.0 * dt_s}})
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const CrossSpectrumPick result = pick_of(thesis_shot(no_attenuation, snr_db, seed));
      INFO("SNR " << snr_db << " dB, seed " << seed << ": " << result.pick.note);
      REQUIRE(result.pick.found);
      CHECK(std::abs(result.pick.travel_time_s - travel_s) < bound_s);
    }
}

TEST_CASE("Cross-spectrum phase averages several shots with coherence", "[pick][cross_spectrum]") {
  std::vector<Trace> traces;
  for (std::uint64_t seed = 11; seed <= 18; ++seed)
    traces.push_back(synthetic_shot(thesis_shot(no_attenuation, 10.0, seed)));
  std::vector<ShotView> shots;
  for (const Trace& trace : traces) shots.push_back(shot_view(trace));
  const CrossSpectrumPick averaged = cross_spectrum_pick(shots);
  REQUIRE(averaged.pick.found);
  CHECK(std::abs(averaged.pick.travel_time_s - travel_s) < 3.0 * dt_s);
  CHECK(averaged.mean_coherence < 1.0);
  CHECK(averaged.mean_coherence >= 0.9);
  // The coherence rule narrows the band against the single-shot one.
  const CrossSpectrumPick single = cross_spectrum_pick(shots.front());
  CHECK(averaged.band_bins < single.band_bins);
  CrossSpectrumOptions lax;
  lax.min_coherence = 0.0;
  CHECK(cross_spectrum_pick(shots, {}, lax).band_bins >= averaged.band_bins);
}

TEST_CASE("Cross-spectrum phase reports polarity and respects the window",
          "[pick][cross_spectrum]") {
  const Trace trace = synthetic_shot(thesis_shot());
  std::vector<double> inverted = trace.channel("output").values;
  for (double& v : inverted) v = -v;
  const ShotView shot{trace.channel("input").values, inverted, trace.t0(), trace.dt(), 0.0};
  const CrossSpectrumPick flipped = cross_spectrum_pick(shot);
  REQUIRE(flipped.pick.found);
  CHECK(flipped.pick.polarity == -1);
  CHECK(std::abs(flipped.pick.travel_time_s - travel_s) < 1e-3 * dt_s);

  const CrossSpectrumPick outside = cross_spectrum_pick(shot_view(trace), {0.0, 0.5e-3});
  CHECK_FALSE(outside.pick.found);
  CHECK_THAT(outside.pick.note, Catch::Contains("outside the travel-time window"));
}

TEST_CASE("Cross-spectrum phase from precomputed spectra equals the direct call",
          "[pick][cross_spectrum]") {
  const Trace trace = synthetic_shot(thesis_shot(30.0, 20.0, 9));
  const ShotSpectra spectra(shot_view(trace));
  CHECK(cross_spectrum_pick(spectra).pick.travel_time_s ==
        cross_spectrum_pick(shot_view(trace)).pick.travel_time_s);
  const Trace shorter = synthetic_shot([] {
    SyntheticShotOptions o = thesis_shot();
    o.samples = 8000;
    return o;
  }());
  const std::vector<ShotSpectra> mixed = [&] {
    std::vector<ShotSpectra> v;
    v.emplace_back(shot_view(trace));
    v.emplace_back(shot_view(shorter));
    return v;
  }();
  CHECK_THROWS_WITH(cross_spectrum_pick(std::span<const ShotSpectra>(mixed)),
                    Catch::Contains("share their time base"));
  CHECK_THROWS_WITH(cross_spectrum_pick(std::span<const ShotView>{}), Catch::Contains("no shot"));
}
