#pragma once
// Verlet list of sphere pairs from a cell list. Pairs are kept when their surfaces are closer than
// the interaction range plus a skin, so the list stays valid until some sphere has moved half a
// skin; building costs O(N). Pairs of one rod are left out (they meet only through bonds).
// Each pair carries its contact history (tangential and rolling springs), which survives rebuilds;
// the pairs that may touch before the next rebuild are marked (near), for the steps between
// Coulombian impulses (System::set_far_coulomb_interval).
#include "benderlab/dem/box.hpp"
#include "benderlab/dem/particles.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace benderlab::dem {

template <int D> struct NeighbourList {
  // Half list in CSR form: the partners j > i of sphere i are partner[first[i] .. first[i+1]),
  // in increasing order, so the force sums do not depend on when the list was built.
  std::vector<std::uint32_t> first;
  std::vector<std::uint32_t> partner;
  // The sphere i of each pair (first[owner[k]] <= k < first[owner[k] + 1]), so that the force loop
  // can run over the pairs as one flat loop, without a loop per sphere whose exit it mispredicts.
  std::vector<std::uint32_t> owner;
  // Contact history per pair, sized only when the contact law uses it.
  std::vector<Vec<D>> tangential_spring_m;
  std::vector<Vec<D>> rolling_spring_m;
  // The pairs that may touch before the next rebuild: surfaces closer than the skin at the
  // rebuild (a pair's separation changes by less than the skin before the list is rebuilt, so
  // the others never touch: only the Coulombian force reaches them). Their indices k in list
  // order, those of sphere i at near[near_first[i] .. near_first[i+1]).
  std::vector<std::uint32_t> near_first;
  std::vector<std::uint32_t> near;

  std::size_t pair_count() const { return partner.size(); }
};

struct NeighbourSearchSettings {
  double interaction_range_m = 0.0; // largest surface gap at which spheres interact
  double skin_m = 0.0;
  bool keep_tangential_history = false;
  bool keep_rolling_history = false;
};

// Rebuilds `list` for the current positions (inside the box on periodic axes), carrying the
// history of pairs that stay in the list. Throws std::invalid_argument when a periodic
// axis is shorter than two cut-offs (minimum image would be ambiguous).
template <int D>
void build_neighbour_list(const Box<D>& box, const Particles<D>& particles,
                          const NeighbourSearchSettings& settings, NeighbourList<D>& list);

// All pairs closer than the cut-off, by testing every pair: the reference for the tests.
template <int D>
std::vector<std::pair<std::uint32_t, std::uint32_t>>
brute_force_pairs(const Box<D>& box, const Particles<D>& particles, double interaction_range_m);

// Separation x_i - x_j under the minimum-image convention on periodic axes, for spheres inside the
// box (|separation| < L): one comparison per axis. Built once per loop, so that the box lengths
// sit in registers instead of being reloaded after every force store. A fixed axis gets an
// infinite half length, so every axis runs the same two comparisons and no flag is tested (the
// image was 15 % of the pair kernel's instructions with the flag and 0.5 L per pair).
template <int D> class MinimumImage {
public:
  explicit MinimumImage(const Box<D>& box) {
    for (int a = 0; a < D; ++a) {
      length_[a] = box.upper_m[a] - box.lower_m[a];
      half_[a] = box.periodic[static_cast<std::size_t>(a)] ? 0.5 * length_[a] : std::numeric_limits<double>::infinity();
    }
  }
  // One axis of it, for loops that work axis by axis: a double, or lanes of separations (a
  // vector type whose comparisons and ?: work lane by lane).
  template <typename T> T along(int a, T separation) const {
    return separation > half_[a] ? separation - length_[a]
                                 : (separation < -half_[a] ? separation + length_[a] : separation);
  }
  Vec<D> operator()(Vec<D> separation) const {
    for (int a = 0; a < D; ++a) separation[a] = along(a, separation[a]);
    return separation;
  }

private:
  Vec<D> length_;
  Vec<D> half_;
};

template <int D> inline Vec<D> minimum_image(const Box<D>& box, const Vec<D>& separation) {
  return MinimumImage<D>(box)(separation);
}

// Moves a position into the box on periodic axes, built once per loop as MinimumImage is; a fixed
// axis gets infinite bounds, so it never moves and no flag is tested.
template <int D> class BoxWrap {
public:
  explicit BoxWrap(const Box<D>& box) {
    for (int a = 0; a < D; ++a) {
      const bool periodic = box.periodic[static_cast<std::size_t>(a)];
      length_[a] = box.upper_m[a] - box.lower_m[a];
      lower_[a] = periodic ? box.lower_m[a] : -std::numeric_limits<double>::infinity();
      upper_[a] = periodic ? box.upper_m[a] : std::numeric_limits<double>::infinity();
    }
  }
  // A double, or lanes of positions (see MinimumImage::along).
  template <typename T> T along(int a, T x) const {
    return x >= upper_[a] ? x - length_[a] : (x < lower_[a] ? x + length_[a] : x);
  }

private:
  Vec<D> length_;
  Vec<D> lower_;
  Vec<D> upper_;
};

template <int D> inline void wrap_into_box(const Box<D>& box, Vec<D>& x) {
  const BoxWrap<D> wrap(box);
  for (int a = 0; a < D; ++a) x[a] = wrap.along(a, x[a]);
}

} // namespace benderlab::dem
