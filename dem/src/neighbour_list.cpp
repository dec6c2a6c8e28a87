#include "benderlab/dem/neighbour_list.hpp"

#include "number_text.hpp"

#include "cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace benderlab::dem {
namespace {

bool same_rod(std::int32_t a, std::int32_t b) { return a == b && a != no_rod; }

// The history of pairs present in both lists moves to the new list; new pairs start unloaded.
template <int D>
void carry_history(const NeighbourList<D>& old_list, NeighbourList<D>& list, bool tangential,
                   bool rolling) {
  const std::size_t pairs = list.partner.size();
  list.tangential_spring_m.assign(tangential ? pairs : 0, Vec<D>::Zero());
  list.rolling_spring_m.assign(rolling ? pairs : 0, Vec<D>::Zero());
  if ((!tangential && !rolling) || old_list.first.size() != list.first.size()) return;
  const bool old_tangential = old_list.tangential_spring_m.size() == old_list.partner.size();
  const bool old_rolling = old_list.rolling_spring_m.size() == old_list.partner.size();
  const std::size_t n = list.first.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t a = old_list.first[i];
    const std::uint32_t a_end = old_list.first[i + 1];
    for (std::uint32_t b = list.first[i]; b < list.first[i + 1]; ++b) {
      while (a < a_end && old_list.partner[a] < list.partner[b]) ++a;
      if (a == a_end) break;
      if (old_list.partner[a] != list.partner[b]) continue;
      if (tangential && old_tangential) list.tangential_spring_m[b] = old_list.tangential_spring_m[a];
      if (rolling && old_rolling) list.rolling_spring_m[b] = old_list.rolling_spring_m[a];
    }
  }
}

} // namespace

template <int D>
void build_neighbour_list(const Box<D>& box, const Particles<D>& particles,
                          const NeighbourSearchSettings& settings, NeighbourList<D>& list) {
  const std::size_t n = particles.size();
  const double reach = settings.interaction_range_m + settings.skin_m;
  const double cutoff = 2.0 * particles.largest_radius() + reach;
  const Vec<D> length = box.length_m();
  for (int a = 0; a < D; ++a) {
    if (box.periodic[static_cast<std::size_t>(a)] && length[a] < 2.0 * cutoff) {
      throw std::invalid_argument("neighbour search: periodic box length " + number_text(length[a]) +
                                  " m along axis " + std::to_string(a) +
                                  " is shorter than two cut-offs (" + number_text(2.0 * cutoff) +
                                  " m)");
    }
  }
  const CellGrid<D> grid(box, particles.position, cutoff);

  NeighbourList<D> built;
  built.first.assign(n + 1, 0);
  built.near_first.assign(n + 1, 0);
  std::vector<std::uint32_t> found;
  for (std::size_t i = 0; i < n; ++i) {
    found.clear();
    const Vec<D>& xi = particles.position[i];
    const auto separation_sq = [&](std::uint32_t j) {
      return minimum_image(box, Vec<D>(xi - particles.position[j])).squaredNorm();
    };
    grid.for_each_neighbour_cell(xi, [&](std::uint32_t j) {
      if (j <= i || same_rod(particles.rod[i], particles.rod[j])) return;
      const double limit = particles.radius[i] + particles.radius[j] + reach;
      if (separation_sq(j) < limit * limit) found.push_back(j);
    });
    std::sort(found.begin(), found.end());
    for (const std::uint32_t j : found) {
      const auto k = static_cast<std::uint32_t>(built.partner.size());
      built.partner.push_back(j);
      built.owner.push_back(static_cast<std::uint32_t>(i));
      const double touch_by_skin = particles.radius[i] + particles.radius[j] + settings.skin_m;
      if (separation_sq(j) < touch_by_skin * touch_by_skin) built.near.push_back(k);
    }
    built.first[i + 1] = static_cast<std::uint32_t>(built.partner.size());
    built.near_first[i + 1] = static_cast<std::uint32_t>(built.near.size());
  }
  carry_history(list, built, settings.keep_tangential_history, settings.keep_rolling_history);
  list = std::move(built);
}

template <int D>
std::vector<std::pair<std::uint32_t, std::uint32_t>>
brute_force_pairs(const Box<D>& box, const Particles<D>& particles, double interaction_range_m) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  const auto n = static_cast<std::uint32_t>(particles.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = i + 1; j < n; ++j) {
      if (same_rod(particles.rod[i], particles.rod[j])) continue;
      const Vec<D> d = minimum_image(box, Vec<D>(particles.position[i] - particles.position[j]));
      const double limit = particles.radius[i] + particles.radius[j] + interaction_range_m;
      if (d.squaredNorm() < limit * limit) pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

template void build_neighbour_list(const Box<2>&, const Particles<2>&, const NeighbourSearchSettings&,
                                   NeighbourList<2>&);
template void build_neighbour_list(const Box<3>&, const Particles<3>&, const NeighbourSearchSettings&,
                                   NeighbourList<3>&);
template std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const Box<2>&,
                                                                                const Particles<2>&, double);
template std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const Box<3>&,
                                                                                const Particles<3>&, double);

} // namespace benderlab::dem
