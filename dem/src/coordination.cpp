// Contact counts by kind (thesis 3.5: mechanical contacts, long-range interactions, edge-to-face
// contacts), from the System's neighbour list, which holds every pair within the interaction range.
#include "benderlab/dem/measurements.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace benderlab::dem {
namespace {

// A rod number for every sphere: its rod, or a number of its own after all rods.
template <int D> std::vector<std::int64_t> rod_numbers(const Particles<D>& p, std::size_t& rods) {
  std::int64_t next = 0;
  for (std::int32_t rod : p.rod) next = std::max<std::int64_t>(next, std::int64_t{rod} + 1);
  std::vector<std::int64_t> number(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) number[i] = p.rod[i] == no_rod ? next++ : p.rod[i];
  std::vector<std::int64_t> distinct = number;
  std::sort(distinct.begin(), distinct.end());
  rods = static_cast<std::size_t>(std::unique(distinct.begin(), distinct.end()) - distinct.begin());
  return number;
}

template <class T> std::size_t count_distinct(std::vector<T>& values) {
  std::sort(values.begin(), values.end());
  return static_cast<std::size_t>(std::unique(values.begin(), values.end()) - values.begin());
}

} // namespace

template <int D> std::vector<Interaction<D>> interactions(const System<D>& system) {
  const Particles<D>& p = system.particles();
  const NeighbourList<D>& list = system.neighbours();
  const double range = system.sphere_features().charges ? system.parameters().coulomb.range_m : 0.0;
  std::vector<Interaction<D>> found;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t k = list.first[i]; k < list.first[i + 1]; ++k) {
      const std::uint32_t j = list.partner[k];
      const Vec<D> separation = minimum_image(system.box(), Vec<D>(p.position[i] - p.position[j]));
      const double distance = separation.norm();
      const double overlap = p.radius[i] + p.radius[j] - distance;
      const int charges = p.charge[i] * p.charge[j];
      const bool mechanical = overlap > 0.0;
      if (!mechanical && !(charges != 0 && overlap > -range)) continue;
      const Vec<D> point = p.position[j] + (p.radius[j] - 0.5 * overlap) / distance * separation;
      // Charges are -1, 0 or +1: a product of -1 is one +1 and one -1 sphere.
      found.push_back({i, j, mechanical ? InteractionKind::mechanical : InteractionKind::long_range, charges == -1,
                       point});
    }
  }
  return found;
}

template <int D> Coordination coordination(const System<D>& system) {
  const Particles<D>& p = system.particles();
  Coordination c;
  const std::vector<std::int64_t> rod = rod_numbers(p, c.rods);
  std::vector<std::pair<std::int64_t, std::int64_t>> touching_rods;
  std::vector<std::pair<std::int64_t, std::int64_t>> interacting_rods; // mechanically or at long range
  std::vector<std::int64_t> loaded_rods;
  for (const Interaction<D>& x : interactions(system)) {
    const std::pair<std::int64_t, std::int64_t> rod_pair{std::min(rod[x.first], rod[x.second]),
                                                         std::max(rod[x.first], rod[x.second])};
    interacting_rods.push_back(rod_pair);
    if (x.kind == InteractionKind::mechanical) {
      ++c.mechanical_contacts;
      c.edge_to_face_contacts += x.edge_to_face ? 1 : 0;
      touching_rods.push_back(rod_pair);
      loaded_rods.push_back(rod_pair.first);
      loaded_rods.push_back(rod_pair.second);
    } else {
      ++c.long_range_interactions;
      c.edge_to_face_interactions += x.edge_to_face ? 1 : 0;
    }
  }
  c.rod_mechanical_contacts = count_distinct(touching_rods);
  c.force_carrying_rods = count_distinct(loaded_rods);
  c.rod_long_range_interactions = count_distinct(interacting_rods) - c.rod_mechanical_contacts;
  c.mechanical_per_rod = 2.0 * static_cast<double>(c.rod_mechanical_contacts) / static_cast<double>(c.rods);
  c.long_range_per_rod = 2.0 * static_cast<double>(c.rod_long_range_interactions) / static_cast<double>(c.rods);
  return c;
}

template <int D> std::vector<bool> force_carrying_spheres(const System<D>& system) {
  const Particles<D>& p = system.particles();
  std::size_t rods = 0;
  const std::vector<std::int64_t> rod = rod_numbers(p, rods);
  std::int64_t highest = -1; // rod numbers run from 0 to it, with gaps where rods were numbered so
  for (const std::int64_t r : rod) highest = std::max(highest, r);
  std::vector<bool> rod_loaded(static_cast<std::size_t>(highest + 1));
  for (const Interaction<D>& x : interactions(system)) {
    if (x.kind != InteractionKind::mechanical) continue;
    rod_loaded[static_cast<std::size_t>(rod[x.first])] = true;
    rod_loaded[static_cast<std::size_t>(rod[x.second])] = true;
  }
  std::vector<bool> loaded(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) loaded[i] = rod_loaded[static_cast<std::size_t>(rod[i])];
  return loaded;
}

template std::vector<Interaction<2>> interactions(const System<2>&);
template std::vector<Interaction<3>> interactions(const System<3>&);
template Coordination coordination(const System<2>&);
template Coordination coordination(const System<3>&);
template std::vector<bool> force_carrying_spheres(const System<2>&);
template std::vector<bool> force_carrying_spheres(const System<3>&);

} // namespace benderlab::dem
