#pragma once
// Which parts of the contact law a run needs, decided once from the scene: the force kernels are
// compiled for every combination and the run picks one, so a scene without friction, rolling
// resistance or charges runs no code for them (bench/dem.cpp measures the saving).
#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/particles.hpp"

#include <string>

namespace benderlab::dem {

struct ContactFeatures {
  bool tangential = false; // kt > 0: tangential spring with history, dashpot and Coulomb cap
  bool rolling = false;    // k_ro > 0: rolling spring with history, dashpot and cap
  bool charges = false;    // kCoul > 0, range > 0 and at least one charged sphere

  bool operator==(const ContactFeatures&) const = default;
  std::string describe() const; // e.g. "normal + tangential + charges"
};

ContactFeatures features_for_spheres(const ContactParameters& contact, const CoulombParameters& coulomb,
                                bool any_charged_sphere);
ContactFeatures features_for_walls(const ContactParameters& contact);

} // namespace benderlab::dem
