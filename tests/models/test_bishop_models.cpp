#include <catch2/catch.hpp>

#include "benderlab/models/bishop_models.hpp"
#include "benderlab/models/g0_prediction.hpp"

#include <cmath>
#include <stdexcept>

using namespace benderlab::models;

namespace {

constexpr double cell_pressure = 10e3;
constexpr double g0_sat = 150e6;

BishopCalibration calibration(double m) {
  return {cell_pressure, g0_sat, 1.5 * g0_sat, 15e3, 0.12, m};
}

} // namespace

TEST_CASE("Bishop stress with chi = S is eq. 2.1", "[bishop]") {
  CHECK(bishop_stress_pa(10e3, 8e3, 0.6, 1.0) == Approx(10e3 + 0.6 * 8e3).epsilon(1e-15));
  CHECK(bishop_stress_pa(10e3, 8e3, 0.6, 2.0) == Approx(10e3 + 0.36 * 8e3).epsilon(1e-15));
}

// Each fit must return the two measurements it was fitted to: G0_sat at (sigma, s = 0, S = 1)
// and G0_res at (sigma, s_res, S_res).
TEST_CASE("Bishop-type models reproduce both calibration points", "[bishop]") {
  for (double m : {0.5, 1.0, 2.0}) {
    const BishopCalibration c = calibration(m);
    const SawangsuriyaModel saw = fit_sawangsuriya(c);
    CHECK(sawangsuriya_g0_pa(saw, cell_pressure, 0.0, 1.0) == Approx(g0_sat).epsilon(1e-12));
    CHECK(sawangsuriya_g0_pa(saw, cell_pressure, 15e3, 0.12) ==
          Approx(1.5 * g0_sat).epsilon(1e-12));
    const OhVanapalliModel oh = fit_oh_vanapalli(c);
    CHECK(oh_vanapalli_g0_pa(oh, 0.0, 1.0) == Approx(g0_sat).epsilon(1e-15));
    CHECK(oh_vanapalli_g0_pa(oh, 15e3, 0.12) == Approx(1.5 * g0_sat).epsilon(1e-12));
  }
}

// Thesis §2.1: at the same suction S is higher on drying than on wetting, so a model whose stress
// grows with S^m s predicts the drying path stiffer. Same soil, same loop, same calibration
// points as the microscale model: the thesis sand (Table 2.3, sigma_i^m 22.7 kPa), dried to
// 20 kPa and wetted back. The microscale model gives the opposite, as measured (Figure 2.13).
TEST_CASE(
    "Bishop-type models are stiffer on drying where the microscale model is stiffer on wetting",
    "[bishop]") {
  const double g0_res = g0_sat * std::cbrt((22.7e3 + cell_pressure) / cell_pressure);
  const UnsaturatedSoil soil{
      thesis_table_2_3(0.033, 0.33), 0.33,
      calibrate_microscale_g0(Packing::simple_cubic, 0.2e-3, g0_sat, g0_res, cell_pressure)};
  const double reversal = 20e3;
  const HydraulicState end_of_drying = drying_state(soil, reversal);
  for (double m : {1.0, 2.0}) {
    const BishopCalibration c{cell_pressure,
                              g0_sat,
                              end_of_drying.g0_pa,
                              reversal,
                              end_of_drying.degree_of_saturation,
                              m};
    const SawangsuriyaModel saw = fit_sawangsuriya(c);
    const OhVanapalliModel oh = fit_oh_vanapalli(c);
    const auto loop = hysteresis_loop(soil, reversal, 100);
    for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
      const double s = loop[i].suction_pa;
      const double sr_dry = loop[i].drying.degree_of_saturation;
      const double sr_wet = loop[i].wetting.degree_of_saturation;
      CHECK(sawangsuriya_g0_pa(saw, cell_pressure, s, sr_dry) >
            sawangsuriya_g0_pa(saw, cell_pressure, s, sr_wet));
      CHECK(oh_vanapalli_g0_pa(oh, s, sr_dry) > oh_vanapalli_g0_pa(oh, s, sr_wet));
      CHECK(loop[i].wetting.g0_pa > loop[i].drying.g0_pa);
    }
  }
}

TEST_CASE("Bishop-type fits reject data that would need chi or n outside their range", "[bishop]") {
  BishopCalibration c = calibration(1.0);
  c.g0_res_pa = 0.9 * g0_sat;
  CHECK_THROWS_AS(fit_sawangsuriya(c), std::invalid_argument);
  CHECK_THROWS_WITH(fit_oh_vanapalli(c), Catch::Contains("G0_res = 1.35e+08"));
  c = calibration(0.0);
  CHECK_THROWS_WITH(fit_sawangsuriya(c), Catch::Contains("saturation exponent m = 0"));
  c = calibration(1.0);
  c.residual_saturation = 1.3;
  CHECK_THROWS_WITH(fit_oh_vanapalli(c), Catch::Contains("S = 1.3"));
  CHECK_THROWS_WITH(bishop_stress_pa(10e3, 1e3, -0.2, 1.0), Catch::Contains("S = -0.2"));
}
