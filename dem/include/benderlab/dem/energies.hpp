#pragma once
// Energy bookkeeping of a state (J). Elastic parts are the potentials whose negative derivatives
// are the contact forces, so without dissipation their sum with the kinetic energy is conserved.
namespace benderlab::dem {

struct Energies {
  double translational_kinetic_j = 0.0;
  double rotational_kinetic_j = 0.0;
  double normal_elastic_j = 0.0;     // 1/2 kn delta^2 over sphere and wall contacts
  double tangential_elastic_j = 0.0; // 1/2 kt |xi|^2
  double rolling_elastic_j = 0.0;    // 1/2 k_ro |xi_ro|^2
  double coulomb_j = 0.0;            // ramp potential: positive repulsive, negative attractive
  double bond_j = 0.0;               // 1/2 kn (delta - delta_bond)^2, zero at rest

  double kinetic_j() const { return translational_kinetic_j + rotational_kinetic_j; }
  double elastic_j() const {
    return normal_elastic_j + tangential_elastic_j + rolling_elastic_j + coulomb_j + bond_j;
  }
  double total_j() const { return kinetic_j() + elastic_j(); }
};

} // namespace benderlab::dem
