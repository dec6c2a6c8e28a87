#pragma once
// The spheres of a run, stored as one contiguous array per quantity (structure of arrays).
#include "benderlab/dem/geometry.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace benderlab::dem {

inline constexpr std::int32_t no_rod = -1;

template <int D> struct SphereSpec {
  Vec<D> position_m = Vec<D>::Zero();
  Vec<D> velocity_m_s = Vec<D>::Zero();
  Spin<D> angular_velocity_rad_s = zero_spin<D>();
  double radius_m = 0.0;
  double density_kg_m3 = 0.0;
  std::int32_t rod = no_rod; // spheres of one rod never touch through contacts, only bonds
  std::int8_t charge = 0;    // -1, 0 or +1
};

template <int D> struct Particles {
  std::vector<Vec<D>> position;         // m
  std::vector<Vec<D>> velocity;         // m/s
  std::vector<Vec<D>> force;            // N
  std::vector<Spin<D>> angular_velocity; // rad/s
  std::vector<Spin<D>> torque;          // N m
  std::vector<double> radius;           // m
  std::vector<double> mass;             // kg, of a 3-D sphere also in pseudo-2-D
  std::vector<double> inverse_mass;     // 1/kg
  std::vector<double> inverse_inertia;  // 1/(kg m^2), solid sphere I = 2/5 m R^2
  std::vector<std::int32_t> rod;
  std::vector<std::int8_t> charge;

  std::size_t size() const { return position.size(); }
  double largest_radius() const; // m, 0 without spheres
  // Throws std::invalid_argument naming the sphere when radius, density or charge is invalid.
  std::size_t add(const SphereSpec<D>& sphere);
};

extern template struct Particles<2>;
extern template struct Particles<3>;

} // namespace benderlab::dem
