#pragma once
// Stress and 'stiffness' (derivative of stress with respect to displacement) of the two
// particle-to-particle interactions of kaolin (thesis §4.4.1, Figures 4.6 and 4.7):
//   mechanical edge-to-face contact, Hertz sphere on half-space over a gross contact area A
//     sigma^m = 4/(3A) E* r^0.5 delta^1.5                                         (eq. 4.3)
//   electro-chemical face-to-face double-layer repulsion (Bolt 1956)
//     sigma^ec = 10^[log 64 + log(R T c0) - 0.4343 (d + x0) 2 sqrt(beta c0)]   (eq. 4.5)
//              = 64 R T c0 exp(-2 sqrt(beta c0) (d + x0))   (0.4343 = log10 e to 4 digits),
// log = log10. Defaults are the thesis' values. SI units: Pa, m, m^2, K, mol/m^3, m/mol.

namespace benderlab::models {

inline constexpr double gas_constant_j_per_mol_k = 8.314472; // thesis §4.4.1

struct HertzEdgeFaceContact {
  double effective_modulus_pa = 1e9; // E* (Vitorio et al. 2003)
  double sphere_radius_m = 0.05e-6;  // r: half the particle thickness
  double contact_area_m2 = 1e-12;    // A = 1 um^2
};

struct BoltDoubleLayer {
  double temperature_k = 293.15;
  double concentration_mol_per_m3 = 20.0; // c0 (Peroni & Tarantino 2005)
  double beta_m_per_mol = 1e16;           // Bolt 1956
  double x0_m = 2e-10;                    // Bolt 1956
};

double hertz_interaction_stress_pa(const HertzEdgeFaceContact& contact, double indentation_m);
// d sigma^m / d delta = 2/A E* r^0.5 delta^0.5, Pa/m.
double hertz_interaction_stiffness_pa_per_m(const HertzEdgeFaceContact& contact,
                                            double indentation_m);
double hertz_indentation_m(const HertzEdgeFaceContact& contact,
                           double stress_pa); // eq. 4.3 inverted

double bolt_repulsive_stress_pa(const BoltDoubleLayer& layer, double distance_m); // eq. 4.5
// |d sigma^ec / d d| = 0.4343 ln(10) 2 sqrt(beta c0) sigma^ec, Pa/m.
double bolt_repulsive_stiffness_pa_per_m(const BoltDoubleLayer& layer, double distance_m);
// Eq. 4.4: the distance at which the repulsion is sigma^ec, for 0 < sigma^ec <= its value at
// d = 0 (the particles would otherwise have to overlap).
double bolt_distance_m(const BoltDoubleLayer& layer, double stress_pa);

// Each stiffness as a function of the stress carried (Figure 4.7's axes).
double hertz_stiffness_at_stress_pa_per_m(const HertzEdgeFaceContact& contact, double stress_pa);
double bolt_stiffness_at_stress_pa_per_m(const BoltDoubleLayer& layer, double stress_pa);

// The stress at which the two stiffnesses are equal: the Hertz one grows as sigma^(1/3), the
// double-layer one as sigma, so the double layer is the stiffer above it and the softer below:
//   sigma_x = C sqrt(6 / kappa^3),  C = E* r^0.5 / A,  kappa = 0.4343 ln(10) 2 sqrt(beta c0).
double stiffness_crossover_stress_pa(const HertzEdgeFaceContact& contact,
                                     const BoltDoubleLayer& layer);

} // namespace benderlab::models
