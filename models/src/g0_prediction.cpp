#include "benderlab/models/g0_prediction.hpp"

#include "benderlab/models/intergranular_stress.hpp"
#include "invalid_input.hpp"

#include <algorithm>
#include <cmath>

namespace benderlab::models {

namespace {

void check_positive(double value, const char* what, const char* equation) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw_invalid_input(equation, ": ", what, " = ", value, " must be finite and > 0");
}

// Retention values lie in [theta_R, theta_0] exactly; this only removes rounding at the ends, so
// that theta_0 = porosity gives Sr = 1 and not an error.
double degree_of_saturation_of(const UnsaturatedSoil& soil, double theta) {
  const RetentionModel& r = soil.retention;
  return degree_of_saturation(std::clamp(theta, r.theta_residual, r.theta_saturated),
                              soil.porosity);
}

void check_schedule(const ReservoirSchedule& schedule) {
  constexpr const char* equation = "G0 bounds (§2.5.2)";
  for (double h : schedule.drying_heights_m)
    if (!std::isfinite(h))
      throw_invalid_input(equation, ": drying reservoir height ", h, " m must be finite");
  for (double h : schedule.wetting_heights_m)
    if (!std::isfinite(h))
      throw_invalid_input(equation, ": wetting reservoir height ", h, " m must be finite");
  // The main drying curve (eq. 2.3) holds only while every point keeps drying, and a scanning
  // wetting curve (eq. 2.5) only while it keeps wetting.
  const auto& d = schedule.drying_heights_m;
  for (std::size_t i = 1; i < d.size(); ++i)
    if (d[i] < d[i - 1])
      throw_invalid_input(equation, ": drying reservoir height ", d[i], " m after ", d[i - 1],
                          " m raises the water level (drying heights must not decrease)");
  const auto& w = schedule.wetting_heights_m;
  if (!w.empty() && d.empty())
    throw_invalid_input(equation, ": a wetting path needs a drying path before it (its reversal)");
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double before = i == 0 ? d.back() : w[i - 1];
    if (w[i] > before)
      throw_invalid_input(equation, ": wetting reservoir height ", w[i], " m after ", before,
                          " m lowers the water level (wetting heights must not increase)");
  }
}

} // namespace

MicroscaleG0Model calibrate_microscale_g0(Packing packing, double radius_m, double g0_sat_pa,
                                          double g0_res_pa, double cell_pressure_pa) {
  constexpr const char* equation = "calibration (eq. 2.29-2.34)";
  check_positive(g0_sat_pa, "G0_sat [Pa]", equation);
  check_positive(g0_res_pa, "G0_res [Pa]", equation);
  check_positive(cell_pressure_pa, "cell pressure [Pa]", equation);
  // Menisci only add intergranular stress (eq. 2.32), so G0 cannot fall below its saturated value.
  if (g0_res_pa < g0_sat_pa)
    throw_invalid_input(equation, ": G0_res = ", g0_res_pa, " Pa is below G0_sat = ", g0_sat_pa,
                        " Pa, which would need a negative meniscus stress (eq. 2.32)");
  const double kn0 = calibrate_kn0(packing, radius_m, g0_sat_pa, cell_pressure_pa);
  const double meniscus =
      calibrate_meniscus_stress(packing, radius_m, kn0, g0_res_pa, cell_pressure_pa);
  // G0_res = G0_sat gives zero up to rounding, which must not turn into a negative stress.
  return {packing, radius_m, kn0, std::max(meniscus, 0.0), cell_pressure_pa};
}

HydraulicState microscale_state(const UnsaturatedSoil& soil, double suction_pa,
                                double degree_of_saturation) {
  const MicroscaleG0Model& g0 = soil.g0;
  check_positive(g0.kn0, "kn0 [N/m^1.5]", "Hertz contact (eq. 2.15)");
  const MeniscusRegion menisci{degree_of_saturation_of(soil, soil.retention.theta_residual),
                               g0.meniscus_stress_pa};
  const double stress =
      intergranular_stress(menisci, g0.net_stress_pa, suction_pa, degree_of_saturation);
  if (!(stress > 0.0))
    throw_invalid_input("G0 of a packing (eq. 2.27, 2.28): intergranular stress ", stress,
                        " Pa (eq. 2.9 at suction ", suction_pa, " Pa, Sr = ", degree_of_saturation,
                        ") must be > 0 for the contacts to carry load");
  return {suction_pa, degree_of_saturation, stress,
          packing_g0(g0.packing, g0.radius_m, g0.kn0, stress)};
}

HydraulicState drying_state(const UnsaturatedSoil& soil, double suction_pa) {
  const double theta = main_drying_theta(soil.retention, suction_pa);
  return microscale_state(soil, suction_pa, degree_of_saturation_of(soil, theta));
}

HydraulicState wetting_state(const UnsaturatedSoil& soil, double reversal_suction_pa,
                             double suction_pa) {
  constexpr const char* equation = "scanning wetting (eq. 2.5)";
  if (!std::isfinite(reversal_suction_pa) || !std::isfinite(suction_pa))
    throw_invalid_input(equation, ": reversal suction ", reversal_suction_pa, " Pa and suction ",
                        suction_pa, " Pa must be finite");
  if (suction_pa > reversal_suction_pa)
    throw_invalid_input(equation, ": suction ", suction_pa, " Pa exceeds the reversal suction ",
                        reversal_suction_pa, " Pa: raising suction again is drying");
  const RetentionModel& r = soil.retention;
  const bool stays_saturated = reversal_suction_pa <= 0.0 || suction_pa <= r.wetting_shift_pa;
  const double theta = stays_saturated ? r.theta_saturated
                                       : scanning_wetting_theta(r, reversal_suction_pa, suction_pa);
  return microscale_state(soil, suction_pa, degree_of_saturation_of(soil, theta));
}

std::vector<HysteresisPoint> hysteresis_loop(const UnsaturatedSoil& soil,
                                             double reversal_suction_pa, std::size_t intervals) {
  check_positive(reversal_suction_pa, "reversal suction [Pa]", "hysteresis loop (eq. 2.3, 2.5)");
  if (intervals == 0) throw_invalid_input("hysteresis loop: intervals must be >= 1");
  std::vector<HysteresisPoint> loop;
  loop.reserve(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) {
    const double s = reversal_suction_pa * static_cast<double>(i) / static_cast<double>(intervals);
    loop.push_back({s, drying_state(soil, s), wetting_state(soil, reversal_suction_pa, s)});
  }
  return loop;
}

std::vector<G0BoundsStep> predict_g0_bounds(const RetentionModel& retention,
                                            const Specimen& specimen, const MicroscaleG0Model& g0,
                                            const ReservoirSchedule& schedule) {
  check_schedule(schedule);
  const UnsaturatedSoil soil{retention, specimen.porosity, g0};
  const double top = specimen.height_m;
  std::vector<G0BoundsStep> steps;
  steps.reserve(schedule.drying_heights_m.size() + schedule.wetting_heights_m.size());
  for (double h : schedule.drying_heights_m)
    steps.push_back({HydraulicPath::drying, h,
                     drying_state(soil, suction_at_height_pa(specimen, h, 0.0)),
                     drying_state(soil, suction_at_height_pa(specimen, h, top))});
  if (schedule.wetting_heights_m.empty()) return steps;
  const double reversal_height = schedule.drying_heights_m.back();
  const double reversal_bottom = suction_at_height_pa(specimen, reversal_height, 0.0);
  const double reversal_top = suction_at_height_pa(specimen, reversal_height, top);
  for (double h : schedule.wetting_heights_m)
    steps.push_back({HydraulicPath::wetting, h,
                     wetting_state(soil, reversal_bottom, suction_at_height_pa(specimen, h, 0.0)),
                     wetting_state(soil, reversal_top, suction_at_height_pa(specimen, h, top))});
  return steps;
}

} // namespace benderlab::models
