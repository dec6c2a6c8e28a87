#include "benderlab/dem/rods.hpp"

#include "benderlab/dem/neighbour_list.hpp"

#include "number_text.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace benderlab::dem {

template <int D>
void add_rod(const RodSpec<D>& rod, Particles<D>& particles, std::vector<Bond>& bonds) {
  if (rod.sphere_count < 1) throw std::invalid_argument("rod: sphere count must be at least 1");
  if (!(rod.overlap_m >= 0.0) || !(rod.overlap_m < 2.0 * rod.radius_m)) {
    throw std::invalid_argument("rod: overlap " + number_text(rod.overlap_m) +
                                " m must lie in [0, 2 R)");
  }
  if (!rod.axis.allFinite() || std::abs(rod.axis.norm() - 1.0) > 1e-12) {
    throw std::invalid_argument("rod: axis must be a unit vector");
  }
  std::int32_t id = 0;
  for (std::int32_t existing : particles.rod) id = std::max(id, existing + 1);

  const double spacing = 2.0 * rod.radius_m - rod.overlap_m;
  const double half_span = 0.5 * (rod.sphere_count - 1) * spacing;
  const auto first = static_cast<std::uint32_t>(particles.size());
  for (int k = 0; k < rod.sphere_count; ++k) {
    SphereSpec<D> s;
    s.position_m = rod.centre_m + (k * spacing - half_span) * rod.axis;
    s.velocity_m_s = rod.velocity_m_s;
    s.radius_m = rod.radius_m;
    s.density_kg_m3 = rod.density_kg_m3;
    s.rod = id;
    const bool end = k == 0 || k == rod.sphere_count - 1;
    switch (rod.charges) {
    case RodCharges::none: s.charge = 0; break;
    case RodCharges::all_negative: s.charge = -1; break;
    case RodCharges::ends_positive: s.charge = end ? 1 : -1; break;
    }
    particles.add(s);
    if (k > 0) {
      const auto k_index = static_cast<std::uint32_t>(k);
      bonds.push_back({first + k_index - 1, first + k_index});
    }
  }
}

template <int D>
std::vector<Vec<D>> unwrapped_rod_positions(const Box<D>& box, const Particles<D>& p) {
  std::vector<Vec<D>> x = p.position;
  const MinimumImage<D> image(box);
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p.rod[i] != no_rod && p.rod[i] == p.rod[i - 1]) x[i] = x[i - 1] + image(Vec<D>(p.position[i] - p.position[i - 1]));
  }
  return x;
}

template void add_rod(const RodSpec<2>&, Particles<2>&, std::vector<Bond>&);
template void add_rod(const RodSpec<3>&, Particles<3>&, std::vector<Bond>&);
template std::vector<Vec<2>> unwrapped_rod_positions(const Box<2>&, const Particles<2>&);
template std::vector<Vec<3>> unwrapped_rod_positions(const Box<3>&, const Particles<3>&);

} // namespace benderlab::dem
