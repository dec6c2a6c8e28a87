#include <catch2/catch.hpp>

#include "benderlab/signal/characteristic_points.hpp"
#include "benderlab/signal/cross_correlation.hpp"
#include "benderlab/signal/cross_spectrum.hpp"
#include "benderlab/signal/first_main_peak.hpp"
#include "test_pick_shots.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

using namespace benderlab::signal;
using namespace benderlab::signal::test;

namespace {

using Picker = std::function<void(const ShotView&, const TravelTimeWindow&)>;

// Every picker, under the name its messages carry.
const std::vector<std::pair<std::string, Picker>>& pickers() {
  static const std::vector<std::pair<std::string, Picker>> all{
      {"first_main_peak",
       [](const ShotView& s, const TravelTimeWindow& w) { first_main_peak(s, w); }},
      {"characteristic_points",
       [](const ShotView& s, const TravelTimeWindow& w) { characteristic_points(s, w); }},
      {"cross_correlation",
       [](const ShotView& s, const TravelTimeWindow& w) { cross_correlation_picks(s, w); }},
      {"cross_spectrum_phase",
       [](const ShotView& s, const TravelTimeWindow& w) { cross_spectrum_pick(s, w); }},
      {"shot_spectra", [](const ShotView& s, const TravelTimeWindow& w) { ShotSpectra(s, w); }},
  };
  return all;
}

} // namespace

TEST_CASE("Every picker refuses an invalid shot or window naming itself and the fault",
          "[pick][validation]") {
  const std::vector<double> input = sampled_pulse(0.0, 1.0, 2000);
  const std::vector<double> output = sampled_pulse(0.5e-3, 1e-3, 2000);
  const std::vector<double> shorter(output.begin(), output.end() - 1);
  std::vector<double> with_nan = output;
  with_nan[77] = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const ShotView good{input, output, -1e-3, dt_s, 0.0};

  struct Case {
    ShotView shot;
    TravelTimeWindow window;
    const char* message;
  };
  const std::vector<Case> cases{
      {{input, shorter, -1e-3, dt_s, 0.0}, {}, "input has 2000 samples but output has 1999"},
      {{input, output, -1e-3, 0.0, 0.0}, {}, "dt must be finite and > 0"},
      {{input, output, -1e-3, -dt_s, 0.0}, {}, "dt must be finite and > 0"},
      {{input, output, inf, dt_s, 0.0}, {}, "t0 must be finite"},
      {{input, with_nan, -1e-3, dt_s, 0.0}, {}, "output sample 77 is not finite"},
      {{std::span(input).first(2), std::span(output).first(2), 0.0, dt_s, 0.0},
       {},
       "at least 3 samples"},
      {good, {-1e-3, 1e-3}, "must start at a finite time >= 0"},
      {good, {1e-3, 1e-3}, "is empty"},
      {good, {1e-3, std::nan("")}, "is empty"},
      {good, {5e-3, inf}, "after the record ends"},
  };
  for (const auto& [name, pick] : pickers()) {
    CHECK_NOTHROW(pick(good, {}));
    for (const Case& c : cases) {
      INFO(name << ": " << c.message);
      CHECK_THROWS_WITH(pick(c.shot, c.window),
                        Catch::StartsWith(name + ": ") && Catch::Contains(c.message));
    }
  }
}

TEST_CASE("Pickers refuse out-of-range options", "[pick][validation]") {
  const Trace trace = synthetic_shot(thesis_shot());
  const ShotView shot = shot_view(trace);
  CHECK_THROWS_WITH(first_main_peak(shot, {}, {0.0}), Catch::Contains("main_fraction"));
  CHECK_THROWS_WITH(first_main_peak(shot, {}, {1.5}), Catch::Contains("main_fraction"));
  CHECK_THROWS_WITH(characteristic_points(shot, {}, {0.0, 0.01}), Catch::Contains("noise_k"));
  CHECK_THROWS_WITH(characteristic_points(shot, {}, {5.0, 1.0}), Catch::Contains("floor_fraction"));
  CHECK_THROWS_WITH(cross_correlation_picks(shot, {}, {0.0}), Catch::Contains("major_fraction"));
  CHECK_THROWS_WITH(cross_spectrum_pick(shot, {}, {0.0, 0.9}), Catch::Contains("band_fraction"));
  CHECK_THROWS_WITH(cross_spectrum_pick(shot, {}, {0.2, 1.5}), Catch::Contains("min_coherence"));
}

TEST_CASE("shot_view reads the named channels and the trigger", "[pick][validation]") {
  SyntheticShotOptions options = thesis_shot();
  options.pulse.start_s = 0.2e-3;
  const Trace trace = synthetic_shot(options);
  const ShotView shot = shot_view(trace);
  CHECK(shot.input.data() == trace.channel("input").values.data());
  CHECK(shot.output.size() == trace.size());
  CHECK(shot.t0_s == trace.t0());
  CHECK(shot.dt_s == trace.dt());
  CHECK(shot.trigger_s == 0.2e-3);
  CHECK_THROWS_AS(shot_view(trace, "CH1"), std::out_of_range);
  const Trace untriggered(0.0, 1.0, {{"input", "V", {1, 2, 3}}, {"output", "V", {1, 2, 3}}});
  CHECK(shot_view(untriggered).trigger_s == 0.0);
}
