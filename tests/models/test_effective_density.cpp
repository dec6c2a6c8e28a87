#include <catch2/catch.hpp>

#include "benderlab/models/effective_density.hpp"

#include <stdexcept>

using namespace benderlab::models;

// Thesis §4.5: alpha = 1 at zero vertical stress whatever the pore fluid, and for eps = 1 (air)
// at any stress.
TEST_CASE("effective density factor is 1 at zero stress and for air", "[effdensity]") {
  for (double eps : {1.0, 24.0, 80.0, 120.0}) CHECK(effective_density_factor(0.0, eps) == 1.0);
  for (double stress : {15e3, 225e3, 590e3}) CHECK(effective_density_factor(stress, 1.0) == 1.0);
}

// At large stress alpha tends to 1 / (-0.0001789 (eps-1)^2 + 0.0247672 (eps-1) + 1); for water,
// by hand, 1 / (-1.1165149 + 1.9566088 + 1) = 1 / 1.8400939 = 0.5434505 (thesis: alpha ~ 0.5).
// 25^(-5.9) = 6e-9 makes 590 kPa already the limit.
TEST_CASE("effective density factor for water tends to 0.5435 at large stress", "[effdensity]") {
  CHECK(effective_density_factor(590e3, 80.0) == Approx(0.5434505).epsilon(1e-6));
  CHECK(effective_density_factor(590e3, 80.0) == Approx(0.5).margin(0.05));
}

// Eq. 4.11 takes kPa: at 100 kPa, 25^-1 = 0.04, so alpha = 0.04 + 0.96 x 0.5434505 = 0.5617125.
TEST_CASE("effective density factor converts the stress to kPa", "[effdensity]") {
  CHECK(effective_density_factor(100e3, 80.0) == Approx(0.5617125).epsilon(1e-6));
}

// §4.5: alpha decreases with stress at a given eps, and with eps (1, 24, 80) at a given stress.
TEST_CASE("effective density factor falls with stress and with permittivity", "[effdensity]") {
  for (double eps : {24.0, 80.0})
    for (double stress = 0.0; stress < 590e3; stress += 15e3)
      CHECK(effective_density_factor(stress + 15e3, eps) < effective_density_factor(stress, eps));
  for (double stress : {30e3, 225e3, 590e3}) {
    CHECK(effective_density_factor(stress, 24.0) < effective_density_factor(stress, 1.0));
    CHECK(effective_density_factor(stress, 80.0) < effective_density_factor(stress, 24.0));
  }
}

// Eq. 4.9 by hand: 0.5617125 x 1800 kg/m3 x (200 m/s)^2 = 40.44330 MPa.
TEST_CASE("corrected G0 is alpha times bulk density times Vs squared", "[effdensity]") {
  CHECK(corrected_g0_pa(1800.0, 200.0, 100e3, 80.0) == Approx(40.44330e6).epsilon(1e-6));
  CHECK(corrected_g0_pa(1800.0, 200.0, 100e3, 1.0) ==
        Approx(1800.0 * 200.0 * 200.0).epsilon(1e-15));
}

TEST_CASE("effective density factor rejects values outside eq. 4.11", "[effdensity]") {
  CHECK_THROWS_AS(effective_density_factor(-1.0, 80.0), std::invalid_argument);
  CHECK_THROWS_WITH(effective_density_factor(-1.0, 80.0),
                    Catch::Contains("eq. 4.11") && Catch::Contains("-1 Pa"));
  CHECK_THROWS_WITH(effective_density_factor(1e5, 0.5), Catch::Contains("permittivity 0.5"));
  CHECK_THROWS_WITH(effective_density_factor(1e5, 200.0), Catch::Contains("denominator"));
  CHECK_THROWS_WITH(corrected_g0_pa(-1.0, 200.0, 1e5, 80.0), Catch::Contains("eq. 4.9"));
}
