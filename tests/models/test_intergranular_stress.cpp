#include <catch2/catch.hpp>

#include "benderlab/models/intergranular_stress.hpp"

#include <stdexcept>

using namespace benderlab::models;

namespace {
const MeniscusRegion menisci{0.1, 22.7e3}; // Srm 0.1, sigma_i^m of thesis Table 2.4
constexpr double net_stress = 10e3;        // the thesis' cell pressure
} // namespace

// At Sr = 1 eq. 2.9 must reduce to the saturated effective stress sigma - u_w = sigma + s,
// including positive pore pressures (s < 0) below a hanging water column's level.
TEST_CASE("intergranular stress at saturation is the net stress plus suction", "[intergranular]") {
  for (double s : {-1.22e3, 0.0, 5e3, 40e3})
    CHECK(intergranular_stress(menisci, net_stress, s, 1.0) ==
          Approx(net_stress + s).epsilon(1e-15));
}

// Eq. 2.32: at Sr = Srm only the menisci act, whatever the suction.
TEST_CASE("intergranular stress at residual saturation ignores suction", "[intergranular]") {
  for (double s : {1e3, 20e3, 500e3})
    CHECK(intergranular_stress(menisci, net_stress, s, 0.1) ==
          Approx(net_stress + 22.7e3).epsilon(1e-15));
}

// Halfway between Srm and 1 the bulk water and the menisci weigh equally.
TEST_CASE("intergranular stress halfway is the mean of bulk and meniscus stresses",
          "[intergranular]") {
  const double s = 8e3;
  CHECK(bulk_water_fraction(menisci, 0.55) == Approx(0.5).epsilon(1e-15));
  CHECK(intergranular_stress(menisci, net_stress, s, 0.55) ==
        Approx(net_stress + 0.5 * (s + 22.7e3)).epsilon(1e-15));
}

TEST_CASE("intergranular stress rejects Sr outside Srm to 1 naming eq. 2.9", "[intergranular]") {
  CHECK_THROWS_AS(intergranular_stress(menisci, net_stress, 1e3, 0.05), std::invalid_argument);
  CHECK_THROWS_WITH(intergranular_stress(menisci, net_stress, 1e3, 0.05),
                    Catch::Contains("eq. 2.9") && Catch::Contains("Sr = 0.05"));
  CHECK_THROWS_WITH(intergranular_stress(menisci, net_stress, 1e3, 1.2),
                    Catch::Contains("eq. 2.9") && Catch::Contains("Sr = 1.2"));
  CHECK_THROWS_WITH(bulk_water_fraction({1.0, 0.0}, 1.0), Catch::Contains("Srm = 1"));
  CHECK_THROWS_WITH(intergranular_stress({0.1, -5.0}, net_stress, 1e3, 0.5),
                    Catch::Contains("sigma_i^m = -5"));
}
