#include <catch2/catch.hpp>

#include "benderlab/signal/characteristic_points.hpp"
#include "test_pick_shots.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace benderlab::signal;
using namespace benderlab::signal::test;

namespace {

// Time a sine of the pulse frequency takes to rise from 0 to `fraction` of its peak: the bias a
// threshold at that fraction adds to a first-deflection time.
double rise_time_s(double fraction) {
  return std::asin(fraction) / (2.0 * std::numbers::pi * pulse_hz);
}

// The input is noise-free, so its start is detected at the 1 % floor.
const double input_start_bias_s = rise_time_s(0.01);

CharacteristicPoints points_of(const SyntheticShotOptions& options) {
  return characteristic_points(shot_view(synthetic_shot(options)));
}

} // namespace

// Error bounds (docs/signal-pickers.md). Travel times are measured from the input start, so for
// the one-cycle sine the first bump lies a quarter period and the zero crossing half a period
// after the first deflection; thresholds delay the deflection by the rise time to the threshold.

TEST_CASE("Characteristic points of an exact-delay shot", "[pick][characteristic_points]") {
  const CharacteristicPoints points = points_of(thesis_shot());
  REQUIRE(points.first_deflection.found);
  REQUIRE(points.first_bump.found);
  REQUIRE(points.first_zero_crossing.found);
  CHECK(points.first_deflection.input_time_s == Approx(input_start_bias_s).margin(0.01 * dt_s));
  CHECK(std::abs(points.first_deflection.travel_time_s - travel_s) < 0.2 * dt_s);
  CHECK(std::abs(points.first_bump.travel_time_s - (travel_s + period_s / 4 - input_start_bias_s)) <
        0.15 * dt_s);
  CHECK(std::abs(points.first_zero_crossing.travel_time_s -
                 (travel_s + period_s / 2 - input_start_bias_s)) < 0.15 * dt_s);
  for (const Pick* p :
       {&points.first_deflection, &points.first_bump, &points.first_zero_crossing}) {
    CHECK(p->polarity == 1);
    CHECK(p->quality == Approx(0.99).margin(1e-3)); // 1 - 1 % floor / bump
  }
  CHECK(points.first_deflection.method == "first_deflection");
  CHECK(points.first_bump.method == "first_bump");
  CHECK(points.first_zero_crossing.method == "first_zero_crossing");
}

TEST_CASE("Characteristic points in noise follow the threshold bias",
          "[pick][characteristic_points]") {
  // Threshold 5 sigma, sigma = (gain / sqrt 2) / 10^(SNR/20): the deflection is late by the rise
  // time to that level; what remains is jitter, sigma / slope of the signal, bounded here.
  struct Case {
    double snr_db, deflection_s, bump_s, zero_s;
  };
  for (const Case c : {Case{40.0, 1e-6, 6e-6, 1e-6}, Case{20.0, 8e-6, 15e-6, 8e-6}})
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const CharacteristicPoints points = points_of(thesis_shot(no_attenuation, c.snr_db, seed));
      INFO("SNR " << c.snr_db << " dB, seed " << seed << ": " << points.first_deflection.note);
      REQUIRE(points.first_zero_crossing.found);
      const double threshold = 5.0 / std::sqrt(2.0) / std::pow(10.0, c.snr_db / 20.0);
      const double expected = travel_s + rise_time_s(threshold) - input_start_bias_s;
      CHECK(std::abs(points.first_deflection.travel_time_s - expected) < c.deflection_s);
      CHECK(std::abs(points.first_bump.travel_time_s -
                     (travel_s + period_s / 4 - input_start_bias_s)) < c.bump_s);
      CHECK(std::abs(points.first_zero_crossing.travel_time_s -
                     (travel_s + period_s / 2 - input_start_bias_s)) < c.zero_s);
    }
}

TEST_CASE("Characteristic points through an attenuating path", "[pick][characteristic_points]") {
  // Constant-Q dispersion lets the high frequencies run ahead: the foot of the pulse, and so the
  // first deflection at the 1 % floor, comes up to 8 % of T early (2.7 % at Q = 30, 6.3 % at
  // Q = 10); the bump and zero crossing stay within 1 % of T of their nominal places.
  for (const double q : {10.0, 30.0}) {
    const CharacteristicPoints points = points_of(thesis_shot(q));
    INFO("Q " << q);
    REQUIRE(points.first_zero_crossing.found);
    CHECK(points.first_deflection.travel_time_s < travel_s);
    CHECK(points.first_deflection.travel_time_s > 0.92 * travel_s);
    CHECK(std::abs(points.first_bump.travel_time_s - (travel_s + period_s / 4)) < 0.01 * travel_s);
    CHECK(std::abs(points.first_zero_crossing.travel_time_s - (travel_s + period_s / 2)) <
          0.01 * travel_s);
  }
}

TEST_CASE("Characteristic points see a near-field precursor first and inverted",
          "[pick][characteristic_points]") {
  SyntheticShotOptions options = thesis_shot();
  options.path.precursor = NearFieldPrecursor{0.2, 0.5};
  const CharacteristicPoints points = points_of(options);
  REQUIRE(points.first_bump.found);
  // The 1 % floor is 5 % of the precursor's amplitude.
  CHECK(std::abs(points.first_deflection.travel_time_s -
                 (travel_s / 2 + rise_time_s(0.05) - input_start_bias_s)) < 0.2 * dt_s);
  CHECK(points.first_deflection.polarity == -1);
  CHECK(points.first_bump.polarity == -1);
  CHECK(std::abs(points.first_bump.travel_time_s -
                 (travel_s / 2 + period_s / 4 - input_start_bias_s)) < 0.15 * dt_s);
  // Skipping the precursor is what the travel-time window is for.
  const CharacteristicPoints windowed =
      characteristic_points(shot_view(synthetic_shot(options)), {0.8 * travel_s, 2 * travel_s});
  CHECK(std::abs(windowed.first_deflection.travel_time_s - travel_s) < 0.2 * dt_s);
  CHECK(windowed.first_deflection.polarity == 1);
}

TEST_CASE("Characteristic points can be timed from the same input point",
          "[pick][characteristic_points]") {
  // Bump-to-bump and zero-to-zero: on an undistorted path every point gives T.
  CharacteristicPointOptions options;
  options.reference = CharacteristicReference::same_input_point;
  const Trace trace = synthetic_shot(thesis_shot());
  const CharacteristicPoints points = characteristic_points(shot_view(trace), {}, options);
  for (const Pick* p :
       {&points.first_deflection, &points.first_bump, &points.first_zero_crossing}) {
    INFO(p->method);
    REQUIRE(p->found);
    CHECK(std::abs(p->travel_time_s - travel_s) < 0.2 * dt_s);
  }
  CHECK(points.first_bump.input_time_s == Approx(period_s / 4).margin(0.01 * dt_s));
  CHECK(points.first_zero_crossing.input_time_s == Approx(period_s / 2).margin(0.01 * dt_s));
  // An input cut off before its zero crossing leaves that point without a reference.
  OwnedShot cut;
  cut.input = sampled_pulse(0.0, 1.0);
  std::fill(cut.input.begin() + 1000 + 60, cut.input.end(), 0.5);
  cut.output = trace.channel("output").values;
  const CharacteristicPoints partial = characteristic_points(cut.view(), {}, options);
  CHECK(partial.first_bump.found);
  CHECK_FALSE(partial.first_zero_crossing.found);
  CHECK_THAT(partial.first_zero_crossing.note, Catch::StartsWith("input does not return"));
}

TEST_CASE("Characteristic points threshold follows noise_k", "[pick][characteristic_points]") {
  const Trace trace = synthetic_shot(thesis_shot(no_attenuation, 40.0, 2));
  const CharacteristicPoints k5 = characteristic_points(shot_view(trace));
  const CharacteristicPoints k20 = characteristic_points(shot_view(trace), {}, {20.0, 0.01});
  const double sigma = 1.0 / std::sqrt(2.0) / 100.0;
  CHECK(k20.first_deflection.travel_time_s - k5.first_deflection.travel_time_s ==
        Approx(rise_time_s(20 * sigma) - rise_time_s(5 * sigma)).margin(0.5e-6));
}

TEST_CASE("Characteristic points report what they cannot find", "[pick][characteristic_points]") {
  OwnedShot shot;
  shot.input = sampled_pulse(0.0, 1.0);
  shot.output.assign(shot.input.size(), 0.0);
  CharacteristicPoints points = characteristic_points(shot.view());
  CHECK_FALSE(points.first_deflection.found);
  CHECK_FALSE(points.first_zero_crossing.found);
  CHECK_THAT(points.first_bump.note, Catch::Contains("flat"));

  // A pulse cut by the end of the window: deflection yes, bump no.
  shot.output = sampled_pulse(1e-3, 1e-3);
  points = characteristic_points(shot.view(), {0.0, 1e-3 + period_s / 8});
  CHECK(points.first_deflection.found);
  CHECK_FALSE(points.first_bump.found);
  CHECK_THAT(points.first_bump.note, Catch::Contains("before the window ends"));
}
