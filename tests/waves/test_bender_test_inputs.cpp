// What the virtual bender test refuses, and what it reports besides the signals.
#include <catch2/catch.hpp>

#include "lattice_scenes.hpp"

#include "benderlab/waves/lattice_theory.hpp"

#include <cmath>

using namespace benderlab;
using namespace benderlab::waves;

namespace {

struct Setup {
  Lattice lattice = build_lattice(test::clay_lattice(LatticeKind::square, 40));
  BenderTestSettings test;
  Setup() {
    test.pulse.frequency_hz = 2e7; // a tenth of the cut-off, lambda ~16 rows
    test.pulse.amplitude_m = 1e-13;
    test.transmitter = lattice.rows.front();
    test.receivers = test::row_receivers(lattice, {10, 20});
    test.duration_s = 1.2e-7;
  }
};

} // namespace

TEST_CASE("bender test refuses unusable settings, naming them", "[bender_inputs]") {
  Setup s;
  SECTION("no transmitter") {
    s.test.transmitter.clear();
    CHECK_THROWS_WITH(run_bender_test(s.lattice.state, {}, s.test), Catch::Contains("transmitter has no sphere"));
  }
  SECTION("a sphere that does not exist") {
    s.test.receivers[1].spheres.push_back(100000);
    CHECK_THROWS_WITH(run_bender_test(s.lattice.state, {}, s.test), Catch::Contains("sphere 100000 does not exist"));
  }
  SECTION("a receiver sphere that is driven") {
    s.test.receivers[0].spheres.push_back(s.test.transmitter.front());
    CHECK_THROWS_WITH(run_bender_test(s.lattice.state, {}, s.test), Catch::Contains("is also driven"));
  }
  SECTION("a receiver below the transmitter") {
    s.test.transmitter = s.lattice.rows[30];
    CHECK_THROWS_WITH(run_bender_test(s.lattice.state, {}, s.test), Catch::Contains("not above the transmitter"));
  }
  SECTION("too few samples per period") {
    s.test.samples_per_period = 10;
    CHECK_THROWS_WITH(run_bender_test(s.lattice.state, {}, s.test), Catch::Contains("samples per period"));
  }
  SECTION("a non-positive amplitude") {
    s.test.pulse.amplitude_m = 0.0;
    CHECK_THROWS_WITH(run_bender_test(s.lattice.state, {}, s.test), Catch::Contains("amplitude"));
  }
}

TEST_CASE("bender test samples at least 20 times per period and reports the strain", "[bender_inputs]") {
  Setup s;
  s.test.samples_per_period = 20;
  const VirtualShot shot = run_bender_test(s.lattice.state, {}, s.test);
  CHECK(shot.trace.dt() <= 1.0 / (20.0 * s.test.pulse.frequency_hz));
  CHECK(shot.trace.duration() >= s.test.duration_s);
  // The input channel is the prescribed pulse; the receivers start at rest.
  CHECK(shot.trace.channel("input").values.front() == 0.0);
  CHECK(shot.trace.channel("row_10").values.front() == 0.0);
  // Plane wave: strain ~ 2 pi f A / c near the transmitter (the layers resolve it coarsely).
  const double c = long_wave_shear_speed(shear_wave_model(test::clay_lattice(LatticeKind::square, 40)));
  const double estimate = 2.0 * M_PI * s.test.pulse.frequency_hz * s.test.pulse.amplitude_m / c;
  CHECK(shot.peak_shear_strain > 0.3 * estimate);
  CHECK(shot.peak_shear_strain < 1.5 * estimate);
  CHECK(shot.receiver_distance_m[0] == Approx(10 * s.lattice.row_spacing_m).epsilon(1e-12));
}

TEST_CASE("the quiet run removes what the specimen does without the pulse", "[bender_inputs]") {
  Setup s;
  // A lattice that is not at rest: every sphere drifts along x; without the pulse the receivers
  // would record that drift.
  dem::SceneState<2> moving = s.lattice.state;
  for (auto& v : moving.particles.velocity) v.x() = 1e-4;
  s.test.subtract_quiet_run = true;
  const VirtualShot with_quiet = run_bender_test(moving, {}, s.test);
  const VirtualShot at_rest = run_bender_test(s.lattice.state, {}, s.test);
  const auto& a = with_quiet.trace.channel("row_20").values;
  const auto& b = at_rest.trace.channel("row_20").values;
  double peak = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    peak = std::max(peak, std::abs(b[k]));
    worst = std::max(worst, std::abs(a[k] - b[k]));
  }
  CHECK(peak > 0.0);
  CHECK(worst < 1e-3 * peak);
}

TEST_CASE("tests at several amplitudes share one quiet run and equal the tests run one by one", "[bender_inputs]") {
  Setup s;
  // Not at rest, so the quiet run's part of every channel is not zero.
  dem::SceneState<2> moving = s.lattice.state;
  for (auto& v : moving.particles.velocity) v.x() = 1e-4;
  s.test.subtract_quiet_run = true;
  const std::vector<VirtualShot> both = run_bender_test_at_amplitudes(moving, {}, s.test, {1.0, 0.5});
  REQUIRE(both.size() == 2);
  BenderTestSettings half = s.test;
  half.pulse.amplitude_m *= 0.5;
  const VirtualShot alone_full = run_bender_test(moving, {}, s.test);
  const VirtualShot alone_half = run_bender_test(moving, {}, half);
  for (const char* channel : {"input", "row_10", "row_20", "row_20_velocity"}) {
    CHECK(both[0].trace.channel(channel).values == alone_full.trace.channel(channel).values);
    CHECK(both[1].trace.channel(channel).values == alone_half.trace.channel(channel).values);
  }
  // The half-amplitude shot is the half-amplitude test, not a copy of the full one.
  CHECK(both[1].trace.channel("row_20").values != both[0].trace.channel("row_20").values);
  CHECK(both[1].peak_shear_strain == alone_half.peak_shear_strain);
  // Three DEM runs, not four: the progress of one run without a quiet twin, counted, three times.
  const auto progress_calls = [&](const BenderTestSettings& settings, const std::vector<double>& scales) {
    int calls = 0;
    run_bender_test_at_amplitudes(moving, {}, settings, scales, [&](double) { ++calls; });
    return calls;
  };
  BenderTestSettings alone = s.test;
  alone.subtract_quiet_run = false;
  CHECK(progress_calls(s.test, {1.0, 0.5}) == 3 * progress_calls(alone, {1.0}));
  CHECK_THROWS_WITH(run_bender_test_at_amplitudes(moving, {}, s.test, {}), Catch::Contains("amplitude scale"));
  CHECK_THROWS_WITH(run_bender_test_at_amplitudes(moving, {}, s.test, {1.0, -0.5}),
                    Catch::Contains("amplitude scale must be finite and > 0, got -0.5"));
}
