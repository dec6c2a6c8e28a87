#pragma once
// Linear spring-dashpot collision of two spheres: the numbers that fix the time step.
// For m_eff x'' + gamma x' + k x = 0 (overlap x), the contact lasts half a damped period
//   tc = pi / sqrt(k/m_eff - (gamma/(2 m_eff))^2)
// and the normal restitution is e = exp(-gamma/(2 m_eff) * tc).  SI units throughout.

namespace benderlab::dem {

struct Collision {
  double duration_s;  // tc
  double restitution; // e, 0 < e <= 1
};

double sphere_mass(double radius_m, double density_kg_m3);
double reduced_mass(double mass_a_kg, double mass_b_kg);

// Throws std::invalid_argument when the contact is over-damped (no rebound, tc undefined),
// naming the stiffness, damping and mass that make it so.
Collision linear_collision(double stiffness_n_m, double damping_kg_s, double reduced_mass_kg);

// Inverse: the stiffness and damping that give a collision time and restitution.
struct SpringDashpot {
  double stiffness_n_m;
  double damping_kg_s;
};
SpringDashpot spring_dashpot_for(Collision target, double reduced_mass_kg);

} // namespace benderlab::dem
