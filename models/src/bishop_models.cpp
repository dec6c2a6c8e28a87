#include "benderlab/models/bishop_models.hpp"

#include "invalid_input.hpp"

#include <cmath>

namespace benderlab::models {

namespace {

void check_saturation(double degree_of_saturation, const char* equation) {
  if (!(degree_of_saturation >= 0.0 && degree_of_saturation <= 1.0))
    throw_invalid_input(equation, ": degree of saturation S = ", degree_of_saturation,
                        " must be in [0, 1]");
}

void check_exponent(double saturation_exponent, const char* equation) {
  // chi = S^m must stay in [0, 1] and grow with S, as Bishop's chi does.
  if (!(saturation_exponent > 0.0) || !std::isfinite(saturation_exponent))
    throw_invalid_input(equation, ": saturation exponent m = ", saturation_exponent,
                        " must be finite and > 0");
}

void check_calibration(const BishopCalibration& c, const char* equation) {
  if (!(c.net_stress_pa > 0.0) || !std::isfinite(c.net_stress_pa))
    throw_invalid_input(equation, ": net stress ", c.net_stress_pa, " Pa must be finite and > 0");
  if (!(c.g0_sat_pa > 0.0) || !std::isfinite(c.g0_sat_pa))
    throw_invalid_input(equation, ": G0_sat = ", c.g0_sat_pa, " Pa must be finite and > 0");
  // Suction adds stress in both models, so G0_res must exceed G0_sat for a positive exponent.
  if (!(c.g0_res_pa > c.g0_sat_pa) || !std::isfinite(c.g0_res_pa))
    throw_invalid_input(equation, ": G0_res = ", c.g0_res_pa,
                        " Pa must be finite and > G0_sat = ", c.g0_sat_pa, " Pa");
  if (!(c.residual_suction_pa > 0.0) || !std::isfinite(c.residual_suction_pa))
    throw_invalid_input(equation, ": suction at G0_res ", c.residual_suction_pa,
                        " Pa must be finite and > 0");
  if (!(c.residual_saturation > 0.0 && c.residual_saturation <= 1.0))
    throw_invalid_input(equation, ": degree of saturation at G0_res S = ", c.residual_saturation,
                        " must be in (0, 1]");
  check_exponent(c.saturation_exponent, equation);
}

// S^m (u_a - u_w): the suction term both models share.
double suction_term_pa(double suction_pa, double degree_of_saturation, double saturation_exponent,
                       const char* equation) {
  if (!std::isfinite(suction_pa))
    throw_invalid_input(equation, ": suction ", suction_pa, " Pa must be finite");
  check_saturation(degree_of_saturation, equation);
  check_exponent(saturation_exponent, equation);
  return std::pow(degree_of_saturation, saturation_exponent) * suction_pa;
}

} // namespace

double bishop_stress_pa(double net_stress_pa, double suction_pa, double degree_of_saturation,
                        double saturation_exponent) {
  constexpr const char* equation = "Bishop stress (eq. 2.1, chi = S^m)";
  if (!std::isfinite(net_stress_pa))
    throw_invalid_input(equation, ": net stress ", net_stress_pa, " Pa must be finite");
  return net_stress_pa +
         suction_term_pa(suction_pa, degree_of_saturation, saturation_exponent, equation);
}

SawangsuriyaModel fit_sawangsuriya(const BishopCalibration& c) {
  check_calibration(c, "Sawangsuriya et al. 2009 fit");
  const double stress_res = bishop_stress_pa(c.net_stress_pa, c.residual_suction_pa,
                                             c.residual_saturation, c.saturation_exponent);
  const double n = std::log(c.g0_res_pa / c.g0_sat_pa) / std::log(stress_res / c.net_stress_pa);
  return {c.g0_sat_pa, c.net_stress_pa, n, c.saturation_exponent};
}

double sawangsuriya_g0_pa(const SawangsuriyaModel& model, double net_stress_pa, double suction_pa,
                          double degree_of_saturation) {
  const double stress =
      bishop_stress_pa(net_stress_pa, suction_pa, degree_of_saturation, model.saturation_exponent);
  if (!(stress > 0.0))
    throw_invalid_input("Sawangsuriya et al. 2009: Bishop stress ", stress,
                        " Pa must be > 0 to raise it to the power n");
  return model.g0_sat_pa * std::pow(stress / model.saturated_stress_pa, model.stress_exponent);
}

OhVanapalliModel fit_oh_vanapalli(const BishopCalibration& c) {
  constexpr const char* equation = "Oh & Vanapalli 2014 fit";
  check_calibration(c, equation);
  const double term = suction_term_pa(c.residual_suction_pa, c.residual_saturation,
                                      c.saturation_exponent, equation);
  return {c.g0_sat_pa, (c.g0_res_pa / c.g0_sat_pa - 1.0) / term, c.saturation_exponent};
}

double oh_vanapalli_g0_pa(const OhVanapalliModel& model, double suction_pa,
                          double degree_of_saturation) {
  const double term = suction_term_pa(suction_pa, degree_of_saturation, model.saturation_exponent,
                                      "Oh & Vanapalli 2014");
  return model.g0_sat_pa * (1.0 + model.suction_coefficient_per_pa * term);
}

} // namespace benderlab::models
