#include <catch2/catch.hpp>

#include "benderlab/signal/stiffness.hpp"

#include <vector>

using namespace benderlab::signal;

TEST_CASE("Vs and G0 from a travel time", "[stiffness]") {
  // 0.1 m in 0.5 ms is 200 m/s; a 1,800 kg/m3 soil then has G0 = 72 MPa.
  const double vs = shear_wave_velocity(0.1, 0.5e-3);
  CHECK(vs == Approx(200.0));
  CHECK(small_strain_shear_modulus(1800.0, vs) == Approx(72e6));
  CHECK_THROWS_WITH(shear_wave_velocity(0.1, -1e-3), Catch::Contains("travel time"));
  CHECK_THROWS_WITH(shear_wave_velocity(0.0, 1e-3), Catch::Contains("travel length"));
  CHECK_THROWS_WITH(small_strain_shear_modulus(-1.0, 200.0), Catch::Contains("density"));
}

TEST_CASE("near-field ratio L over lambda", "[stiffness]") {
  // 5 kHz at 200 m/s has a 40 mm wavelength: 0.1 m is 2.5 wavelengths.
  CHECK(travel_length_over_wavelength(0.1, 200.0, 5e3) == Approx(2.5));
}

TEST_CASE("median and repeat spread", "[stiffness]") {
  const std::vector<double> odd{3.0, 1.0, 2.0}, even{4.0, 1.0, 3.0, 2.0};
  CHECK(median(odd) == 2.0);
  CHECK(median(even) == 2.5);
  const std::vector<double> shots{199.0, 200.0, 201.0};
  const RepeatSpread s = repeat_spread(shots);
  CHECK(s.mean == Approx(200.0));
  CHECK(s.spread_percent == Approx(1.0));
  CHECK_THROWS(median(std::vector<double>{}));
}
