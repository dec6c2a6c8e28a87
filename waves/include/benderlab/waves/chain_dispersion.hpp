#pragma once
// Analytic reference for waves in a 1-D chain of equal masses m joined by springs k at spacing a:
//   omega(kappa) = 2 sqrt(k/m) |sin(kappa a / 2)|
// Long waves travel at c = a sqrt(k/m); no wave above the cut-off omega_c = 2 sqrt(k/m) travels.
// The virtual bender test is checked against these numbers (docs/lattice-waves.md).  SI units.

namespace benderlab::waves {

struct Chain {
  double stiffness_n_m;
  double mass_kg;
  double spacing_m;
};

double angular_frequency(const Chain& chain, double wavenumber_rad_m);
double cutoff_frequency_hz(const Chain& chain);
double long_wave_speed(const Chain& chain);
// Phase and group speed at wavenumber kappa (0 < kappa <= pi/a).
double phase_speed(const Chain& chain, double wavenumber_rad_m);
double group_speed(const Chain& chain, double wavenumber_rad_m);

} // namespace benderlab::waves
