#pragma once
// Regular packings of equal Hertzian spheres linking G0 to intergranular stress
// (thesis Chapter 2, eq. 2.15-2.28) and the calibration of kn0 and of the meniscus stress
// (eq. 2.29-2.34). SI units: radius in m, stresses and G0 in Pa, kn0 in N/m^1.5.

namespace benderlab::models {

enum class Packing { simple_cubic, body_centred_cubic };

// Averaging-cell geometry with contact distance l = 2r:
//   sigma* = stress_factor * l * f / V            (eq. 2.20, 2.23)
//   C1212  = stiffness_factor * l^2 * kn / V      (eq. 2.21, 2.24, with kt = 2/7 kn)
struct PackingCell {
  double volume_m3;
  double branch_length_m;
  double stress_factor;
  double stiffness_factor;
};

PackingCell packing_cell(Packing packing, double radius_m);

// Hertz: f = kn0 delta^1.5 (eq. 2.15) so kn = df/ddelta = 1.5 kn0^(2/3) f^(1/3) (eq. 2.16).
double hertz_normal_stiffness(double kn0, double contact_force_n);

// Contact force carried by each contact under intergranular stress sigma_i (eq. 2.25, 2.26).
double contact_force(Packing packing, double radius_m, double intergranular_stress_pa);

// G0 = C1212 with sigma* replaced by sigma_i (eq. 2.27, 2.28).
double packing_g0(Packing packing, double radius_m, double kn0, double intergranular_stress_pa);

// kn0 from G0 at saturation, where sigma_i = cell pressure (eq. 2.29-2.31).
double calibrate_kn0(Packing packing, double radius_m, double g0_sat_pa, double cell_pressure_pa);

// Meniscus intergranular stress from G0 at residual saturation, where
// sigma_i = sigma_m + cell pressure (eq. 2.32-2.34).
double calibrate_meniscus_stress(Packing packing, double radius_m, double kn0, double g0_res_pa,
                                 double cell_pressure_pa);

} // namespace benderlab::models
