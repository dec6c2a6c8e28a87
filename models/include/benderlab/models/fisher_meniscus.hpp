#pragma once
// Pendular water meniscus between two equal rigid spheres in point contact (Fisher 1926; thesis
// eq. 2.10, 2.11, Figure 2.10b). The filling angle theta locates the meniscus junction on the
// sphere; the thesis lets it run from 53 deg (about zero suction) down to 22 deg.
// SI units: N/m, m, Pa; angles in radians.

namespace benderlab::models {

struct SpherePair {
  double surface_tension_n_per_m = 0.072; // water, thesis §2.4
  double radius_m = 0.1e-3;               // thesis §2.4 example: r = 0.1 mm
};

// The filling angle at which the suction of eq. 2.11 vanishes: sin(t) + 2 cos(t) = 2, that is
// t = 2 atan(1/2) = 53.13 deg. Larger angles give negative suction, outside the pendular regime.
double zero_suction_filling_angle_rad();

// Suction held by the meniscus at filling angle theta in (0, pi/2)   (eq. 2.11)
//   s = T [1 / (r (1/cos t - 1)) - 1 / (r (1 + tan t - 1/cos t))].
double fisher_suction_pa(const SpherePair& pair, double filling_angle_rad);

// Meniscus intergranular stress: the meniscus force over the particle's cross-section (eq. 2.10)
//   sigma_i^m = [2 pi r T / (1 + tan(t/2))] / (pi r^2).
double fisher_meniscus_stress_pa(const SpherePair& pair, double filling_angle_rad);

// The filling angle in (0, 53.13 deg] holding suction s >= 0: eq. 2.11 solved with GSL's Brent
// bracketing solver (s decreases monotonically with the angle there, so the root is unique).
double fisher_filling_angle_rad(const SpherePair& pair, double suction_pa);

// sigma_i^m as a function of suction: eq. 2.10 at the angle of eq. 2.11. It lies between
// 4T/(3r) at zero suction and 2T/r as s grows without bound.
double fisher_meniscus_stress_at_suction_pa(const SpherePair& pair, double suction_pa);

} // namespace benderlab::models
