#include <catch2/catch.hpp>

#include "benderlab/models/fisher_meniscus.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace benderlab::models;

namespace {
const SpherePair pair{0.072, 0.1e-3}; // thesis §2.4: T = 0.072 N/m, r = 0.1 mm
double degrees(double deg) { return deg * std::numbers::pi / 180.0; }
} // namespace

// Eq. 2.11 exactly as printed, to check the rearranged form used by the library.
TEST_CASE("Fisher suction agrees with eq. 2.11 as printed", "[fisher]") {
  for (double deg : {22.0, 30.0, 45.0, 50.0}) {
    const double t = degrees(deg), T = 0.072, r = 0.1e-3;
    const double printed = T * (1.0 / (r * (1.0 / std::cos(t) - 1.0)) -
                                1.0 / (r * (1.0 + std::tan(t) - 1.0 / std::cos(t))));
    CHECK(fisher_suction_pa(pair, t) == Approx(printed).epsilon(1e-11));
  }
}

// The thesis: 53 deg "roughly corresponds to zero suction". Exactly zero is at 2 atan(1/2) =
// 53.13 deg, where tan(t/2) = 1/2 and eq. 2.10 gives sigma_i^m = 2T / (1.5 r) = 960 Pa.
TEST_CASE("Fisher meniscus at zero suction: 53.13 deg and 4T over 3r", "[fisher]") {
  const double t0 = zero_suction_filling_angle_rad();
  CHECK(t0 == Approx(degrees(53.130102354)).epsilon(1e-10));
  CHECK(std::abs(fisher_suction_pa(pair, t0)) < 1e-9);
  CHECK(std::abs(fisher_suction_pa(pair, degrees(53.0))) <
        1e-3 * fisher_suction_pa(pair, degrees(22.0)));
  CHECK(fisher_meniscus_stress_pa(pair, t0) == Approx(960.0).epsilon(1e-12));
  CHECK(fisher_meniscus_stress_at_suction_pa(pair, 0.0) == Approx(960.0).epsilon(1e-12));
}

// Figure 2.10b: from 53 to 22 deg the suction rises from about 0 to about 7 kPa while sigma_i^m
// moves by a few hundred pascals, which the thesis calls practically independent of suction.
// Quantified: the change of sigma_i^m is below 5 % of the change of suction. At any suction it
// stays between its zero-suction value 4T/(3r) and its limit 2T/r (t -> 0).
TEST_CASE("Fisher meniscus stress is nearly independent of suction from 53 to 22 deg", "[fisher]") {
  const double s22 = fisher_suction_pa(pair, degrees(22.0));
  CHECK(s22 == Approx(6.96e3).epsilon(0.01));
  const double change = fisher_meniscus_stress_pa(pair, degrees(22.0)) -
                        fisher_meniscus_stress_pa(pair, degrees(53.0));
  CHECK(change > 0.0);
  CHECK(change < 0.05 * (s22 - fisher_suction_pa(pair, degrees(53.0))));
  const double lower = 4.0 * 0.072 / (3.0 * 0.1e-3), upper = 2.0 * 0.072 / 0.1e-3;
  for (double s : {10.0, 1e3, 7e3, 1e5, 1e7, 1e10}) {
    const double sigma = fisher_meniscus_stress_at_suction_pa(pair, s);
    CHECK(sigma > lower);
    CHECK(sigma < upper);
  }
  CHECK(fisher_meniscus_stress_pa(pair, 1e-6) == Approx(upper).epsilon(1e-6));
}

TEST_CASE("Fisher filling angle inverts eq. 2.11", "[fisher]") {
  for (double deg : {0.5, 5.0, 22.0, 37.0, 53.0}) {
    const double t = degrees(deg);
    CHECK(fisher_filling_angle_rad(pair, fisher_suction_pa(pair, t)) == Approx(t).epsilon(1e-10));
  }
}

TEST_CASE("Fisher meniscus rejects negative suction and angles outside 0 to 90 deg", "[fisher]") {
  CHECK_THROWS_AS(fisher_filling_angle_rad(pair, -10.0), std::invalid_argument);
  CHECK_THROWS_WITH(fisher_filling_angle_rad(pair, -10.0),
                    Catch::Contains("eq. 2.11") && Catch::Contains("-10"));
  CHECK_THROWS_WITH(fisher_meniscus_stress_pa(pair, 0.0), Catch::Contains("eq. 2.10"));
  CHECK_THROWS_WITH(fisher_suction_pa(pair, 2.0), Catch::Contains("filling angle 2"));
  CHECK_THROWS_WITH(fisher_suction_pa({0.072, 0.0}, 0.5), Catch::Contains("radius 0"));
}
