#pragma once
// Force loops over sphere pairs and wall contacts (bonds: bond_kernels.hpp). The pair loop is
// compiled for every combination of the contact-law parts, and each force computation picks its
// instance; the wall loop, a small share of the work, chooses the parts at run time.
#include "benderlab/dem/box.hpp"
#include "benderlab/dem/contact_features.hpp"
#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/neighbour_list.hpp"
#include "benderlab/dem/particles.hpp"
#include "benderlab/dem/system.hpp"
#include "benderlab/dem/wall.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace benderlab::dem {

template <int D> struct ForceSink {
  Vec<D>* force;
  Spin<D>* torque;
  // Forces of the Coulomb-only pairs (in range, not touching), summed apart from the others and
  // added by the caller: the pair loop applies a batch's touching pairs first, so one sum over both
  // kinds would depend on where the batches begin, that is on which non-interacting pairs the list
  // holds, and a restart (which rebuilds the list at another step) would round differently.
  // Null for loops that have none (bonds, walls, a law without charges).
  Vec<D>* coulomb_force = nullptr;
};

template <int D> struct PairLoop {
  const Box<D>* box;
  const Particles<D>* particles;
  const InteractionParameters* parameters;
  NeighbourList<D>* list;
  double dt_s;
  std::uint32_t first_sphere; // this call handles the pairs of spheres [first, end)
  std::uint32_t end_sphere;
};

template <int D> using PairKernel = void (*)(const PairLoop<D>&, ForceSink<D>);

// all_pairs: every listed pair, with the Coulomb-only forces into ForceSink::coulomb_force;
// otherwise the near pairs (NeighbourList::near) and no Coulomb-only forces.
template <int D> PairKernel<D> select_pair_kernel(bool periodic, const ContactFeatures& features, bool all_pairs);

template <int D>
void add_wall_forces(const Particles<D>& particles, const ContactParameters& contact,
                     const ContactFeatures& features, double time_s, std::vector<Wall<D>>& walls,
                     std::vector<WallContacts<D>>& contacts, double dt_s, ForceSink<D> sink);

} // namespace benderlab::dem
