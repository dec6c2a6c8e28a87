#pragma once
// Analytic plane shear waves in the lattices of lattice.hpp (derivation: docs/lattice-waves.md).
// A wave along z, polarised along x, moves every row n as a rigid line: displacement u_n and
// rotation theta_n (about y). With q = kappa h (h the row spacing), Phi = l theta (l = a/2 the
// lever from centre to contact), m the sphere mass and J = I / l^2, each (q, omega) solves
//   omega^2 [m 0; 0 J] [U; Phi] = [A sin^2(q/2), -i B sin q; i B sin q, C cos^2(q/2) + E] [U; Phi]
//   square:    A = 4 (kt - f0/a),          B = 2 kt,        C = 4 kt, E = 4 kt
//   hexagonal: A = 2 kn + 6 kt - 6 f0/a,   B = 2 sqrt(3) kt, C = 8 kt, E = 4 kt
// with f0 = kn x overlap, the force every contact carries at rest (its -f0/a terms are the
// softening of a compressed contact that is turned: relative size ~ 4 overlap / a).
// The lower (acoustic) branch gives the long-wave speed
//   c^2 = h^2 (A/4 - B^2/(C + E)) / m   -> square: a^2 kt / (2m),  hexagonal: 3 a^2 (kn + kt) / (8m)
// (without prestress) and the cut-off: the highest frequency of that branch. SI units.

#include "benderlab/waves/lattice.hpp"

namespace benderlab::waves {

struct ShearWaveModel {
  double a_n_m = 0.0, b_n_m = 0.0, c_n_m = 0.0, e_n_m = 0.0; // matrix coefficients above
  double mass_kg = 0.0;
  double rotational_mass_kg = 0.0;                          // J = I / l^2
  double row_spacing_m = 0.0;
};

// The model of a square or hexagonal lattice (throws std::invalid_argument for the chain).
ShearWaveModel shear_wave_model(const LatticeSettings& settings);

// Lower branch at q = kappa h in [0, pi] (rad/s).
double acoustic_angular_frequency(const ShearWaveModel& model, double q);
double long_wave_shear_speed(const ShearWaveModel& model);  // m/s
double acoustic_cutoff_hz(const ShearWaveModel& model);     // the branch's highest frequency
// The 2-D shear modulus per unit out-of-plane length (N/m) that gives the long-wave speed with the
// lattice's areal density: G = c^2 m / (area per sphere).
double long_wave_shear_modulus_n_m(const ShearWaveModel& model, const LatticeSettings& settings);

} // namespace benderlab::waves
