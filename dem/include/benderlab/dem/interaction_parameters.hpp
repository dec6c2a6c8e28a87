#pragma once
// Material parameters of the interactions (thesis Chapter 3, eq. 3.1-3.5), SI units.
// A stiffness of zero switches a part of the contact law off, and the engine then runs no code
// for it (see contact_features.hpp).

namespace benderlab::dem {

// Mechanical contact between two spheres, or a sphere and a wall (overlap delta > 0).
struct ContactParameters {
  double normal_stiffness_n_m = 0.0;         // kn: f_n = kn delta - gamma_n v_n
  double normal_damping_kg_s = 0.0;          // gamma_n
  double tangential_stiffness_n_m = 0.0;     // kt, spring on the tangential slip (history)
  double tangential_damping_kg_s = 0.0;      // gamma_t
  double friction_coefficient = 0.0;         // mu: |f_t| <= mu f_n (mechanical f_n only)
  double rolling_stiffness_n_m = 0.0;        // k_ro, spring on the rolling displacement R_eff * angle
  double rolling_damping_kg_s = 0.0;         // gamma_ro
  double rolling_friction_coefficient = 0.0; // mu_ro: |f_ro| <= mu_ro f_n
};

// Long-range "Coulombian" term between charged spheres of different rods (eq. 3.4, Figure 3.3).
// Zero for overlaps below -range, a linear ramp of slope kCoul up to kCoul * range at contact,
// constant beyond; repulsive for like charges, attractive for unlike ones.
struct CoulombParameters {
  double stiffness_n_m = 0.0; // kCoul
  double range_m = 0.0;       // delta*, the gap at which the force starts
};

struct InteractionParameters {
  ContactParameters sphere_contact;
  ContactParameters wall_contact;
  CoulombParameters coulomb;
  // Bonded neighbours in a rod are pulled together by kn * rest_overlap while they overlap, so
  // they rest at that overlap (thesis: delta_bond = R).
  double bond_rest_overlap_m = 0.0;
  // -Gamma v on every sphere's translation, to let a packing settle (Table 3.1).
  double background_damping_kg_s = 0.0;
};

// Thesis Table 3.1 (kaolin rods): kn 1e3 N/m, kt = 2/7 kn, k_ro = 2/5 kn, mu 0.3,
// gamma_n 5.7e-8 kg/s, gamma_t = 2/7 gamma_n, gamma_ro = 2/5 gamma_n, delta_bond = delta* = R.
// The thesis gives no separate rolling friction coefficient; mu_ro = mu is our choice.
// kCoul depends on the pore fluid (Table 3.2) and the background damping on the stage.
InteractionParameters thesis_table_3_1(double coulomb_stiffness_n_m, double background_damping_kg_s);


// Throws std::invalid_argument naming the parameter (and its unit) that is negative, non-finite,
// or, for the normal stiffness, not positive. The wall contact is checked only when there are walls.
void validate(const InteractionParameters& parameters, bool has_walls = true);

} // namespace benderlab::dem
