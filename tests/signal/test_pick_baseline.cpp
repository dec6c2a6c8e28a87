#include <catch2/catch.hpp>

#include "benderlab/signal/characteristic_points.hpp"
#include "benderlab/signal/cross_correlation.hpp"
#include "benderlab/signal/cross_spectrum.hpp"
#include "benderlab/signal/first_main_peak.hpp"
#include "test_pick_shots.hpp"

#include <cmath>

using namespace benderlab::signal;
using namespace benderlab::signal::test;

TEST_CASE("Pickers remove the pre-trigger baselines of both channels", "[pick][baseline]") {
  // Offsets larger than the signals themselves: without baseline removal every picker would
  // see a step at the record's edges and a far larger |output|.
  const Trace trace = synthetic_shot(thesis_shot(20.0, 40.0, 6));
  std::vector<double> input = trace.channel("input").values;
  std::vector<double> output = trace.channel("output").values;
  for (double& v : input) v += 0.3;
  for (double& v : output) v -= 2e-3;
  const ShotView plain = shot_view(trace);
  const ShotView offset{input, output, trace.t0(), trace.dt(), 0.0};

  const auto same = [](const Pick& a, const Pick& b) {
    INFO(a.method);
    REQUIRE(a.found);
    REQUIRE(b.found);
    CHECK(std::abs(a.travel_time_s - b.travel_time_s) < 1e-12);
    CHECK(a.polarity == b.polarity);
  };
  same(first_main_peak(plain), first_main_peak(offset));
  const CharacteristicPoints p = characteristic_points(plain), q = characteristic_points(offset);
  same(p.first_deflection, q.first_deflection);
  same(p.first_bump, q.first_bump);
  same(p.first_zero_crossing, q.first_zero_crossing);
  const CrossCorrelationPicks c = cross_correlation_picks(plain),
                              d = cross_correlation_picks(offset);
  same(c.first_major, d.first_major);
  same(c.global, d.global);
  same(cross_spectrum_pick(plain).pick, cross_spectrum_pick(offset).pick);
}
