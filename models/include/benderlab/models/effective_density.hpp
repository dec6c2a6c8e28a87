#pragma once
// 'Effective' density for converting shear-wave velocity into G0 in kaolin (thesis §4.5): only
// the solids taking part in force transmission move with the wave, so
//   rho_eff = alpha rho_bulk                                                          (eq. 4.8)
//   G0*     = rho_eff Vs^2                                                            (eq. 4.9)
//   alpha(sigma'_v, eps) = 25^(-0.01 sigma'_v)
//       + (1 - 25^(-0.01 sigma'_v)) / (-0.0001789 (eps - 1)^2 + 0.0247672 (eps - 1) + 1)  (4.11)
// with sigma'_v the vertical effective stress IN kPa in eq. 4.11 (taken here in Pa and converted)
// and eps the pore fluid's relative dielectric permittivity (air 1, ethanol 24, water 80).
// alpha = 1 at zero stress and for eps = 1; it falls towards 1 / (quadratic) as stress grows.
// Fitted on 0-225 kPa and used by the thesis up to 590 kPa; not valid for pH > PZC (all
// particles face-to-face, all in motion). SI units: Pa, kg/m3, m/s.

namespace benderlab::models {

// Eq. 4.11. Throws for a negative stress or eps < 1, or where the quadratic is not positive
// (eps >= 172), where eq. 4.11 stops being a fraction.
double effective_density_factor(double vertical_effective_stress_pa, double permittivity);

// G0* = alpha rho_bulk Vs^2 (eq. 4.8, 4.9), Pa.
double corrected_g0_pa(double bulk_density_kg_per_m3, double shear_wave_velocity_m_per_s,
                       double vertical_effective_stress_pa, double permittivity);

} // namespace benderlab::models
