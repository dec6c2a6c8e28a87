#include <catch2/catch.hpp>

#include "benderlab/models/specimen_water.hpp"

#include <cmath>
#include <numbers>

using namespace benderlab::models;
using Catch::Contains;

namespace {

constexpr double theta_r = 0.03;
constexpr double theta_0 = 0.96 * 0.33;       // Sr 0.96 at the start of the cycle (thesis §2.3.1)
constexpr double unit_weight = 1000.0 * 9.81; // rho_w g, N/m3

// A retention model whose curves have n = 2, m = 1/2, so that
// integral of [1 + (alpha x)^2]^-1/2 dx = asinh(alpha x) / alpha in closed form.
RetentionModel square_root_model(double alpha_drying_per_pa, double alpha_wetting_per_pa) {
  RetentionModel model = thesis_table_2_3(theta_r, theta_0);
  model.drying = {alpha_drying_per_pa, 2.0};
  model.wetting = {alpha_wetting_per_pa, 2.0};
  return model;
}

// Integral over suction [s_lo, s_hi] of theta_R' + (theta_0 - theta_R') / sqrt(1 + (alpha (s -
// shift))^2).
double square_root_suction_integral(double residual, double alpha, double shift, double s_lo,
                                    double s_hi) {
  return residual * (s_hi - s_lo) +
         (theta_0 - residual) *
             (std::asinh(alpha * (s_hi - shift)) - std::asinh(alpha * (s_lo - shift))) / alpha;
}

} // namespace

// Thesis §2.3.1: "a difference in suction of 1.22 kPa exists between the top and the bottom".
TEST_CASE("hydrostatic suction differs by 1.226 kPa over the 12.5 cm specimen",
          "[specimen_water]") {
  const Specimen specimen;
  for (double reservoir_height : {-0.1, 0.0, 0.4, 1.0}) {
    const double top = suction_at_height_pa(specimen, reservoir_height, specimen.height_m);
    const double base = suction_at_height_pa(specimen, reservoir_height, 0.0);
    CHECK(top - base == Approx(1226.25).epsilon(1e-13));
    CHECK(top == Approx(unit_weight * reservoir_height).margin(1e-9));
  }
  CHECK(std::abs(suction_at_height_pa(specimen, 0.3, specimen.height_m) -
                 suction_at_height_pa(specimen, 0.3, 0.0) - 1220.0) < 10.0);
}

TEST_CASE("the average suction is the mid-height suction and inverts to the reservoir height",
          "[specimen_water]") {
  const Specimen specimen;
  const double reservoir_height = reservoir_height_for_average_suction_m(specimen, 5000.0);
  CHECK(suction_at_height_pa(specimen, reservoir_height, 0.5 * specimen.height_m) ==
        Approx(5000.0).epsilon(1e-14));
  CHECK(reservoir_height == Approx(5000.0 / unit_weight + 0.0625).epsilon(1e-14));
}

TEST_CASE("specimen geometry of thesis Table 2.1", "[specimen_water]") {
  const Specimen specimen;
  const double volume = std::numbers::pi * 0.05 * 0.05 * 0.125;
  CHECK(total_volume_m3(specimen) == Approx(volume).epsilon(1e-15));
  CHECK(pore_volume_m3(specimen) == Approx(0.33 * volume).epsilon(1e-15));
}

TEST_CASE("water volume of a specimen at constant theta is theta times its volume",
          "[specimen_water]") {
  const Specimen specimen;
  const RetentionModel model = thesis_table_2_3(theta_r, theta_0);
  const double volume = total_volume_m3(specimen);
  // Water level above the top: suction <= 0 everywhere, theta = theta_0 (eq. 2.3).
  CHECK(drying_water_volume_m3(specimen, model, -0.05) == Approx(theta_0 * volume).epsilon(1e-14));
  CHECK(drying_water_volume_m3(specimen, model, 0.0) == Approx(theta_0 * volume).epsilon(1e-14));
  // Reversal with the water level above the top: every slice's scanning curve stays at theta_0.
  const WettingStart start{-0.01, 4};
  CHECK(wetting_water_volume_m3(specimen, model, start, -0.2) ==
        Approx(theta_0 * volume).epsilon(1e-13));
  CHECK(average_degree_of_saturation(specimen, theta_0 * volume) == Approx(0.96).epsilon(1e-14));
}

TEST_CASE("drying water volume integrates eq. 2.3 to 1e-12 against the n = 2 closed form",
          "[specimen_water]") {
  const Specimen specimen;
  const double area = cross_section_area_m2(specimen);
  // A gentle and a steep curve (the latter needs many panels), water level above, inside and
  // below the specimen.
  for (double alpha : {0.25e-3, 20e-3}) {
    const RetentionModel model = square_root_model(alpha, 0.12e-3);
    for (double reservoir_height : {0.05, 0.1249, 0.125, 0.13, 0.6, 1.5}) {
      CAPTURE(alpha, reservoir_height);
      const double water_level = std::max(0.0, specimen.height_m - reservoir_height);
      const double s_lo = std::max(0.0, unit_weight * (reservoir_height - specimen.height_m));
      const double s_hi = unit_weight * reservoir_height;
      const double expected =
          area * (theta_0 * water_level +
                  square_root_suction_integral(theta_r, alpha, 0.0, s_lo, s_hi) / unit_weight);
      CHECK(drying_water_volume_m3(specimen, model, reservoir_height) ==
            Approx(expected).epsilon(1e-12));
    }
  }
}

TEST_CASE(
    "wetting water volume integrates eq. 2.5 slice by slice to 1e-12 against the n = 2 closed form",
    "[specimen_water]") {
  const Specimen specimen;
  const double area = cross_section_area_m2(specimen);
  for (double alpha : {0.12e-3, 20e-3}) {
    const RetentionModel model = square_root_model(0.25e-3, alpha);
    const double shift = model.wetting_shift_pa;
    const auto se = [&](double s) { return 1.0 / std::hypot(1.0, alpha * (s - shift)); };
    for (std::size_t slices : {std::size_t{1}, std::size_t{4}, std::size_t{7}}) {
      const WettingStart start{0.9, slices};
      for (double reservoir_height : {0.9, 0.5, 0.0}) {
        CAPTURE(alpha, slices, reservoir_height);
        const double thickness = specimen.height_m / static_cast<double>(slices);
        double expected = 0.0;
        for (std::size_t k = 0; k < slices; ++k) {
          const double z_lo = static_cast<double>(k) * thickness;
          const double reversal = unit_weight * (0.9 - specimen.height_m + z_lo + 0.5 * thickness);
          // Eq. 2.6 solved by hand for n_d = 2: theta_d = theta_R' (1 - Se) + theta_0 Se.
          const double theta_d =
              theta_r + (theta_0 - theta_r) / std::hypot(1.0, model.drying.alpha_per_pa * reversal);
          const double residual = (theta_d - theta_0 * se(reversal)) / (1.0 - se(reversal));
          const double s_lo = unit_weight * (reservoir_height - specimen.height_m + z_lo);
          expected += square_root_suction_integral(residual, alpha, shift, s_lo,
                                                   s_lo + unit_weight * thickness);
        }
        CHECK(wetting_water_volume_m3(specimen, model, start, reservoir_height) ==
              Approx(area * expected / unit_weight).epsilon(1e-12));
      }
    }
  }
}

// Each slice's scanning curve starts on the main drying curve at the slice's mid-height; between
// mid-heights the slices approximate the drying profile, the better the thinner they are.
TEST_CASE("at the end of drying each slice holds the drying water content at its mid-height",
          "[specimen_water]") {
  const Specimen specimen;
  const RetentionModel model = thesis_table_2_3(theta_r, theta_0);
  const double reversal_height = 0.8;
  const WettingStart start{reversal_height, 4};
  for (double mid_height : {0.015625, 0.046875, 0.078125, 0.109375})
    CHECK(std::abs(wetting_theta_at_height(specimen, model, start, reversal_height, mid_height) -
                   drying_theta_at_height(specimen, model, reversal_height, mid_height)) < 1e-12);
  const double drying = drying_water_volume_m3(specimen, model, reversal_height);
  const double four_slices = wetting_water_volume_m3(specimen, model, start, reversal_height);
  const double fine_slices =
      wetting_water_volume_m3(specimen, model, {reversal_height, 200}, reversal_height);
  CHECK(std::abs(fine_slices - drying) < 1e-6 * drying);
  CHECK(std::abs(fine_slices - drying) < std::abs(four_slices - drying));
}

TEST_CASE("drying water content profile follows eq. 2.3 at the hydrostatic suction",
          "[specimen_water]") {
  const Specimen specimen;
  const RetentionModel model = thesis_table_2_3(theta_r, theta_0);
  for (double z : {0.0, 0.05, 0.125})
    CHECK(drying_theta_at_height(specimen, model, 0.5, z) ==
          main_drying_theta(model, unit_weight * (0.5 - 0.125 + z)));
}

TEST_CASE("specimen water rejects bad specimens heights and wetting positions",
          "[specimen_water]") {
  const RetentionModel model = thesis_table_2_3(theta_r, theta_0);
  const Specimen specimen;
  CHECK_THROWS_WITH(suction_at_height_pa(specimen, 0.5, 0.2), Contains("height above base 0.2 m"));
  CHECK_THROWS_WITH(suction_at_height_pa(Specimen{-0.1}, 0.5, 0.0), Contains("height_m = -0.1"));
  Specimen loose;
  loose.porosity = 0.3;
  CHECK_THROWS_WITH(drying_water_volume_m3(loose, model, 0.5),
                    Contains("theta_0 = 0.3168 exceeds the porosity 0.3"));
  CHECK_THROWS_WITH(
      wetting_water_volume_m3(specimen, model, {0.5, 4}, 0.6),
      Contains("reservoir height 0.6 m exceeds the end-of-drying reservoir height 0.5 m"));
  CHECK_THROWS_WITH(wetting_water_volume_m3(specimen, model, {0.5, 0}, 0.4),
                    Contains("at least 1 slice"));
  CHECK_THROWS_WITH(average_degree_of_saturation(specimen, 1e-3),
                    Contains("water volume 0.001 m3"));
}
