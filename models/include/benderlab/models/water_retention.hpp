#pragma once
// Water retention of the Chapter 2 sand (thesis eq. 2.3-2.6): van Genuchten main drying, main
// wetting shifted by s*, and scanning wetting curves scaled from the main wetting curve by a
// fictitious residual water content chosen so that each scanning curve leaves the main drying
// curve at its reversal suction. m = 1 - 1/n throughout.
// SI units inside: suction in Pa (the thesis writes kPa: alpha 0.25 1/kPa = 0.25e-3 1/Pa),
// water contents volumetric (m3/m3).

namespace benderlab::models {

struct VanGenuchten {
  double alpha_per_pa = 0.0; // alpha > 0
  double n = 0.0;            // n > 1
};

struct RetentionModel {
  VanGenuchten drying;         // alpha_d, n_d
  VanGenuchten wetting;        // alpha_w, n_w
  double wetting_shift_pa = 0; // s* (<= 0: the suction below which the main wetting curve is at theta_0)
  double theta_residual = 0.0; // theta_R (shared by drying and wetting, as in the thesis)
  double theta_saturated = 0.0; // theta_0 (shared), theta_R < theta_0 <= porosity
};

// Thesis Table 2.3 (alpha_d 0.25 1/kPa, n_d 4, alpha_w 0.12 1/kPa, n_w 5.98, s* = -6.85 kPa) with
// the given residual and saturated water contents (the table does not print them).
RetentionModel thesis_table_2_3(double theta_residual, double theta_saturated);

// Each throws std::invalid_argument naming the value and the equation it breaks (e.g. a suction
// below s* on a wetting curve, n <= 1, theta_R >= theta_0).
double main_drying_theta(const RetentionModel& model, double suction_pa);                // eq. 2.3
double main_wetting_theta(const RetentionModel& model, double suction_pa);               // eq. 2.4
double scanning_residual_theta(const RetentionModel& model, double reversal_suction_pa); // eq. 2.6
double scanning_wetting_theta(const RetentionModel& model, double reversal_suction_pa,
                              double suction_pa);                                         // eq. 2.5

// Sr = theta / porosity.
double degree_of_saturation(double theta, double porosity);

} // namespace benderlab::models
