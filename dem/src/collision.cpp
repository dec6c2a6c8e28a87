#include "benderlab/dem/collision.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace benderlab::dem {

double sphere_mass(double radius_m, double density_kg_m3) {
  return density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m;
}

double reduced_mass(double mass_a_kg, double mass_b_kg) {
  return mass_a_kg * mass_b_kg / (mass_a_kg + mass_b_kg);
}

Collision linear_collision(double stiffness_n_m, double damping_kg_s, double reduced_mass_kg) {
  const double decay = damping_kg_s / (2.0 * reduced_mass_kg);
  const double omega_sq = stiffness_n_m / reduced_mass_kg - decay * decay;
  if (!(stiffness_n_m > 0.0) || !(reduced_mass_kg > 0.0) || damping_kg_s < 0.0 ||
      !(omega_sq > 0.0)) {
    std::ostringstream msg;
    msg << "collision: no rebound for kn = " << stiffness_n_m << " N/m, gamma = " << damping_kg_s
        << " kg/s, reduced mass = " << reduced_mass_kg
        << " kg (needs kn > 0, mass > 0, gamma >= 0 and gamma < 2 sqrt(kn m))";
    throw std::invalid_argument(msg.str());
  }
  const double tc = std::numbers::pi / std::sqrt(omega_sq);
  return {tc, std::exp(-decay * tc)};
}

SpringDashpot spring_dashpot_for(Collision target, double reduced_mass_kg) {
  const double log_e = std::log(target.restitution);
  const double decay = -log_e / target.duration_s;
  const double omega = std::numbers::pi / target.duration_s;
  return {reduced_mass_kg * (omega * omega + decay * decay), 2.0 * reduced_mass_kg * decay};
}

} // namespace benderlab::dem
