#pragma once
// Helpers the bender test and the static probe share for layers of spheres.
#include "benderlab/dem/particles.hpp"

#include <cstdint>
#include <vector>

namespace benderlab::waves {

// Mean centre height (z) of the spheres of a layer (m); the layer is not empty.
inline double mean_height_m(const dem::Particles<2>& p, const std::vector<std::uint32_t>& layer) {
  double sum = 0.0;
  for (std::uint32_t i : layer) sum += p.position[i].y();
  return sum / static_cast<double>(layer.size());
}

// Infinite mass and inertia, at rest: contact forces no longer move the sphere; a velocity set
// from outside does. Call on a System's particles: the System derives inverse masses itself.
inline void hold(dem::Particles<2>& p, std::uint32_t i) {
  p.inverse_mass[i] = 0.0;
  p.inverse_inertia[i] = 0.0;
  p.velocity[i].setZero();
  p.angular_velocity[i] = 0.0;
}

} // namespace benderlab::waves
