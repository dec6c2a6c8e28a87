// System::deform_periodic_box: the homogeneous deformation of a periodic cell (docs/periodic-cell.md).
#include "benderlab/dem/system.hpp"

#include "benderlab/dem/rods.hpp"

#include "number_text.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace benderlab::dem {
namespace {

// Centre of mass of every rod from its spheres taken whole (unwrapped_rod_positions), so a rod
// that straddles a periodic boundary is not averaged across the box.
template <int D> std::vector<Vec<D>> rod_centres(const Particles<D>& p, const std::vector<Vec<D>>& whole) {
  std::int32_t rods = 0;
  for (std::int32_t rod : p.rod) rods = std::max(rods, rod + 1);
  std::vector<Vec<D>> moment(static_cast<std::size_t>(rods), Vec<D>::Zero());
  std::vector<double> mass(static_cast<std::size_t>(rods), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.rod[i] == no_rod) continue;
    const auto r = static_cast<std::size_t>(p.rod[i]);
    moment[r] += p.mass[i] * whole[i];
    mass[r] += p.mass[i];
  }
  for (std::size_t r = 0; r < moment.size(); ++r) {
    if (mass[r] > 0.0) moment[r] /= mass[r];
  }
  return moment;
}

} // namespace

template <int D> void System<D>::deform_periodic_box(const Vec<D>& strain) {
  Box<D>& box = state_.box;
  for (int a = 0; a < D; ++a) {
    const std::string where = "box deformation: strain " + number_text(strain[a]) + " on axis " + std::to_string(a);
    if (!std::isfinite(strain[a]) || strain[a] <= -1.0) throw std::invalid_argument(where + " must be finite and > -1");
    if (strain[a] != 0.0 && !box.periodic[static_cast<std::size_t>(a)]) {
      throw std::invalid_argument(where + ": only periodic axes can be deformed");
    }
  }
  Particles<D>& p = state_.particles;
  const double listed_reach = 2.0 * p.largest_radius() + search_.interaction_range_m + search_.skin_m;
  for (int a = 0; a < D; ++a) {
    const double length = box.length_m()[a] * (1.0 + strain[a]);
    if (box.periodic[static_cast<std::size_t>(a)] && length < 2.0 * listed_reach) {
      // Refused before anything moves: the neighbour search cannot tell images apart below this.
      throw std::invalid_argument("box deformation: axis " + std::to_string(a) + " would shrink to " +
                                  number_text(length) + " m, below two cut-offs (" + number_text(2.0 * listed_reach) +
                                  " m)");
    }
  }
  const Vec<D> centre = 0.5 * (box.lower_m + box.upper_m);
  const MinimumImage<D> old_image(box);
  const std::vector<Vec<D>> whole = unwrapped_rod_positions(box, p);
  const std::vector<Vec<D>> rod_centre = rod_centres(p, whole);
  const Vec<D> half_length = 0.5 * box.length_m().cwiseProduct(Vec<D>::Ones() + strain);
  box.lower_m = centre - half_length;
  box.upper_m = centre + half_length;
  double body_extent = 0.0; // largest distance of a rod's sphere from the rod's centre, m
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<D> since_rebuild = old_image(Vec<D>(p.position[i] - reference_position_[i]));
    if (p.rod[i] == no_rod) {
      p.position[i] += strain.cwiseProduct(p.position[i] - centre);
    } else {
      // The rod taken whole, carried with the field at its centre.
      const Vec<D>& body = rod_centre[static_cast<std::size_t>(p.rod[i])];
      body_extent = std::max(body_extent, (whole[i] - body).norm());
      p.position[i] = whole[i] + strain.cwiseProduct(body - centre);
    }
    wrap_into_box(box, p.position[i]);
    // The drift check measures the motion relative to the field: it keeps what it had measured.
    reference_position_[i] = p.position[i] - since_rebuild;
  }
  // Rods move with the field at their centres, so two spheres' separation changes by |strain| times
  // their separation plus the two offsets from their rods' centres at most.
  affine_stretch_m_ += strain.cwiseAbs().maxCoeff() * (listed_reach + 2.0 * body_extent);
}

template void System<2>::deform_periodic_box(const Vec<2>&);
template void System<3>::deform_periodic_box(const Vec<3>&);

} // namespace benderlab::dem
