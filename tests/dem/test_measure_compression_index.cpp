// Compression and swelling indices from e - log10(sigma) fits on synthetic data.
#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"

#include <cmath>
#include <stdexcept>

using namespace benderlab::dem;

TEST_CASE("e-log(sigma) fit recovers an exact line", "[dem][measurements][fit]") {
  std::vector<double> stress;
  std::vector<double> e;
  for (double s = 1e3; s <= 1.01e6; s *= 1.5) {
    stress.push_back(s);
    e.push_back(2.1 - 0.35 * std::log10(s));
  }
  const LogFit fit = fit_e_log_stress(stress, e, 1e3, 1.1e6);
  CHECK(fit.index == Approx(0.35).epsilon(1e-12));
  CHECK(fit.intercept == Approx(2.1).epsilon(1e-12));
  CHECK(fit.points == stress.size());
}

TEST_CASE("e-log(sigma) fit uses only the points in the stress range", "[dem][measurements][fit]") {
  // Virgin line Cc = 0.5 from 10 to 100 kPa, flatter (0.05) below, steeper (1.0) above; range
  // ends included.
  std::vector<double> stress;
  std::vector<double> e;
  for (int k = 0; k <= 30; ++k) {
    const double s = std::pow(10.0, 3.0 + 0.1 * k); // 1 kPa ... 1 MPa
    const double x = std::log10(s);
    const double below = 1.5 - 0.5 * (x - 4.0);
    e.push_back(x < 4.0 ? 1.5 - 0.05 * (x - 4.0) : (x > 5.0 ? 1.0 - 1.0 * (x - 5.0) : below));
    stress.push_back(s);
  }
  const LogFit fit = fit_e_log_stress(stress, e, 1e4 * (1.0 - 1e-12), 1e5 * (1.0 + 1e-12));
  CHECK(fit.points == 11);
  CHECK(fit.index == Approx(0.5).epsilon(1e-10));
  CHECK(fit.intercept == Approx(1.5 + 0.5 * 4.0).epsilon(1e-10));
}

TEST_CASE("e-log(sigma) fit rejects too few points and bad ranges", "[dem][measurements][fit]") {
  const std::vector<double> stress{1e3, 1e4, 1e5};
  const std::vector<double> e{1.0, 0.9, 0.8};
  CHECK_THROWS_WITH(fit_e_log_stress(stress, e, 5e3, 5e4), Catch::Contains("1 of 3 points"));
  CHECK_THROWS_AS(fit_e_log_stress(stress, {1.0, 0.9}, 1e3, 1e5), std::invalid_argument);
  CHECK_THROWS_AS(fit_e_log_stress(stress, e, 0.0, 1e5), std::invalid_argument);
  CHECK_THROWS_AS(fit_e_log_stress(stress, e, 1e5, 1e3), std::invalid_argument);
  // The same stress twice fixes no slope.
  CHECK_THROWS_AS(fit_e_log_stress({1e4, 1e4}, {1.0, 0.9}, 1e3, 1e5), std::invalid_argument);
}
