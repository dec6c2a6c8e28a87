#include <catch2/catch.hpp>

#include "benderlab/models/regular_packing.hpp"

#include <cmath>

using namespace benderlab::models;

// Thesis Table 2.4: kn0 = 99503.6 kN/m^1.5 (SC) and 40084.5 kN/m^1.5 (BCC) from the same G0_sat
// and cell pressure 10 kPa. Their ratio depends only on the packing constants, so it must hold
// for any G0_sat and radius.
TEST_CASE("kn0 calibrated at saturation: SC/BCC ratio of thesis Table 2.4", "[packing]") {
  const double cell_pressure = 10e3;
  for (double g0_sat : {50e6, 180e6}) {
    for (double r : {0.1e-3, 0.25e-3}) {
      const double ratio = calibrate_kn0(Packing::simple_cubic, r, g0_sat, cell_pressure) /
                           calibrate_kn0(Packing::body_centred_cubic, r, g0_sat, cell_pressure);
      CHECK(ratio == Approx(99503.6 / 40084.5).epsilon(1e-5));
    }
  }
}

// Closed forms printed in the thesis (eq. 2.30 and 2.31) against the general inversion.
TEST_CASE("kn0 calibration agrees with the thesis' closed forms 2.30 and 2.31", "[packing]") {
  const double r = 0.15e-3, g0 = 120e6, s_cp = 10e3;
  const double sc = std::pow(14.0 / 3.0 * r * g0 / std::cbrt(2.0 * r * r * s_cp), 1.5);
  const double bcc = std::pow(28.0 / (11.0 * std::sqrt(3.0)) * r * g0 /
                                  std::cbrt(2.0 / (3.0 * std::sqrt(3.0)) * r * r * s_cp),
                              1.5);
  CHECK(calibrate_kn0(Packing::simple_cubic, r, g0, s_cp) == Approx(sc).epsilon(1e-12));
  CHECK(calibrate_kn0(Packing::body_centred_cubic, r, g0, s_cp) == Approx(bcc).epsilon(1e-12));
}

// Table 2.4: the meniscus stress is 22.7 kPa for both packings. With G0 proportional to
// sigma_i^(1/3), that is G0_res/G0_sat = ((22.7 + 10)/10)^(1/3).
TEST_CASE("meniscus stress at residual saturation is 22.7 kPa for SC and BCC", "[packing]") {
  const double r = 0.2e-3, s_cp = 10e3, g0_sat = 150e6;
  const double g0_res = g0_sat * std::cbrt((22.7e3 + s_cp) / s_cp);
  for (Packing p : {Packing::simple_cubic, Packing::body_centred_cubic}) {
    const double kn0 = calibrate_kn0(p, r, g0_sat, s_cp);
    CHECK(packing_g0(p, r, kn0, s_cp) == Approx(g0_sat).epsilon(1e-12));
    CHECK(calibrate_meniscus_stress(p, r, kn0, g0_res, s_cp) == Approx(22.7e3).epsilon(1e-9));
  }
}
