#pragma once
// Small scenes shared by the DEM tests.
#include "benderlab/dem/collision.hpp"
#include "benderlab/dem/system.hpp"

namespace dem_test {

using namespace benderlab::dem;

// Thesis Table 3.1 spheres (R 0.5 um, 2605 kg/m^3) with only the normal spring-dashpot.
inline InteractionParameters table_3_1_normal_only() {
  InteractionParameters p;
  p.sphere_contact.normal_stiffness_n_m = 1e3;
  p.sphere_contact.normal_damping_kg_s = 5.7e-8;
  p.wall_contact = p.sphere_contact;
  return p;
}

inline constexpr double table_radius_m = 0.5e-6;
inline constexpr double table_density = 2605.0;

// Two spheres on the x axis, a gap apart (surface to surface), approaching each other at `speed`.
template <int D>
SceneState<D> head_on_pair(const InteractionParameters& p, double gap_m, double speed_m_s,
                           std::int8_t charge_a = 0, std::int8_t charge_b = 0) {
  SceneState<D> s;
  s.parameters = p;
  SphereSpec<D> a;
  a.radius_m = table_radius_m;
  a.density_kg_m3 = table_density;
  a.charge = charge_a;
  SphereSpec<D> b = a;
  b.charge = charge_b;
  a.position_m[0] = -(table_radius_m + 0.5 * gap_m);
  b.position_m[0] = table_radius_m + 0.5 * gap_m;
  a.velocity_m_s[0] = 0.5 * speed_m_s;
  b.velocity_m_s[0] = -0.5 * speed_m_s;
  s.particles.add(a);
  s.particles.add(b);
  return s;
}

template <int D> double overlap_of_pair(const System<D>& system) {
  const auto& p = system.particles();
  return p.radius[0] + p.radius[1] - (p.position[0] - p.position[1]).norm();
}

} // namespace dem_test

#include <random>

namespace dem_test {

// Four walls around [0, width] x [0, height] in the x-z plane.
inline std::vector<Wall<2>> box_walls(double width_m, double height_m) {
  std::vector<Wall<2>> walls(4);
  walls[0] = {"bottom", Vec<2>(0.0, 1.0), 0.0, {}, Vec<2>::Zero()};
  walls[1] = {"top", Vec<2>(0.0, -1.0), -height_m, {}, Vec<2>::Zero()};
  walls[2] = {"left", Vec<2>(1.0, 0.0), 0.0, {}, Vec<2>::Zero()};
  walls[3] = {"right", Vec<2>(-1.0, 0.0), -width_m, {}, Vec<2>::Zero()};
  return walls;
}

// A gas of Table 3.1 spheres on a jittered square lattice in a walled box, random velocities of
// about `speed`, charges alternating +, -, 0 when `charged`.
inline SceneState<2> walled_gas(const InteractionParameters& p, int per_side, double speed_m_s, bool charged,
                                unsigned seed = 7) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double spacing = 3.0 * table_radius_m;
  SceneState<2> s;
  s.parameters = p;
  s.walls = box_walls(per_side * spacing, per_side * spacing);
  for (int a = 0; a < per_side; ++a) {
    for (int b = 0; b < per_side; ++b) {
      SphereSpec<2> sphere;
      sphere.radius_m = table_radius_m * (1.0 + 0.1 * unit(random));
      sphere.density_kg_m3 = table_density;
      sphere.position_m = Vec<2>((a + 0.5) * spacing, (b + 0.5) * spacing);
      sphere.position_m += 0.2 * table_radius_m * Vec<2>(unit(random), unit(random));
      sphere.velocity_m_s = speed_m_s * Vec<2>(unit(random), unit(random));
      if (charged) sphere.charge = static_cast<std::int8_t>((a + b) % 3 - 1);
      s.particles.add(sphere);
    }
  }
  return s;
}

} // namespace dem_test
