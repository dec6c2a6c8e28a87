#include <catch2/catch.hpp>

#include "benderlab/signal/first_main_peak.hpp"
#include "test_pick_shots.hpp"

#include <cmath>

using namespace benderlab::signal;
using namespace benderlab::signal::test;

// Error bounds (docs/signal-pickers.md): the thesis' pulse through an exact delay is picked to
// 0.15 dt (the band-limited shift of a kinked pulse ripples by 3e-3, which moves the vertex of
// a parabola fitted to a flat peak); white noise on the flat top moves it by up to 6 us at
// 40 dB and 15 us at 20 dB; attenuation (Q >= 10) broadens the pulse and moves the peak by
// < 1 % of T.

TEST_CASE("First main peak of an exact-delay shot gives the delay", "[pick][first_main_peak]") {
  const Trace trace = synthetic_shot(thesis_shot());
  const Pick pick = first_main_peak(shot_view(trace));
  REQUIRE(pick.found);
  CHECK(pick.method == "first_main_peak");
  CHECK(pick.input_time_s == Approx(period_s / 4).margin(0.01 * dt_s));
  CHECK(std::abs(pick.travel_time_s - travel_s) < 0.15 * dt_s);
  CHECK(pick.output_time_s - pick.input_time_s == Approx(pick.travel_time_s));
  CHECK(pick.polarity == 1);
  CHECK(pick.quality == Approx(1.0).margin(1e-3));
}

TEST_CASE("First main peak stays within its noise bounds at 40 and 20 dB",
          "[pick][first_main_peak]") {
  for (const auto& [snr_db, bound_s] : {std::pair{40.0, 6e-6}, std::pair{20.0, 15e-6}})
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Trace trace = synthetic_shot(thesis_shot(no_attenuation, snr_db, seed));
      const Pick pick = first_main_peak(shot_view(trace));
      INFO("SNR " << snr_db << " dB, seed " << seed << ": " << pick.note);
      REQUIRE(pick.found);
      CHECK(std::abs(pick.travel_time_s - travel_s) < bound_s);
    }
}

TEST_CASE("First main peak through an attenuating path stays within 1 % of T",
          "[pick][first_main_peak]") {
  for (const double q : {10.0, 20.0, 30.0})
    for (const double snr_db : {no_noise, 40.0}) {
      const Trace trace = synthetic_shot(thesis_shot(q, snr_db, 3));
      const Pick pick = first_main_peak(shot_view(trace));
      INFO("Q " << q << ", SNR " << snr_db);
      REQUIRE(pick.found);
      CHECK(std::abs(pick.travel_time_s - travel_s) < 0.01 * travel_s);
    }
}

TEST_CASE("First main peak obeys the polarity rule", "[pick][first_main_peak]") {
  const Trace trace = synthetic_shot(thesis_shot());
  std::vector<double> inverted = trace.channel("output").values;
  for (double& v : inverted) v = -v;
  const ShotView shot{trace.channel("input").values, inverted, trace.t0(), trace.dt(), 0.0};

  // In-phase rule on an inverted receiver: the first positive lobe is the second half-cycle.
  const Pick in_phase = first_main_peak(shot);
  REQUIRE(in_phase.found);
  CHECK(std::abs(in_phase.travel_time_s - (travel_s + period_s / 2)) < 0.15 * dt_s);
  CHECK(in_phase.polarity == 1);

  for (const PolarityRule rule : {PolarityRule::opposite_to_input, PolarityRule::either}) {
    const Pick pick = first_main_peak(shot, {}, {0.3, rule});
    REQUIRE(pick.found);
    CHECK(std::abs(pick.travel_time_s - travel_s) < 0.15 * dt_s);
    CHECK(pick.polarity == -1);
  }
}

TEST_CASE("First main peak skips a precursor below the main fraction", "[pick][first_main_peak]") {
  SyntheticShotOptions options = thesis_shot();
  options.path.precursor = NearFieldPrecursor{0.2, 0.5};
  const Pick pick = first_main_peak(shot_view(synthetic_shot(options)));
  REQUIRE(pick.found);
  CHECK(std::abs(pick.travel_time_s - travel_s) < 0.15 * dt_s);
  // With a 10 % rule the precursor's positive half-cycle (at T/2 + 3/4 period) is main.
  const Pick low_rule = first_main_peak(shot_view(synthetic_shot(options)), {}, {0.1});
  REQUIRE(low_rule.found);
  CHECK(std::abs(low_rule.travel_time_s - (travel_s / 2 + period_s / 2)) < 0.5 * dt_s);
}

TEST_CASE("First main peak searches only the travel-time window", "[pick][first_main_peak]") {
  // Two arrivals: one at T1 = 0.8 ms with 40 % of the amplitude of one at T2 = 1.8 ms.
  OwnedShot shot;
  shot.input = sampled_pulse(0.0, 1.0);
  const auto first = sampled_pulse(0.8e-3, 0.4e-3);
  const auto second = sampled_pulse(1.8e-3, 1e-3);
  shot.output.resize(first.size());
  for (std::size_t i = 0; i < first.size(); ++i) shot.output[i] = first[i] + second[i];

  const Pick whole = first_main_peak(shot.view());
  REQUIRE(whole.found);
  CHECK(whole.travel_time_s == Approx(0.8e-3).margin(0.01 * dt_s));
  CHECK(whole.quality == Approx(0.4).margin(1e-3));
  const Pick strict = first_main_peak(shot.view(), {}, {0.5});
  REQUIRE(strict.found);
  CHECK(strict.travel_time_s == Approx(1.8e-3).margin(0.01 * dt_s));
  const Pick windowed = first_main_peak(shot.view(), {1.0e-3, 3e-3});
  REQUIRE(windowed.found);
  CHECK(windowed.travel_time_s == Approx(1.8e-3).margin(0.01 * dt_s));
}

TEST_CASE("First main peak reports a flat output as not found", "[pick][first_main_peak]") {
  OwnedShot shot;
  shot.input = sampled_pulse(0.0, 1.0);
  shot.output.assign(shot.input.size(), 0.0);
  const Pick pick = first_main_peak(shot.view());
  CHECK_FALSE(pick.found);
  CHECK_THAT(pick.note, Catch::Contains("flat"));
  CHECK(std::isnan(pick.travel_time_s));
  CHECK(pick.polarity == 0);
}
