#include <catch2/catch.hpp>

#include "benderlab/models/water_retention.hpp"

#include <cmath>
#include <limits>

using namespace benderlab::models;
using Catch::Contains;

namespace {

// Thesis Table 2.3 with the water contents of the test specimen: theta_0 = 0.96 x 0.33 (the
// degree of saturation 0.96 back-calculated at the start of the drying-wetting cycle, §2.3.1)
// and a residual water content of 0.03 (the thesis does not print theta_R).
constexpr double theta_r = 0.03;
constexpr double theta_0 = 0.96 * 0.33;

RetentionModel table_2_3() { return thesis_table_2_3(theta_r, theta_0); }

} // namespace

TEST_CASE("thesis Table 2.3 is converted from 1/kPa and kPa to SI", "[retention]") {
  const RetentionModel model = table_2_3();
  CHECK(model.drying.alpha_per_pa == Approx(0.25e-3).epsilon(1e-15));
  CHECK(model.drying.n == 4.0);
  CHECK(model.wetting.alpha_per_pa == Approx(0.12e-3).epsilon(1e-15));
  CHECK(model.wetting.n == 5.98);
  CHECK(model.wetting_shift_pa == Approx(-6850.0).epsilon(1e-15));
  CHECK(model.theta_residual == theta_r);
  CHECK(model.theta_saturated == theta_0);
}

// Where alpha x = 1 the van Genuchten term is 2^-m exactly (eq. 2.3, 2.4 with m = 1 - 1/n).
TEST_CASE("main drying and wetting curves equal 2^-m where alpha x is 1", "[retention]") {
  const RetentionModel model = table_2_3();
  const double drying_se = std::pow(2.0, -(1.0 - 1.0 / 4.0));
  CHECK(main_drying_theta(model, 4000.0) ==
        Approx(theta_r + (theta_0 - theta_r) * drying_se).epsilon(1e-14));
  const double wetting_se = std::pow(2.0, -(1.0 - 1.0 / 5.98));
  CHECK(main_wetting_theta(model, -6850.0 + 1.0 / 0.12e-3) ==
        Approx(theta_r + (theta_0 - theta_r) * wetting_se).epsilon(1e-14));
}

TEST_CASE("retention curves reach theta_0 at s <= 0 or s* and theta_R at large suction",
          "[retention]") {
  const RetentionModel model = table_2_3();
  CHECK(main_drying_theta(model, 0.0) == theta_0);
  CHECK(main_drying_theta(model, -5000.0) == theta_0);
  CHECK(main_drying_theta(model, 1e-6) == Approx(theta_0).epsilon(1e-15));
  CHECK(main_wetting_theta(model, -6850.0) == theta_0);
  CHECK(main_wetting_theta(model, -6850.0 + 1e-6) == Approx(theta_0).epsilon(1e-15));
  // (alpha s)^n ~ 1e21 at 1 GPa: theta - theta_R ~ theta_0 x 1e-16.
  CHECK(main_drying_theta(model, 1e9) == Approx(theta_r).epsilon(1e-12));
  CHECK(main_wetting_theta(model, 1e9) == Approx(theta_r).epsilon(1e-12));
  const double reversal = 8000.0;
  CHECK(scanning_wetting_theta(model, reversal, -6850.0) == Approx(theta_0).epsilon(1e-15));
  CHECK(scanning_wetting_theta(model, reversal, 1e9) ==
        Approx(scanning_residual_theta(model, reversal)).epsilon(1e-12));
}

// The condition eq. 2.6 is derived from: each scanning curve leaves the main drying curve at its
// reversal suction (thesis §2.3.1, Figure 2.5c).
TEST_CASE("scanning wetting curve meets the main drying curve at its reversal suction",
          "[retention]") {
  const RetentionModel model = table_2_3();
  for (double reversal : {-3000.0, 0.0, 500.0, 2000.0, 4000.0, 8000.0, 15000.0, 40000.0}) {
    CAPTURE(reversal);
    CHECK(std::abs(scanning_wetting_theta(model, reversal, reversal) -
                   main_drying_theta(model, reversal)) < 1e-12);
  }
}

// A point that never desaturated (reversal at s <= 0) has nothing to re-wet: theta stays theta_0.
TEST_CASE("a scanning curve reversing at non-positive suction stays at theta_0", "[retention]") {
  const RetentionModel model = table_2_3();
  CHECK(scanning_residual_theta(model, 0.0) == Approx(theta_0).epsilon(1e-14));
  CHECK(scanning_wetting_theta(model, -1000.0, -4000.0) == Approx(theta_0).epsilon(1e-14));
}

// With the main drying curve above the main wetting curve at the reversal (true for Table 2.3),
// eq. 2.5 lies between the main wetting curve and theta_0 and rises as suction falls.
TEST_CASE("scanning curves of Table 2.3 rise monotonically above the main wetting curve",
          "[retention]") {
  const RetentionModel model = table_2_3();
  for (double reversal : {3000.0, 6000.0, 10000.0}) {
    REQUIRE(main_drying_theta(model, reversal) > main_wetting_theta(model, reversal));
    double previous = 0.0;
    for (double s = reversal; s >= -6850.0; s -= 250.0) {
      const double theta = scanning_wetting_theta(model, reversal, s);
      CHECK(theta >= main_wetting_theta(model, s));
      CHECK(theta <= theta_0);
      CHECK(theta > previous);
      previous = theta;
    }
  }
}

TEST_CASE("degree of saturation is theta over porosity", "[retention]") {
  CHECK(degree_of_saturation(theta_0, 0.33) == Approx(0.96).epsilon(1e-15));
  CHECK(degree_of_saturation(0.0, 0.33) == 0.0);
  CHECK_THROWS_WITH(degree_of_saturation(0.34, 0.33), Contains("theta = 0.34"));
  CHECK_THROWS_WITH(degree_of_saturation(0.1, 1.2), Contains("porosity 1.2"));
}

TEST_CASE("retention functions reject parameters outside eq. 2.3-2.6", "[retention]") {
  RetentionModel model = table_2_3();
  model.drying.n = 1.0;
  CHECK_THROWS_WITH(main_drying_theta(model, 1000.0), Contains("eq. 2.3") && Contains("n_d = 1"));
  model = table_2_3();
  model.drying.alpha_per_pa = -1e-3;
  CHECK_THROWS_WITH(main_drying_theta(model, 1000.0), Contains("alpha_d = -0.001"));
  model = table_2_3();
  model.wetting.n = 0.5;
  CHECK_THROWS_WITH(main_wetting_theta(model, 1000.0),
                    Contains("eq. 2.4") && Contains("n_w = 0.5"));
  model = table_2_3();
  model.wetting_shift_pa = 100.0;
  CHECK_THROWS_WITH(main_wetting_theta(model, 1000.0), Contains("s* = 100 Pa"));
  model = table_2_3();
  model.theta_residual = theta_0;
  CHECK_THROWS_WITH(main_drying_theta(model, 1000.0), Contains("theta_R = 0.3168"));
  model.theta_residual = -0.01;
  CHECK_THROWS_WITH(main_drying_theta(model, 1000.0), Contains("0 <= theta_R < theta_0"));
  CHECK_THROWS_WITH(thesis_table_2_3(0.4, 0.3), Contains("Table 2.3"));
}

TEST_CASE("wetting curves reject suctions below s* and NaN suctions", "[retention]") {
  const RetentionModel model = table_2_3();
  CHECK_THROWS_WITH(main_wetting_theta(model, -7000.0),
                    Contains("eq. 2.4") && Contains("suction -7000 Pa is below s* = -6850 Pa"));
  CHECK_THROWS_WITH(scanning_wetting_theta(model, 5000.0, -7000.0), Contains("eq. 2.5"));
  CHECK_THROWS_WITH(scanning_residual_theta(model, -8000.0),
                    Contains("eq. 2.6") && Contains("reversal suction -8000 Pa"));
  CHECK_THROWS_WITH(scanning_residual_theta(model, -6850.0), Contains("equals s*"));
  CHECK_THROWS_WITH(main_drying_theta(model, std::numeric_limits<double>::quiet_NaN()),
                    Contains("must be finite"));
}
