#include "benderlab/models/water_retention.hpp"

#include "invalid_input.hpp"

#include <cmath>

namespace benderlab::models {

namespace {

constexpr double per_kpa = 1e-3; // 1/kPa in 1/Pa
constexpr double kpa = 1e3;      // kPa in Pa

void check_curve(const VanGenuchten& curve, const char* equation, const char* suffix) {
  if (!(curve.alpha_per_pa > 0.0) || !std::isfinite(curve.alpha_per_pa))
    throw_invalid_input(equation, ": alpha_", suffix, " = ", curve.alpha_per_pa,
                        " 1/Pa must be finite and > 0");
  if (!(curve.n > 1.0) || !std::isfinite(curve.n))
    throw_invalid_input(equation, ": n_", suffix, " = ", curve.n,
                        " must be finite and > 1 (m = 1 - 1/n must be positive)");
}

void check_water_contents(const RetentionModel& model, const char* equation) {
  if (!(model.theta_residual >= 0.0 && model.theta_residual < model.theta_saturated) ||
      !std::isfinite(model.theta_saturated))
    throw_invalid_input(equation, ": theta_R = ", model.theta_residual,
                        " and theta_0 = ", model.theta_saturated,
                        " must satisfy 0 <= theta_R < theta_0");
}

void check_drying(const RetentionModel& model, const char* equation) {
  check_curve(model.drying, equation, "d");
  check_water_contents(model, equation);
}

void check_wetting(const RetentionModel& model, const char* equation) {
  check_curve(model.wetting, equation, "w");
  check_water_contents(model, equation);
  // s* is the (negative) suction at which the main wetting curve reaches theta_0.
  if (!(model.wetting_shift_pa <= 0.0) || !std::isfinite(model.wetting_shift_pa))
    throw_invalid_input(equation, ": s* = ", model.wetting_shift_pa, " Pa must be finite and <= 0");
}

void check_suction_finite(double suction_pa, const char* equation) {
  if (!std::isfinite(suction_pa))
    throw_invalid_input(equation, ": suction ", suction_pa, " Pa must be finite");
}

void check_above_shift(const RetentionModel& model, double suction_pa, const char* equation,
                       const char* what) {
  check_suction_finite(suction_pa, equation);
  if (suction_pa < model.wetting_shift_pa)
    throw_invalid_input(equation, ": ", what, " ", suction_pa,
                        " Pa is below s* = ", model.wetting_shift_pa,
                        " Pa, where the wetting curves are not defined");
}

// The van Genuchten terms of eq. 2.3-2.5 at x = s (drying) or s - s* (wetting), x >= 0:
// Se = [1 + (alpha x)^n]^-m and its complement 1 - Se, the latter through expm1 so that it
// keeps full relative precision near x = 0 where eq. 2.6 divides by it.
struct EffectiveSaturation {
  double value;
  double complement;
};

EffectiveSaturation effective_saturation(const VanGenuchten& curve, double x) {
  const double m = 1.0 - 1.0 / curve.n;
  const double log_base = std::log1p(std::pow(curve.alpha_per_pa * x, curve.n));
  return {std::exp(-m * log_base), -std::expm1(-m * log_base)};
}

// theta_R + (theta_0 - theta_R) Se of eq. 2.3-2.5, written from theta_0 down so that it is
// theta_0 exactly where Se = 1 (s = 0 on drying, s = s* on wetting).
double water_content(double theta_residual, double theta_saturated, const EffectiveSaturation& se) {
  return theta_saturated - (theta_saturated - theta_residual) * se.complement;
}

} // namespace

RetentionModel thesis_table_2_3(double theta_residual, double theta_saturated) {
  RetentionModel model;
  model.drying = {0.25 * per_kpa, 4.0};
  model.wetting = {0.12 * per_kpa, 5.98};
  model.wetting_shift_pa = -6.85 * kpa;
  model.theta_residual = theta_residual;
  model.theta_saturated = theta_saturated;
  check_water_contents(model, "thesis Table 2.3 (eq. 2.3-2.5)");
  return model;
}

double main_drying_theta(const RetentionModel& model, double suction_pa) {
  constexpr const char* equation = "main drying (eq. 2.3)";
  check_drying(model, equation);
  check_suction_finite(suction_pa, equation);
  // theta_0 is by definition the water content at suction <= 0 (thesis §2.3.1).
  if (suction_pa <= 0.0) return model.theta_saturated;
  return water_content(model.theta_residual, model.theta_saturated,
                       effective_saturation(model.drying, suction_pa));
}

double main_wetting_theta(const RetentionModel& model, double suction_pa) {
  constexpr const char* equation = "main wetting (eq. 2.4)";
  check_wetting(model, equation);
  check_above_shift(model, suction_pa, equation, "suction");
  return water_content(model.theta_residual, model.theta_saturated,
                       effective_saturation(model.wetting, suction_pa - model.wetting_shift_pa));
}

double scanning_residual_theta(const RetentionModel& model, double reversal_suction_pa) {
  constexpr const char* equation = "scanning residual (eq. 2.6)";
  check_wetting(model, equation);
  check_drying(model, equation);
  check_above_shift(model, reversal_suction_pa, equation, "reversal suction");
  if (reversal_suction_pa == model.wetting_shift_pa)
    throw_invalid_input(equation, ": reversal suction ", reversal_suction_pa,
                        " Pa equals s*, where every scanning curve passes through theta_0");
  // Eq. 2.5 at the reversal suction s_r must give the main drying value (the condition the
  // thesis states for eq. 2.6): theta_d = theta_R^sc (1 - Se_w) + theta_0 Se_w, so
  // theta_R^sc = (theta_d - theta_0 Se_w) / (1 - Se_w). The thesis prints the denominator as
  // 1 - 1/Se_w, which does not satisfy that condition; the condition is what is implemented.
  const EffectiveSaturation se =
      effective_saturation(model.wetting, reversal_suction_pa - model.wetting_shift_pa);
  const double theta_drying = main_drying_theta(model, reversal_suction_pa);
  return (theta_drying - model.theta_saturated * se.value) / se.complement;
}

double scanning_wetting_theta(const RetentionModel& model, double reversal_suction_pa,
                              double suction_pa) {
  constexpr const char* equation = "scanning wetting (eq. 2.5)";
  const double theta_residual_scanning = scanning_residual_theta(model, reversal_suction_pa);
  check_above_shift(model, suction_pa, equation, "suction");
  return water_content(theta_residual_scanning, model.theta_saturated,
                       effective_saturation(model.wetting, suction_pa - model.wetting_shift_pa));
}

double degree_of_saturation(double theta, double porosity) {
  if (!(porosity > 0.0 && porosity < 1.0))
    throw_invalid_input("degree of saturation Sr = theta / n: porosity ", porosity,
                        " must be in (0, 1)");
  if (!(theta >= 0.0 && theta <= porosity))
    throw_invalid_input("degree of saturation Sr = theta / n: theta = ", theta,
                        " must be in [0, porosity = ", porosity, "]");
  return theta / porosity;
}

} // namespace benderlab::models
