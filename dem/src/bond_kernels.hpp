#pragma once
// The bond force loop: the contact law plus the constant pull on every bond. Rods list their bonds
// as chains (bond b + k joins spheres s + k and s + k + 1), so the loop takes them in runs: the
// pseudo-2-D loop runs the law on four bonds of a chain at a time (lanes.hpp), which is where a
// clay Simulation spends most of its time.
#include "benderlab/dem/bond.hpp"
#include "force_kernels.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace benderlab::dem {

// The bonds of `which`, in its order, cut into the longest chain runs (other bonds: runs of one).
std::vector<BondRun> bond_runs(const std::vector<Bond>& bonds, const std::vector<std::uint32_t>& which);

template <int D> struct BondLoop {
  const Box<D>* box;
  const Particles<D>* particles;
  const InteractionParameters* parameters;
  const std::vector<Bond>* bonds;
  const std::vector<BondRun>* runs;
  Vec<D>* tangential_spring_m; // one per bond
  Vec<D>* rolling_spring_m;
  double dt_s;
};

// Adds the forces of the bonds of `runs`, in their order, to the sink, the same bit for bit
// whether or not a run goes four bonds at a time. Returns the first bond (in that order) whose
// spheres no longer overlap, if any (the bond has failed; the forces are then incomplete).
template <int D> using BondKernel = std::optional<std::size_t> (*)(const BondLoop<D>&, ForceSink<D>);

template <int D> BondKernel<D> select_bond_kernel(bool periodic, const ContactFeatures& features);

} // namespace benderlab::dem
