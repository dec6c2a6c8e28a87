#include "benderlab/dem/measurements.hpp"

#include <stdexcept>

namespace benderlab::dem {

template <int D>
double wall_normal_stress(const System<D>& system, std::size_t wall, double length_m, double thickness_m) {
  if (!(length_m > 0.0) || !(thickness_m > 0.0)) {
    throw std::invalid_argument("wall stress: length and thickness must be positive");
  }
  const Wall<D>& w = system.walls().at(wall);
  // The spheres push the wall against its normal (which points towards them).
  return -w.force_n.dot(w.normal) / (length_m * thickness_m);
}

template double wall_normal_stress(const System<2>&, std::size_t, double, double);
template double wall_normal_stress(const System<3>&, std::size_t, double, double);

} // namespace benderlab::dem
