#pragma once
// The time step from the stiffest interaction of a scene. Every spring of the scene (normal,
// tangential and rolling contact springs with spheres and walls, bonds, the Coulombian ramp) gives
// an angular frequency omega on its smallest effective mass or inertia; the default step is a
// fraction (0.02, as in the thesis) of the shortest collision time pi / omega_damped. A requested
// step at or beyond the stability limit of velocity Verlet with damping,
//   dt_crit = (2 / omega) (sqrt(1 + zeta^2) - zeta),  zeta = gamma / (2 m omega),
// is refused with the interaction, its numbers and the limit.
#include "benderlab/dem/bond.hpp"
#include "benderlab/dem/contact_features.hpp"
#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/particles.hpp"

#include <string>
#include <vector>

namespace benderlab::dem {

struct InteractionStiffness {
  std::string name;                // e.g. "sphere-sphere normal contact"
  double stiffness_n_m;
  double effective_mass_kg;        // smallest in the scene
  double damping_kg_s;
  double angular_frequency_rad_s;  // undamped
  double collision_time_s;         // pi / damped frequency
  double critical_time_step_s;     // stability limit of the integrator
};

struct TimeStepChoice {
  double time_step_s = 0.0;
  std::vector<InteractionStiffness> interactions;
  std::size_t stiffest = 0; // index of the interaction with the smallest critical step
  double fraction_of_collision_time() const;
};

struct SceneStiffnessInput {
  const InteractionParameters* parameters = nullptr;
  ContactFeatures sphere_features;
  ContactFeatures wall_features;
  bool has_walls = false;
  bool has_bonds = false;
};

// requested_s = 0 chooses `fraction` of the shortest collision time. Throws std::invalid_argument
// when the requested step is unstable, or a contact is over-damped, naming the numbers.
template <int D>
TimeStepChoice choose_time_step(const Particles<D>& particles, const SceneStiffnessInput& scene,
                                double requested_s, double fraction = 0.02);

} // namespace benderlab::dem
