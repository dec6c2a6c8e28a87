#include <catch2/catch.hpp>

#include "benderlab/models/hardin_black.hpp"

#include <stdexcept>

using namespace benderlab::models;

// By hand in the original psi units: e = 0.8, sigma' = 14.5 psi, OCR = 1:
//   1230 x (2.97 - 0.8)^2 / 1.8 x sqrt(14.5) = 1230 x 4.7089 / 1.8 x 3.807887 = 12252.82 psi.
TEST_CASE("Hardin and Black in SI matches a hand-computed value in psi", "[hardinblack]") {
  const HardinBlackState state{0.8, 14.5 * pascals_per_psi, 1.0, 0.3};
  CHECK(hardin_black_g0_pa(state) / pascals_per_psi == Approx(12252.82).epsilon(1e-6));
  CHECK(pascals_per_psi == Approx(4.4482216152605 / (0.0254 * 0.0254)).epsilon(1e-13));
}

TEST_CASE("Hardin and Black scales with the square root of stress and OCR to the k",
          "[hardinblack]") {
  const HardinBlackState base{1.2, 100e3, 1.0, 0.5};
  HardinBlackState stressed = base;
  stressed.effective_stress_pa = 400e3;
  CHECK(hardin_black_g0_pa(stressed) == Approx(2.0 * hardin_black_g0_pa(base)).epsilon(1e-14));
  HardinBlackState overconsolidated = base;
  overconsolidated.overconsolidation_ratio = 4.0;
  CHECK(hardin_black_g0_pa(overconsolidated) ==
        Approx(2.0 * hardin_black_g0_pa(base)).epsilon(1e-14));
  CHECK(hardin_black_g0_pa({1.2, 0.0, 1.0, 0.0}) == 0.0);
}

TEST_CASE("Hardin and Black rejects states outside eq. 4.7", "[hardinblack]") {
  CHECK_THROWS_AS(hardin_black_g0_pa({3.1, 100e3, 1.0, 0.0}), std::invalid_argument);
  CHECK_THROWS_WITH(hardin_black_g0_pa({3.1, 100e3, 1.0, 0.0}),
                    Catch::Contains("eq. 4.7") && Catch::Contains("e = 3.1"));
  CHECK_THROWS_WITH(hardin_black_g0_pa({1.0, -5.0, 1.0, 0.0}), Catch::Contains("-5 Pa"));
  CHECK_THROWS_WITH(hardin_black_g0_pa({1.0, 1e5, 0.5, 0.0}), Catch::Contains("OCR = 0.5"));
  CHECK_THROWS_WITH(hardin_black_g0_pa({1.0, 1e5, 2.0, 0.7}), Catch::Contains("k = 0.7"));
}
