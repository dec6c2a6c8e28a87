#pragma once
// Rod-shaped clay particles built from bonded spheres (thesis Figure 3.2): `count` spheres of one
// radius on a straight line, neighbours overlapping by the bond rest overlap, so a rod of 19 spheres
// overlapping by R is 20 R long and 2 R thick.
#include "benderlab/dem/bond.hpp"
#include "benderlab/dem/box.hpp"
#include "benderlab/dem/particles.hpp"

#include <vector>

namespace benderlab::dem {

// How the spheres of a rod are charged (thesis 3.3): alkaline pore fluid makes every sphere
// negative (face-to-face), acidic fluid makes the two end spheres positive (edge-to-face).
enum class RodCharges { none, all_negative, ends_positive };

template <int D> struct RodSpec {
  Vec<D> centre_m = Vec<D>::Zero();
  Vec<D> axis = Vec<D>::UnitX(); // unit direction of the long axis
  int sphere_count = 19;
  double radius_m = 0.5e-6;
  double density_kg_m3 = 2605.0;
  double overlap_m = 0.5e-6; // must equal the bond rest overlap of the scene to start at rest
  Vec<D> velocity_m_s = Vec<D>::Zero();
  RodCharges charges = RodCharges::none;
};

// Appends the rod's spheres and bonds; the rod id is the next unused id. Throws
// std::invalid_argument for a count below 1, an overlap outside [0, 2R) or a non-unit axis.
template <int D>
void add_rod(const RodSpec<D>& rod, Particles<D>& particles, std::vector<Bond>& bonds);

// The sphere positions with every rod whole on periodic axes: each sphere of a rod is taken at
// its image nearest the sphere before it in the rod (spheres of a rod are numbered along it, as
// add_rod makes them), so a rod of any length that straddles the seam comes out in one piece;
// lone spheres stay where they are.
template <int D>
std::vector<Vec<D>> unwrapped_rod_positions(const Box<D>& box, const Particles<D>& particles);

} // namespace benderlab::dem
