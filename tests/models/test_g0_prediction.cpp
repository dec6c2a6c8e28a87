#include <catch2/catch.hpp>

#include "benderlab/models/g0_prediction.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>

using namespace benderlab::models;

namespace {

// The thesis specimen (Table 2.1, porosity 0.33, height 12.5 cm) on the curves of Table 2.3,
// calibrated so that sigma_i^m is Table 2.4's 22.7 kPa under the 10 kPa cell pressure: with
// G0 proportional to sigma_i^(1/3), G0_res = G0_sat ((22.7 + 10) / 10)^(1/3).
constexpr double cell_pressure = 10e3;
constexpr double g0_sat = 150e6;
const double g0_res = g0_sat * std::cbrt((22.7e3 + cell_pressure) / cell_pressure);

UnsaturatedSoil thesis_soil() {
  return {thesis_table_2_3(0.033, 0.33), 0.33,
          calibrate_microscale_g0(Packing::simple_cubic, 0.2e-3, g0_sat, g0_res, cell_pressure)};
}

ReservoirSchedule drying_then_wetting() {
  ReservoirSchedule schedule;
  for (int i = 0; i <= 10; ++i) schedule.drying_heights_m.push_back(0.1 * i);
  for (int i = 10; i >= 0; --i) schedule.wetting_heights_m.push_back(0.1 * i);
  return schedule;
}

} // namespace

// Calibration round trip (eq. 2.29-2.34): saturated G0 at zero suction, and G0_res once drying
// has brought Sr to Srm (at 200 kPa Sr - Srm is below 1e-5 on the Table 2.3 curve).
TEST_CASE("microscale G0 returns G0_sat saturated and G0_res at residual", "[g0prediction]") {
  const UnsaturatedSoil soil = thesis_soil();
  CHECK(soil.g0.meniscus_stress_pa == Approx(22.7e3).epsilon(1e-9));
  CHECK(drying_state(soil, 0.0).g0_pa == Approx(g0_sat).epsilon(1e-12));
  CHECK(drying_state(soil, 0.0).intergranular_stress_pa == Approx(cell_pressure).epsilon(1e-15));
  CHECK(drying_state(soil, 200e3).g0_pa == Approx(g0_res).epsilon(1e-4));
}

// Thesis §2.3.1: "a difference in suction of 1.22 kPa exists between the top and the bottom".
TEST_CASE("G0 bounds use suctions 1.22 kPa apart over the 12.5 cm specimen", "[g0prediction]") {
  const auto steps = predict_g0_bounds(thesis_table_2_3(0.033, 0.33), Specimen{}, thesis_soil().g0,
                                       drying_then_wetting());
  REQUIRE(steps.size() == 22);
  for (const G0BoundsStep& step : steps) {
    CHECK(step.top.suction_pa - step.bottom.suction_pa == Approx(1.22e3).margin(10.0));
    CHECK(step.top.suction_pa == Approx(1000.0 * 9.81 * step.reservoir_height_m).margin(1e-9));
  }
}

// With the water level at the specimen top, the top is at zero suction (G0_sat) and the bottom
// under +1.226 kPa of pore pressure, saturated: sigma_i = sigma - u_w and G0 ~ sigma_i^(1/3).
TEST_CASE("G0 bounds with the reservoir level with the specimen top", "[g0prediction]") {
  const auto steps =
      predict_g0_bounds(thesis_table_2_3(0.033, 0.33), Specimen{}, thesis_soil().g0, {{0.0}, {}});
  REQUIRE(steps.size() == 1);
  const double pore_pressure = 1000.0 * 9.81 * 0.125;
  CHECK(steps[0].top.g0_pa == Approx(g0_sat).epsilon(1e-12));
  CHECK(steps[0].bottom.degree_of_saturation == 1.0);
  CHECK(steps[0].bottom.g0_pa ==
        Approx(g0_sat * std::cbrt((cell_pressure - pore_pressure) / cell_pressure)).epsilon(1e-12));
}

// Eq. 2.6: each scanning curve leaves the main drying curve at its reversal suction, so the
// first wetting step at the last drying height repeats the last drying state.
TEST_CASE("G0 bounds are continuous at the drying to wetting reversal", "[g0prediction]") {
  const auto steps = predict_g0_bounds(thesis_table_2_3(0.033, 0.33), Specimen{}, thesis_soil().g0,
                                       drying_then_wetting());
  const G0BoundsStep& last_drying = steps[10];
  const G0BoundsStep& first_wetting = steps[11];
  REQUIRE(last_drying.path == HydraulicPath::drying);
  REQUIRE(first_wetting.path == HydraulicPath::wetting);
  CHECK(first_wetting.bottom.g0_pa == Approx(last_drying.bottom.g0_pa).epsilon(1e-12));
  CHECK(first_wetting.top.g0_pa == Approx(last_drying.top.g0_pa).epsilon(1e-12));
  CHECK(first_wetting.top.degree_of_saturation ==
        Approx(last_drying.top.degree_of_saturation).epsilon(1e-12));
}

// Figure 2.13a: the thesis sand is stiffer on wetting than on drying at the same reservoir
// height, for both bounds, and (G0 rising with suction below sigma_i^m) bottom <= top.
TEST_CASE("G0 bounds of the thesis specimen are stiffer on wetting", "[g0prediction]") {
  const auto steps = predict_g0_bounds(thesis_table_2_3(0.033, 0.33), Specimen{}, thesis_soil().g0,
                                       drying_then_wetting());
  for (std::size_t k = 12; k < steps.size(); ++k) { // wetting heights below the reversal
    const G0BoundsStep& wetting = steps[k];
    const G0BoundsStep& drying = steps[21 - k];
    REQUIRE(drying.reservoir_height_m == Approx(wetting.reservoir_height_m));
    CHECK(wetting.bottom.g0_pa > drying.bottom.g0_pa);
    CHECK(wetting.top.g0_pa > drying.top.g0_pa);
    CHECK(wetting.top.degree_of_saturation < drying.top.degree_of_saturation);
  }
  for (const G0BoundsStep& step : steps) CHECK(step.bottom.g0_pa <= step.top.g0_pa);
}

TEST_CASE("hysteresis loop spans zero to the reversal suction and closes there", "[g0prediction]") {
  const UnsaturatedSoil soil = thesis_soil();
  const auto loop = hysteresis_loop(soil, 20e3, 8);
  REQUIRE(loop.size() == 9);
  CHECK(loop.front().suction_pa == 0.0);
  CHECK(loop.back().suction_pa == 20e3);
  CHECK(loop.front().drying.g0_pa == Approx(g0_sat).epsilon(1e-12));
  CHECK(loop.back().wetting.g0_pa == Approx(loop.back().drying.g0_pa).epsilon(1e-12));
}

TEST_CASE("G0 prediction rejects schedules that are not one drying then one wetting",
          "[g0prediction]") {
  const RetentionModel retention = thesis_table_2_3(0.033, 0.33);
  const MicroscaleG0Model g0 = thesis_soil().g0;
  CHECK_THROWS_WITH(predict_g0_bounds(retention, Specimen{}, g0, {{0.2, 0.1}, {}}),
                    Catch::Contains("0.1 m after 0.2 m"));
  CHECK_THROWS_WITH(predict_g0_bounds(retention, Specimen{}, g0, {{0.2}, {0.3}}),
                    Catch::Contains("0.3 m after 0.2 m"));
  CHECK_THROWS_WITH(predict_g0_bounds(retention, Specimen{}, g0, {{}, {0.1}}),
                    Catch::Contains("needs a drying path"));
  CHECK_THROWS_WITH(wetting_state(thesis_soil(), 5e3, 6e3),
                    Catch::Contains("eq. 2.5") && Catch::Contains("exceeds the reversal"));
}

TEST_CASE("G0 calibration rejects G0_res below G0_sat naming eq. 2.32", "[g0prediction]") {
  CHECK_THROWS_AS(calibrate_microscale_g0(Packing::simple_cubic, 0.2e-3, 150e6, 140e6, 10e3),
                  std::invalid_argument);
  CHECK_THROWS_WITH(calibrate_microscale_g0(Packing::simple_cubic, 0.2e-3, 150e6, 140e6, 10e3),
                    Catch::Contains("eq. 2.32") && Catch::Contains("1.4e+08"));
}
