#include <catch2/catch.hpp>

#include "benderlab/signal/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

using benderlab::signal::ButterworthSpec;
using benderlab::signal::design_butterworth;
using benderlab::signal::FilterBand;
using benderlab::signal::frequency_response;
using benderlab::signal::SosFilter;

namespace {

FilterBand band_from_name(const std::string& name) {
  if (name == "lowpass") return FilterBand::lowpass;
  if (name == "highpass") return FilterBand::highpass;
  if (name == "bandpass") return FilterBand::bandpass;
  throw std::runtime_error("butter_sos.txt: unknown band '" + name + "'");
}

} // namespace

// Reference: scipy.signal.butter(order, edges, btype, fs=fs, output='sos') for orders 1..8,
// the three bands, 4 cutoffs (or bands) each, at 250 kHz and 1 MHz (tests/data/scipy/README.md).
// Tolerance, per section: max |b - b_ref| <= 1e-9 max |b_ref| and max |a - a_ref| <= 1e-9 max
// |a_ref| (norm-relative: the first section carries the gain, here down to 3e-23).
TEST_CASE("Butterworth sections match scipy butter section by section", "[butterworth]") {
  const std::string path = BENDERLAB_TEST_DATA_DIR "/scipy/butter_sos.txt";
  std::ifstream in(path);
  REQUIRE(in);
  std::string tag, band;
  int order = 0;
  double low_hz = 0.0, high_hz = 0.0, rate_hz = 0.0;
  std::size_t n_sections = 0, n_filters = 0;
  while (in >> tag >> band >> order >> low_hz >> high_hz >> rate_hz >> n_sections) {
    REQUIRE(tag == "filter");
    INFO(band << " order " << order << " low " << low_hz << " Hz high " << high_hz << " Hz fs "
              << rate_hz << " Hz");
    const SosFilter sos =
        design_butterworth({band_from_name(band), order, low_hz, high_hz}, rate_hz);
    REQUIRE(sos.size() == n_sections);
    for (std::size_t s = 0; s < n_sections; ++s) {
      double b0, b1, b2, a0, a1, a2;
      REQUIRE(in >> b0 >> b1 >> b2 >> a0 >> a1 >> a2);
      REQUIRE(a0 == 1.0);
      const double b_scale = std::max({std::abs(b0), std::abs(b1), std::abs(b2)});
      const double a_scale = std::max({1.0, std::abs(a1), std::abs(a2)});
      INFO("section " << s);
      CHECK(std::abs(sos[s].b0 - b0) <= 1e-9 * b_scale);
      CHECK(std::abs(sos[s].b1 - b1) <= 1e-9 * b_scale);
      CHECK(std::abs(sos[s].b2 - b2) <= 1e-9 * b_scale);
      CHECK(std::abs(sos[s].a1 - a1) <= 1e-9 * a_scale);
      CHECK(std::abs(sos[s].a2 - a2) <= 1e-9 * a_scale);
    }
    ++n_filters;
  }
  CHECK(n_filters == 2 * 3 * 8 * 4);
}

// Analytic property of every Butterworth design (independent of scipy): |H| = 1/sqrt(2) at
// each cutoff, and 1 at the centre of the pass band (DC, Nyquist, or the band centre where the
// pre-warped frequency is the geometric mean of the edges).
TEST_CASE("Butterworth designs are -3 dB at the cutoffs and 0 dB in the pass band",
          "[butterworth]") {
  const double fs = 500e3;
  const double half_power = 1.0 / std::sqrt(2.0);
  for (int order = 1; order <= 8; ++order) {
    INFO("order " << order);
    const SosFilter lp = design_butterworth(ButterworthSpec::lowpass(order, 20e3), fs);
    CHECK(frequency_response(lp, 20e3, fs).magnitude == Approx(half_power).epsilon(1e-9));
    CHECK(frequency_response(lp, 0.0, fs).magnitude == Approx(1.0).epsilon(1e-12));

    const SosFilter hp = design_butterworth(ButterworthSpec::highpass(order, 1e3), fs);
    CHECK(frequency_response(hp, 1e3, fs).magnitude == Approx(half_power).epsilon(1e-9));
    CHECK(frequency_response(hp, fs / 2.0, fs).magnitude == Approx(1.0).epsilon(1e-12));

    const double f1 = 2e3, f2 = 20e3;
    const SosFilter bp = design_butterworth(ButterworthSpec::bandpass(order, f1, f2), fs);
    CHECK(frequency_response(bp, f1, fs).magnitude == Approx(half_power).epsilon(1e-9));
    CHECK(frequency_response(bp, f2, fs).magnitude == Approx(half_power).epsilon(1e-9));
    auto warp = [&](double f) { return std::tan(std::numbers::pi * f / fs); };
    const double centre = std::atan(std::sqrt(warp(f1) * warp(f2))) * fs / std::numbers::pi;
    CHECK(frequency_response(bp, centre, fs).magnitude == Approx(1.0).epsilon(1e-12));
    CHECK(bp.size() == static_cast<std::size_t>(order)); // 2N poles in N sections
  }
}

TEST_CASE("Butterworth design refuses bad specs naming the value", "[butterworth]") {
  const double fs = 500e3;
  CHECK_THROWS_WITH(design_butterworth(ButterworthSpec::lowpass(0, 1e3), fs),
                    Catch::Contains("order must be 1..8, got 0"));
  CHECK_THROWS_WITH(design_butterworth(ButterworthSpec::lowpass(9, 1e3), fs),
                    Catch::Contains("got 9"));
  CHECK_THROWS_WITH(design_butterworth(ButterworthSpec::lowpass(2, 250e3), fs),
                    Catch::Contains("lowpass high_hz = 250000 Hz") &&
                        Catch::Contains("(0, 250000) Hz"));
  CHECK_THROWS_WITH(design_butterworth(ButterworthSpec::highpass(2, -5.0), fs),
                    Catch::Contains("highpass low_hz = -5 Hz"));
  CHECK_THROWS_WITH(design_butterworth(ButterworthSpec::highpass(2, 0.0), fs),
                    Catch::Contains("low_hz = 0 Hz"));
  CHECK_THROWS_WITH(
      design_butterworth(ButterworthSpec::lowpass(2, std::numeric_limits<double>::quiet_NaN()), fs),
      Catch::Contains("high_hz = nan Hz"));
  CHECK_THROWS_WITH(design_butterworth(ButterworthSpec::bandpass(2, 20e3, 2e3), fs),
                    Catch::Contains("low_hz = 20000 Hz must be below high_hz = 2000 Hz"));
  CHECK_THROWS_WITH(design_butterworth(ButterworthSpec::bandpass(2, 2e3, 300e3), fs),
                    Catch::Contains("bandpass high_hz = 300000 Hz"));
  CHECK_THROWS_WITH(design_butterworth(ButterworthSpec::lowpass(2, 1e3), 0.0),
                    Catch::Contains("sampling rate must be finite and > 0, got 0 Hz"));
}
