#pragma once
// Comparison models for unsaturated G0 built on Bishop's stress with chi = S^m (thesis §2.1
// and Chapter 1: sigma'' = (sigma - u_a) + S^m (u_a - u_w), eq. 2.1 for m = 1):
//   Sawangsuriya et al. (2009):  G0 = A f(e) [(sigma - u_a) + S^m (u_a - u_w)]^n
//   Oh & Vanapalli (2014):       G0 = G0_sat [1 + n (u_a - u_w) S^m]
// The thesis quotes them to show that, with S higher on drying than on wetting at the same
// suction, they can only predict a soil stiffer on drying. Both are fitted here to the two
// measurements that calibrate the microscale model (G0_sat and G0_res), plus the suction and
// degree of saturation at which G0_res was measured and a chosen exponent m.
// SI units: Pa, 1/Pa; S as a fraction.

namespace benderlab::models {

struct BishopCalibration {
  double net_stress_pa = 0.0;       // sigma - u_a (cell pressure), at which both were measured
  double g0_sat_pa = 0.0;           // at saturation: S = 1, s = 0
  double g0_res_pa = 0.0;           // at the end of drying, > G0_sat
  double residual_suction_pa = 0.0; // suction at which G0_res was measured, > 0
  double residual_saturation = 0.0; // S there, in (0, 1]
  double saturation_exponent = 1.0; // m > 0 of chi = S^m; 1 is Bishop with chi = S (eq. 2.1)
};

// (sigma - u_a) + S^m (u_a - u_w)   (thesis eq. 2.1 with chi = S^m)
double bishop_stress_pa(double net_stress_pa, double suction_pa, double degree_of_saturation,
                        double saturation_exponent);

// Written as G0 = G0_sat (sigma'' / sigma_sat)^n, that is A f(e) = G0_sat / sigma_sat^n with the
// void ratio fixed along the path; this form does not overflow for large n.
struct SawangsuriyaModel {
  double g0_sat_pa = 0.0;
  double saturated_stress_pa = 0.0; // sigma_sat: the net stress at which G0_sat was measured
  double stress_exponent = 0.0;     // n
  double saturation_exponent = 0.0; // m
};

// n = ln(G0_res / G0_sat) / ln(sigma''_res / sigma_sat).
SawangsuriyaModel fit_sawangsuriya(const BishopCalibration& calibration);
double sawangsuriya_g0_pa(const SawangsuriyaModel& model, double net_stress_pa, double suction_pa,
                          double degree_of_saturation);

struct OhVanapalliModel {
  double g0_sat_pa = 0.0;
  double suction_coefficient_per_pa = 0.0; // n, 1/Pa
  double saturation_exponent = 0.0;        // m
};

// n = (G0_res/G0_sat - 1) / (s_res S_res^m).
OhVanapalliModel fit_oh_vanapalli(const BishopCalibration& calibration);
double oh_vanapalli_g0_pa(const OhVanapalliModel& model, double suction_pa,
                          double degree_of_saturation);

} // namespace benderlab::models
