#include <catch2/catch.hpp>

#include "benderlab/models/retention_fit.hpp"

#include <cmath>
#include <vector>

using namespace benderlab::models;
using Catch::Contains;

namespace {

// Synthetic test of thesis §2.3.1: the Table 2.3 curves with theta_0 = 0.96 x 0.33 (the
// back-calculated Sr 0.96 at the start of the cycle) and a stated theta_R = 0.03, a drying path
// lowering the reservoir to 1 m below the top of the specimen in 5 cm steps, then a wetting path
// raising it back to 5 cm above the top.
constexpr double theta_r = 0.03;
constexpr double theta_0 = 0.96 * 0.33;
constexpr double end_of_drying_m = 1.0;

const Specimen specimen;
const RetentionModel truth = thesis_table_2_3(theta_r, theta_0);
const WettingStart start{end_of_drying_m, 4};

// Deterministic relative noise of amplitude `relative` (0: exact data).
double noisy(double volume, std::size_t i, double relative) {
  return volume * (1.0 + relative * std::sin(2.4 * static_cast<double>(i) + 1.0));
}

std::vector<WaterVolumeMeasurement> drying_path(const RetentionModel& model, double relative_noise,
                                                double deepest_m = end_of_drying_m) {
  std::vector<WaterVolumeMeasurement> data;
  for (std::size_t i = 0; i <= 20; ++i) {
    const double height = deepest_m * static_cast<double>(i) / 20.0;
    data.push_back(
        {height, noisy(drying_water_volume_m3(specimen, model, height), i, relative_noise)});
  }
  return data;
}

std::vector<WaterVolumeMeasurement> wetting_path(double relative_noise) {
  std::vector<WaterVolumeMeasurement> data;
  for (std::size_t i = 1; i <= 21; ++i) {
    const double height = end_of_drying_m - 0.05 * static_cast<double>(i);
    data.push_back({height, noisy(wetting_water_volume_m3(specimen, truth, start, height), i,
                                  relative_noise)});
  }
  return data;
}

// The true drying curve, held while the wetting parameters are fitted.
DryingFit true_drying() {
  return {{truth.drying.alpha_per_pa, 0.0}, {truth.drying.n, 0.0}, {theta_r, 0.0}, theta_0, {}};
}

void check_within(const Estimate& estimate, double expected, double standard_errors) {
  CAPTURE(estimate.value, estimate.standard_error, expected);
  CHECK(estimate.standard_error > 0.0);
  CHECK(std::abs(estimate.value - expected) < standard_errors * estimate.standard_error);
}

} // namespace

TEST_CASE("noise-free drying volumes of Table 2.3 are fitted back to 1e-6", "[retention_fit]") {
  const DryingFit fit = fit_main_drying(specimen, theta_0, drying_path(truth, 0.0));
  CHECK(fit.alpha_per_pa.value == Approx(0.25e-3).epsilon(1e-6));
  CHECK(fit.n.value == Approx(4.0).epsilon(1e-6));
  CHECK(fit.theta_residual.value == Approx(theta_r).epsilon(1e-6));
  CHECK(fit.theta_saturated == theta_0);
  CHECK(fit.quality.points == 21);
  CHECK(fit.quality.parameters == 3);
  CHECK(fit.quality.residual_rms_m3 < 1e-12 * pore_volume_m3(specimen));
}

TEST_CASE("noise-free drying fit with theta_R held recovers alpha_d and n_d", "[retention_fit]") {
  DryingFitOptions options;
  options.fixed_theta_residual = theta_r;
  const DryingFit fit = fit_main_drying(specimen, theta_0, drying_path(truth, 0.0), options);
  CHECK(fit.alpha_per_pa.value == Approx(0.25e-3).epsilon(1e-6));
  CHECK(fit.n.value == Approx(4.0).epsilon(1e-6));
  CHECK(fit.theta_residual.value == theta_r);
  CHECK(fit.theta_residual.standard_error == 0.0);
  CHECK(fit.quality.parameters == 2);
}

// Not tuned to Table 2.3: a wider, silt-like drying curve over a deeper reservoir range.
TEST_CASE("noise-free drying fit recovers a wide non-integer-n curve", "[retention_fit]") {
  RetentionModel wide = truth;
  wide.drying = {0.08e-3, 1.7};
  wide.theta_residual = 0.05;
  const DryingFit fit = fit_main_drying(specimen, theta_0, drying_path(wide, 0.0, 4.0));
  CHECK(fit.alpha_per_pa.value == Approx(0.08e-3).epsilon(1e-6));
  CHECK(fit.n.value == Approx(1.7).epsilon(1e-6));
  CHECK(fit.theta_residual.value == Approx(0.05).epsilon(1e-6));
}

TEST_CASE("noise-free wetting volumes on 4 scanning slices are fitted back to 1e-6",
          "[retention_fit]") {
  const WettingFit fit = fit_main_wetting(specimen, true_drying(), start, wetting_path(0.0));
  CHECK(fit.alpha_per_pa.value == Approx(0.12e-3).epsilon(1e-6));
  CHECK(fit.n.value == Approx(5.98).epsilon(1e-6));
  CHECK(fit.wetting_shift_pa.value == Approx(-6850.0).epsilon(1e-6));
  CHECK(fit.quality.points == 21);
  CHECK(fit.quality.parameters == 3);
  const RetentionModel model = retention_model(true_drying(), fit);
  CHECK(model.wetting_shift_pa == fit.wetting_shift_pa.value);
  CHECK(model.theta_saturated == theta_0);
}

// 0.2 % deterministic noise on every volume: the estimates stay within 3 standard errors of the
// truth, and the residual RMS is of the size of the noise (RMS of 0.2 % sin = 0.14 %).
TEST_CASE("noisy drying and wetting fits are within 3 standard errors of Table 2.3",
          "[retention_fit]") {
  const double noise = 2e-3;
  const std::vector<WaterVolumeMeasurement> drying = drying_path(truth, noise);
  const DryingFit dry = fit_main_drying(specimen, theta_0, drying);
  check_within(dry.alpha_per_pa, 0.25e-3, 3.0);
  check_within(dry.n, 4.0, 3.0);
  check_within(dry.theta_residual, theta_r, 3.0);
  const double typical_volume = drying[10].water_volume_m3;
  CHECK(dry.quality.residual_rms_m3 > 0.3 * noise * typical_volume);
  CHECK(dry.quality.residual_rms_m3 < 2.0 * noise * typical_volume);

  const WettingFit wet = fit_main_wetting(specimen, true_drying(), start, wetting_path(noise));
  check_within(wet.alpha_per_pa, 0.12e-3, 3.0);
  check_within(wet.n, 5.98, 3.0);
  check_within(wet.wetting_shift_pa, -6850.0, 3.0);
}

TEST_CASE("standard errors are NaN when there are as many points as parameters",
          "[retention_fit]") {
  std::vector<WaterVolumeMeasurement> three = drying_path(truth, 0.0);
  three = {three[4], three[8], three[14]};
  const DryingFit fit = fit_main_drying(specimen, theta_0, three);
  CHECK(std::isnan(fit.n.standard_error));
  CHECK(fit.quality.points == 3);
}

TEST_CASE("retention fits reject too few points and bad input", "[retention_fit]") {
  const std::vector<WaterVolumeMeasurement> drying = drying_path(truth, 0.0);
  const std::vector<WaterVolumeMeasurement> two{drying[3], drying[9]};
  CHECK_THROWS_WITH(
      fit_main_drying(specimen, theta_0, two),
      Contains("2 measurements cannot determine 3 parameters (alpha_d, n_d, theta_R)"));
  CHECK_THROWS_WITH(fit_main_wetting(specimen, true_drying(), start, two),
                    Contains("eq. 2.4-2.6") && Contains("2 measurements cannot determine 3"));
  CHECK_THROWS_WITH(fit_main_drying(specimen, 0.4, drying), Contains("theta_0 = 0.4"));
  std::vector<WaterVolumeMeasurement> negative = drying;
  negative[5].water_volume_m3 = -1e-5;
  CHECK_THROWS_WITH(fit_main_drying(specimen, theta_0, negative),
                    Contains("water volume -1e-05 m3"));
  // A wetting measurement with the reservoir lower than at the end of drying.
  CHECK_THROWS_WITH(fit_main_wetting(specimen, true_drying(), {0.5, 4}, wetting_path(0.0)),
                    Contains("exceeds the end-of-drying reservoir height 0.5 m"));
}
