#pragma once
// What a run measures about its packing (thesis 3.4-3.5). SI units; in pseudo-2-D runs stresses
// are forces per unit area of a slab of out-of-plane thickness `thickness_m` (state it: the
// thesis' specimens are one sphere diameter thick). Kinetic and elastic energies come from
// System::energies().
#include "benderlab/dem/system.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace benderlab::dem {

// Normal stress the spheres exert on a wall (Pa, compressive positive): the force along the wall's
// normal divided by the loaded area, `length_m` along the wall times `thickness_m` (pseudo-2-D), or
// the wall's area `length_m` x `thickness_m` in 3-D.
template <int D>
double wall_normal_stress(const System<D>& system, std::size_t wall, double length_m, double thickness_m);

// Area of the union of the spheres' discs in the x-z plane (m^2), exact up to rounding: the
// boundary arcs of the union integrated with Green's theorem, so bent rods and any number of
// overlapping discs are handled. Positions are taken as they are (no periodic images).
double solid_area_m2(const Particles<2>& particles);

// Void ratio e = (region - solid) / solid of the rods projected on the x-z plane (thesis 3.4.1).
// Throws std::invalid_argument with the numbers when the region is not larger than the solid.
double void_ratio(const Particles<2>& particles, double region_area_m2);

// One interaction between spheres of different rods: a mechanical contact (overlap > 0) or a
// long-range electro-chemical one (charged pair, -delta* < overlap <= 0). `point` is the middle of
// the overlap or of the gap; edge-to-face means one sphere is +1 and the other -1.
enum class InteractionKind { mechanical, long_range };
template <int D> struct Interaction {
  std::uint32_t first;
  std::uint32_t second;
  InteractionKind kind;
  bool edge_to_face;
  Vec<D> point_m;
};
template <int D> std::vector<Interaction<D>> interactions(const System<D>& system);

// Interactions between spheres of different rods (a sphere without a rod is a rod of one);
// bonds and walls are not counted.
struct Coordination {
  std::size_t mechanical_contacts = 0;         // sphere pairs with overlap > 0
  std::size_t long_range_interactions = 0;     // charged pairs with -delta* < overlap <= 0, q_i q_j != 0
  std::size_t rod_mechanical_contacts = 0;     // distinct rod pairs with at least one mechanical contact
  std::size_t rod_long_range_interactions = 0; // distinct rod pairs interacting only at long range
  std::size_t edge_to_face_contacts = 0;       // mechanical contacts between a +1 and a -1 sphere
  std::size_t edge_to_face_interactions = 0;   // long-range interactions between a +1 and a -1 sphere
  std::size_t rods = 0;                        // rods, counting spheres without rod as rods of one
  std::size_t force_carrying_rods = 0;         // rods with a mechanical contact with another rod
  double mechanical_per_rod = 0.0;             // 2 x rod_mechanical_contacts / rods
  double long_range_per_rod = 0.0;             // 2 x rod_long_range_interactions / rods
};
// Long-range interactions count only when the run has the Coulombian term (kCoul > 0, delta* > 0).
template <int D> Coordination coordination(const System<D>& system);

// Per sphere: true when its rod (or the sphere itself, without a rod) has a mechanical contact with
// another rod: the "loaded" particles that carry the force chains of thesis Figure 4.11e-f.
template <int D> std::vector<bool> force_carrying_spheres(const System<D>& system);

// Particle-in-volume average stress (Pa), COMPRESSION POSITIVE:
//   sigma_ab = (1/V) sum_c l_a f_b,
// l the branch vector from sphere j to sphere i (minimum image) and f the force on i, so a
// repulsive contact adds a positive normal stress. A sphere-wall contact enters with the branch
// vector from the contact point on the wall plane to the sphere centre (length = the centre's
// distance to the plane); with V the volume the walls enclose, the average then equals the wall
// stresses of a specimen at rest. Forces are recomputed with the engine's law from the current
// positions, velocities and a copy of the contact history (nothing in the System changes); the
// background drag is not a contact force and is left out.
template <int D> struct StressAverage {
  Eigen::Matrix<double, D, D> mechanical = Eigen::Matrix<double, D, D>::Zero(); // sphere and wall contacts
  Eigen::Matrix<double, D, D> coulomb = Eigen::Matrix<double, D, D>::Zero();    // long-range term
  Eigen::Matrix<double, D, D> bonds = Eigen::Matrix<double, D, D>::Zero();      // bonds within rods
  Eigen::Matrix<double, D, D> total() const { return mechanical + coulomb + bonds; }
};
// V in m^3: in pseudo-2-D the region's x-z area times the out-of-plane thickness. Throws
// std::invalid_argument for a volume that is not positive and finite.
template <int D> StressAverage<D> average_stress(const System<D>& system, double volume_m3);

// Least-squares line e = intercept - index log10(sigma / 1 Pa) through the points with sigma in
// [low_pa, high_pa]: index is Cc on a loading branch, Cs on an unloading one. Throws
// std::invalid_argument with the numbers when the inputs differ in length, the range is not
// 0 < low < high, or fewer than 2 distinct stresses fall in the range.
struct LogFit {
  double index = 0.0;
  double intercept = 0.0;
  std::size_t points = 0;
};
LogFit fit_e_log_stress(const std::vector<double>& stress_pa, const std::vector<double>& void_ratio,
                        double low_pa, double high_pa);

} // namespace benderlab::dem
